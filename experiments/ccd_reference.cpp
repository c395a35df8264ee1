// ccd-reference: reference answers (t_thr, t_touch) for every frame of a frames file on
// one model pair, by certified subdivision on FCL's discrete distance (reference.h).
//
//   ccd-reference --moving A.obj [--fixed B.obj] --frames FILE.json --csv OUT.csv
//                 [--threshold X] [--resolution R] [--no-normalize] [--limit N] [--quiet]
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "ccd/mesh.h"
#include "command_line.h"
#include "frames.h"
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
    auto load = [&](const std::string& path) {
      ccd::Mesh m = ccd::load_mesh(path);
      if (normalize) ccd::normalize_mesh(m);
      return m;
    };
    const ccd::Mesh moving = load(moving_path);
    const bool same = fixed_path.empty() || fixed_path == moving_path;
    const ccd::Mesh fixed_storage = same ? ccd::Mesh() : load(fixed_path);
    const ccd::Mesh& fixed = same ? moving : fixed_storage;
    if (threshold <= 0.0) threshold = frames.threshold;

    experiments::ReferenceOracle oracle(moving, fixed);
    const std::size_t count = limit > 0 ? std::min<std::size_t>(frames.frames.size(), limit) : frames.frames.size();
    std::vector<experiments::ReferenceAnswer> answers;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < count; ++k) {
      const ccd::CcdQuery query{frames.frames[k].moving, frames.frames[k].fixed, threshold};
      answers.push_back(oracle.answer(query, resolution));
      if (!quiet)
        std::cerr << "\rccd-reference: " << moving.name << " frame " << (k + 1) << "/" << count << ", " << std::fixed
                  << std::setprecision(1) << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
                  << " s" << std::setprecision(17) << std::defaultfloat << std::flush;
    }
    if (!quiet) std::cerr << "\n";
    experiments::write_whole_file(csv_path, experiments::references_csv(answers));
  } catch (const std::exception& e) {
    std::cerr << "ccd-reference: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
