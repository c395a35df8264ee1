// The contract every CCD method of the suite speaks: RSS-CA, the FCL baselines and the
// FAST-like baseline all implement CcdMethod, so the drivers treat them alike.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "ccd/motion.h"
#include "ccd/types.h"

namespace ccd {

// One continuous query: the moving model follows `moving` over t in [0, 1], the fixed
// model stays at `fixed`; contact is a distance at most `threshold`.
struct CcdQuery {
  LinearMotion moving;
  Pose fixed;
  double threshold = 1e-3;
};

// Counters a method fills as far as it has them (-1: the method does not report it).
struct QueryStats {
  int iterations[3] = {0, 0, 0};  // per stage; a one-stage method uses iterations[2]
  std::int64_t bv_tests = 0;      // bounding-volume distance (or overlap) tests
  std::int64_t tri_tests = 0;     // triangle-triangle distance tests
  // Seconds of the query spent only to report the contact features by a separate call
  // (a method whose CCD does not return them); drivers time the CCD without it.
  double feature_seconds = 0.0;
  int total_iterations() const { return iterations[0] + iterations[1] + iterations[2]; }
};

enum class QueryStatus {
  ok,               // the answer below is the method's answer
  iteration_limit,  // the method gave up; `collide` and `toc` are not an answer
};

// The status as the CSVs write it.
inline const char* query_status_name(QueryStatus s) { return s == QueryStatus::ok ? "ok" : "iteration_limit"; }

struct CcdResult {
  bool collide = false;
  double toc = 1.0;       // time of contact in [0, 1]; 1 when there is no contact
  std::int32_t tri_moving = -1;  // triangle indices into each model's triangle list
  std::int32_t tri_fixed = -1;
  Vec3 point_moving = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());  // world, at toc
  Vec3 point_fixed = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  double distance = std::numeric_limits<double>::quiet_NaN();  // at toc
  QueryStats stats;
  QueryStatus status = QueryStatus::ok;
};

// Method-specific settings by name ("stage1" -> "off", ...), so ablations and sweeps can
// be driven from the command line without one flag per method.
using MethodSettings = std::map<std::string, std::string>;

// Thrown when building a method for a model it does not apply to (the message says why,
// e.g. a method that needs closed 2-manifolds given an open mesh). A result, not a crash.
struct NotApplicable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CcdMethod {
 public:
  virtual ~CcdMethod() = default;
  // Non-const: a method may keep state between queries (warm starts, scratch buffers).
  virtual CcdResult query(const CcdQuery& query) = 0;
  // Bytes held for the moving model (mesh and hierarchy) and the query's own state.
  virtual std::size_t memory_bytes() const = 0;
};

}  // namespace ccd
