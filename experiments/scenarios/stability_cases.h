// The stability set (issue "Stability"): small queries written by the suite itself, each
// with a known answer. Cases are deterministic: the same build writes the same files.
// What each case is and how its answer is known: experiments/README.md ("Stability").
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ccd/mesh.h"
#include "ccd/motion.h"

namespace experiments {

// A mesh as the generator writes it (OBJ, coordinates exactly representable in single
// precision, so what assimp reads back is what the analytic answer was computed on).
struct CaseMesh {
  std::string file;  // file name inside the output folder
  std::vector<ccd::Vec3> vertices;
  std::vector<std::array<std::int32_t, 3>> triangles;
  std::string raw;   // when not empty: the file's text as is (bad input), vertices ignored
};

enum class Expected { contact, none, refusal, unknown };
const char* expected_name(Expected e);

struct StabilityCase {
  std::string name;
  std::string category;     // grazing, tunnelling, features, start, rotation, mesh, bad_input
  std::string description;  // one line
  CaseMesh moving, fixed;
  bool write_moving = true;  // false: the moving file is deliberately missing
  ccd::Pose fixed_pose;
  ccd::LinearMotion motion;
  double threshold = 1e-3;
  std::string frames_raw;  // when not empty: the frames file's text as is (bad input)

  // The known answer. `source` is "analytic" (by construction, closed form), "reference"
  // (ReferenceOracle, filled by --reference) or "input" (bad input: refused).
  Expected expected = Expected::unknown;
  std::string source;
  double t_thr = -1.0, t_touch = -1.0;  // -1: never in [0, 1]
  double min_distance = -1.0;           // the minimum over [0, 1] when known in closed form, else -1
  std::string offender;                 // bad input: the file the refusal must name
  // Closed-form distance of the models at time t, valid on [0, t_touch] (or [0, 1] without
  // touching); empty when there is none.
  std::function<double(double)> distance;

  std::string moving_file() const { return moving.file; }
  std::string fixed_file() const { return fixed.file; }
  std::string frames_file() const { return name + ".json"; }
};

// Every case, in a fixed order.
std::vector<StabilityCase> stability_cases();

// The OBJ text of a mesh and the frames JSON of a case (scenario.md's format, one frame).
std::string obj_text(const CaseMesh& mesh);
std::string frames_text(const StabilityCase& c);

}  // namespace experiments
