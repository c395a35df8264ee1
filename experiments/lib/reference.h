// Reference answers, computed independently of every method under test: FCL's discrete
// distance and collision tests at poses along the motion, with a certified adaptive time
// subdivision between them (issue "Experiments", scenario.md's t_thr and t_touch).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ccd/mesh.h"
#include "ccd/method.h"
#include "frames.h"

namespace baselines {
class FclDistanceOracle;
}

namespace experiments {

struct ReferenceAnswer {
  double t_thr = -1.0;    // first time the distance is at most the threshold; -1: never in [0, 1]
  double t_touch = -1.0;  // first time the models touch; -1: never in [0, 1]
  // Intervals shorter than the resolution that could be certified neither way: the
  // distance may dip below the target there by at most speed * resolution / 2.
  int uncertain_intervals = 0;
  long distance_calls = 0;
  double seconds = 0.0;
};

// Certified subdivision on [t0, t1] with distances d0, d1 and the speed bound L (no point
// of the moving model moves faster than L): the distance stays at least
// (d0 + d1 - L (t1 - t0)) / 2 over the interval; an interval above the target is
// discarded, any other is split, earliest first, down to `resolution`. t_thr and t_touch
// are then the earliest sampled times with distance <= threshold and with FCL's collision
// test true, within `resolution` of the first such time.
class ReferenceOracle {
 public:
  ReferenceOracle(const ccd::Mesh& moving, const ccd::Mesh& fixed);
  ~ReferenceOracle();

  ReferenceAnswer answer(const ccd::CcdQuery& query, double resolution = 1e-9);

  // FCL's distance of the models with the moving one at time t of the query's motion
  // (0 when they touch), and the closest points in world coordinates when asked for.
  double distance_at(const ccd::CcdQuery& query, double t, ccd::Vec3* point_moving = nullptr,
                     ccd::Vec3* point_fixed = nullptr);

 private:
  std::unique_ptr<baselines::FclDistanceOracle> fcl_;
  double moving_radius_;  // max |x| of the moving model's vertices from its origin
};

// The reference answers of the first `count` frames, in order. With a non-empty
// `progress` label, a progress line (frames done, seconds so far) goes to standard error.
std::vector<ReferenceAnswer> reference_answers(ReferenceOracle& oracle, const std::vector<Frame>& frames,
                                               std::size_t count, double threshold, double resolution = 1e-9,
                                               const std::string& progress = "");

// The CSV that ccd-reference writes and the drivers read: one row per frame, in order
// (frame, t_thr, t_touch, uncertain_intervals, distance_calls, seconds).
std::string references_csv(const std::vector<ReferenceAnswer>& answers);
// Throws ccd::InputError naming the file for a missing or malformed one.
std::vector<ReferenceAnswer> read_references(const std::string& path);

// The verdicts of scenario.md for one method's answer. `distance_at_toc` is the reference
// distance at the reported time (ignored without contact).
enum class Verdict { correct, missed, false_contact, early, late, gave_up };
Verdict classify(const ReferenceAnswer& reference, const ccd::CcdResult& result, double distance_at_toc,
                 double threshold);
const char* verdict_name(Verdict v);

}  // namespace experiments
