// ccd-drop: simulates the drop scenario (drop_scenario.h) on one model and writes its
// step queries as a frames file, and their reference answers.
//
//   ccd-drop --model A.obj --out drop-A.json [--reference_csv A.csv] [--drops N] [--seed S]
//            [--max_steps N] [--quiet]
#include <iostream>

#include "ccd/mesh.h"
#include "command_line.h"
#include "drop_scenario.h"
#include "model_pair.h"
#include "output_file.h"

namespace {

constexpr const char* kUsage = R"(usage: ccd-drop --model A.obj --out FRAMES.json [--reference_csv REF.csv] [--drops N] [--seed S]
                [--max_steps N] [--quiet]
Drops a normalised copy of the model onto a fixed copy, N times (default 200), and writes
every simulation step as a query frame (scenario.md's format, with drop and step). The
contacts that steer the simulation come from the reference (FCL's distance with
certified subdivision), so the recorded queries are the same for every method.
  --reference_csv REF.csv
                       also write those reference answers, asked of each step as the frames
                       file gives it back: the CSV ccd-reference would compute from FRAMES.json
Exit status: 0 done, 2 bad usage or input.
)";

bool g_quiet = false;

void show_progress(int drop, int drops, long frames) {
  if (!g_quiet) std::cerr << "\rccd-drop: drop " << drop << "/" << drops << ", " << frames << " steps" << std::flush;
}

}  // namespace

int main(int argc, char** argv) {
  std::string model, out, reference;
  experiments::DropSettings settings;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "ccd-drop: " << flag << " needs a value\n" << kUsage;
        std::exit(2);
      }
      return argv[++i];
    };
    auto count = [&]() {
      try {
        return static_cast<int>(experiments::positive_count(flag, value()));
      } catch (const std::invalid_argument& e) {
        std::cerr << "ccd-drop: " << e.what() << "\n";
        std::exit(2);
      }
    };
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (flag == "--model") model = value();
    else if (flag == "--out") out = value();
    else if (flag == "--reference_csv") reference = value();
    else if (flag == "--drops") settings.drops = count();
    else if (flag == "--seed") settings.seed = static_cast<std::uint32_t>(count());
    else if (flag == "--max_steps") settings.max_steps = count();
    else if (flag == "--quiet") g_quiet = true;
    else {
      std::cerr << "ccd-drop: unknown flag '" << flag << "'\n" << kUsage;
      return 2;
    }
  }
  if (model.empty() || out.empty()) {
    std::cerr << "ccd-drop: --model and --out are required\n" << kUsage;
    return 2;
  }
  try {
    const ccd::Mesh mesh = experiments::load_model(model, true);
    const experiments::DropRun run = experiments::simulate_drops(mesh, settings, show_progress);
    experiments::write_whole_file(out, run.frames_json);
    if (!reference.empty()) experiments::write_whole_file(reference, experiments::references_csv(run.references));
    if (!g_quiet) std::cerr << "\n";
  } catch (const std::exception& e) {
    std::cerr << "ccd-drop: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
