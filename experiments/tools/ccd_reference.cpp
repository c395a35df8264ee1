// ccd-reference: reference answers (t_thr, t_touch) for every frame of a frames file on
// one model pair, by certified subdivision on FCL's discrete distance (reference.h).
//
//   ccd-reference --moving A.obj [--fixed B.obj] --frames FILE.json --csv OUT.csv
//                 [--threshold X] [--resolution R] [--no-normalize] [--limit N] [--quiet]
#include <algorithm>
#include <iostream>

#include "ccd/mesh.h"
#include "command_line.h"
#include "frames.h"
#include "model_pair.h"
#include "output_file.h"
#include "reference.h"

namespace {

constexpr const char* kUsage = R"(usage: ccd-reference --moving A.obj [--fixed B.obj] --frames FILE.json --csv OUT.csv
                     [--threshold X] [--resolution R] [--no-normalize] [--limit N] [--quiet]
Computes, independently of every method, the first time the distance is at most the
threshold (t_thr) and the first time the models touch (t_touch) for each frame, to within
the time resolution R (default 1e-9), from FCL's discrete distance and collision tests.
Columns: frame, t_thr, t_touch (-1: never in [0, 1]), uncertain_intervals, distance_calls, seconds.
Exit status: 0 done, 2 bad usage or input.
)";

[[noreturn]] void usage_error(const std::string& message) {
  std::cerr << "ccd-reference: " << message << "\n" << kUsage;
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  std::string moving_path, fixed_path, frames_path, csv_path;
  double threshold = -1.0, resolution = 1e-9;
  bool normalize = true, quiet = false;
  long limit = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(flag + " needs a value");
      return argv[++i];
    };
    auto number = [&]() {
      try {
        return experiments::positive_number(flag, value());
      } catch (const std::invalid_argument& e) {
        usage_error(e.what());
      }
    };
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (flag == "--moving") moving_path = value();
    else if (flag == "--fixed") fixed_path = value();
    else if (flag == "--frames") frames_path = value();
    else if (flag == "--csv") csv_path = value();
    else if (flag == "--threshold") threshold = number();
    else if (flag == "--resolution") resolution = number();
    else if (flag == "--limit") limit = static_cast<long>(number());
    else if (flag == "--no-normalize") normalize = false;
    else if (flag == "--quiet") quiet = true;
    else usage_error("unknown flag '" + flag + "'");
  }
  if (moving_path.empty() || frames_path.empty() || csv_path.empty())
    usage_error("--moving, --frames and --csv are required");
  try {
    const experiments::FramesFile frames = experiments::load_frames(frames_path);
    const experiments::ModelPair models(moving_path, fixed_path, normalize);
    const ccd::Mesh& moving = models.moving();
    const ccd::Mesh& fixed = models.fixed();
    if (threshold <= 0.0) threshold = frames.threshold;

    experiments::ReferenceOracle oracle(moving, fixed);
    const std::size_t count = limit > 0 ? std::min<std::size_t>(frames.frames.size(), limit) : frames.frames.size();
    const auto answers = experiments::reference_answers(oracle, frames.frames, count, threshold, resolution,
                                                        quiet ? "" : "ccd-reference: " + moving.name);
    experiments::write_whole_file(csv_path, experiments::references_csv(answers));
  } catch (const std::exception& e) {
    std::cerr << "ccd-reference: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
