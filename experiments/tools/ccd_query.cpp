// ccd-query: runs one method over a frames file and writes one CSV row per frame.
// Usage and flags: README.md ("The query tool"), or ccd-query --help.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "ccd/mesh.h"
#include "command_line.h"
#include "frames.h"
#include "method_registry.h"
#include "model_pair.h"
#include "output_file.h"

namespace {

constexpr const char* kUsage = R"(usage: ccd-query --moving A.obj [--fixed B.obj] --frames FILE.json --csv OUT.csv
                 [--method NAME] [--threshold X] [--no-normalize] [--set KEY=VALUE]...
                 [--repeat N] [--limit N] [--quiet]
       ccd-query --list-methods [--csv methods.csv]

Runs one CCD method over every frame of a frames file (format: scenario.md).
  --method NAME     method to run (default rssca); --list-methods shows them all (name, tab,
                    summary), --list-methods --csv FILE writes methods.csv (method,label,summary)
  --moving FILE     the moving model (any format assimp reads)
  --fixed FILE      the fixed model (default: the moving one, as in the shoot scenario)
  --frames FILE     frames JSON
  --csv FILE        output, one row per frame ('-' for standard output); written whole or not at all
  --threshold X     contact distance (default: the frames file's, else 0.001)
  --no-normalize    use the models as given (default: scenario.md's normalisation, diagonal 100)
  --set KEY=VALUE   a method setting (repeatable), e.g. --set stage2=off for RSS-CA
  --repeat N        run each query N times and report the median time (default 1)
  --limit N         only the first N frames
  --quiet           no progress on standard error
Exit status: 0 done, 2 bad usage or input, 3 the method does not apply to the models.
)";

struct Options {
  std::string method = "rssca", moving, fixed, frames, csv;
  double threshold = -1.0;
  bool normalize = true, quiet = false, list_methods = false;
  ccd::MethodSettings settings;
  int repeat = 1;
  long limit = -1;
};

[[noreturn]] void usage_error(const std::string& message) {
  std::cerr << "ccd-query: " << message << "\n" << kUsage;
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string flag = argv[i];
      auto value = [&]() -> const char* {
        if (i + 1 >= argc) usage_error(flag + " needs a value");
        return argv[++i];
      };
      if (flag == "--help" || flag == "-h") {
        std::cout << kUsage;
        std::exit(0);
      } else if (flag == "--list-methods") o.list_methods = true;
      else if (flag == "--method") o.method = value();
      else if (flag == "--moving") o.moving = value();
      else if (flag == "--fixed") o.fixed = value();
      else if (flag == "--frames") o.frames = value();
      else if (flag == "--csv") o.csv = value();
      else if (flag == "--threshold") o.threshold = experiments::positive_number(flag, value());
      else if (flag == "--no-normalize") o.normalize = false;
      else if (flag == "--quiet") o.quiet = true;
      else if (flag == "--set") {
        const std::string kv = value();
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) usage_error("--set expects KEY=VALUE, got '" + kv + "'");
        o.settings[kv.substr(0, eq)] = kv.substr(eq + 1);
      } else if (flag == "--repeat") o.repeat = static_cast<int>(experiments::positive_count(flag, value()));
      else if (flag == "--limit") o.limit = experiments::positive_count(flag, value());
      else usage_error("unknown flag '" + flag + "'");
    }
  } catch (const std::invalid_argument& e) {
    usage_error(e.what());
  }
  if (o.list_methods) {
    if (o.csv.empty())
      for (const auto& m : experiments::method_registry()) std::cout << m.name << "\t" << m.summary << "\n";
    else
      try {
        experiments::write_whole_file(o.csv, experiments::methods_csv());
      } catch (const ccd::InputError& e) {
        std::cerr << "ccd-query: " << e.what() << "\n";
        std::exit(2);
      }
    std::exit(0);
  }
  if (o.moving.empty()) usage_error("--moving is required");
  if (o.frames.empty()) usage_error("--frames is required");
  if (o.csv.empty()) usage_error("--csv is required");
  return o;
}


}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  try {
    const experiments::MethodEntry& entry = experiments::find_method(o.method);
    const experiments::FramesFile frames = experiments::load_frames(o.frames);
    const experiments::ModelPair models(o.moving, o.fixed, o.normalize);
    const ccd::Mesh& moving = models.moving();
    const ccd::Mesh& fixed = models.fixed();
    const double threshold = o.threshold > 0.0 ? o.threshold : frames.threshold;

    using Clock = std::chrono::steady_clock;
    const auto build_start = Clock::now();
    std::unique_ptr<ccd::CcdMethod> method;
    try {
      method = entry.make(moving, fixed, o.settings);
    } catch (const ccd::NotApplicable& e) {
      std::cerr << "ccd-query: " << o.method << " does not apply: " << e.what() << "\n";
      return 3;
    }
    const double build_ms = std::chrono::duration<double, std::milli>(Clock::now() - build_start).count();

    const std::size_t count =
        o.limit > 0 ? std::min(frames.frames.size(), static_cast<std::size_t>(o.limit)) : frames.frames.size();
    std::ostringstream csv;
    csv << std::setprecision(17);
    csv << "frame,collide,toc,tri_moving,tri_fixed,distance,point_moving_x,point_moving_y,point_moving_z,"
           "point_fixed_x,point_fixed_y,point_fixed_z,iterations,iterations_sphere,iterations_upper,"
           "iterations_exact,bv_tests,tri_tests,time_us,status\n";
    const auto run_start = Clock::now();
    double total_us = 0.0, worst_us = 0.0;
    std::size_t collisions = 0;
    std::vector<double> times(static_cast<std::size_t>(o.repeat));
    for (std::size_t k = 0; k < count; ++k) {
      const ccd::CcdQuery query{frames.frames[k].moving, frames.frames[k].fixed, threshold};
      ccd::CcdResult r;
      for (int rep = 0; rep < o.repeat; ++rep) {
        const auto t0 = Clock::now();
        r = method->query(query);
        times[rep] = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      }
      std::nth_element(times.begin(), times.begin() + o.repeat / 2, times.end());
      const double us = times[o.repeat / 2];
      total_us += us;
      worst_us = std::max(worst_us, us);
      collisions += r.collide ? 1 : 0;
      const auto& s = r.stats;
      csv << k << ',' << (r.collide ? 1 : 0) << ',' << r.toc << ',' << r.tri_moving << ',' << r.tri_fixed << ','
          << r.distance << ',' << r.point_moving.x() << ',' << r.point_moving.y() << ',' << r.point_moving.z() << ','
          << r.point_fixed.x() << ',' << r.point_fixed.y() << ',' << r.point_fixed.z() << ',' << s.total_iterations()
          << ',' << s.iterations[0] << ',' << s.iterations[1] << ',' << s.iterations[2] << ',' << s.bv_tests << ','
          << s.tri_tests << ',' << us << ',' << ccd::query_status_name(r.status) << '\n';
      if (!o.quiet && ((k + 1) % 20 == 0 || k + 1 == count))
        std::cerr << "\rccd-query: " << o.method << " frame " << (k + 1) << "/" << count << ", "
                  << std::fixed << std::setprecision(1)
                  << std::chrono::duration<double>(Clock::now() - run_start).count() << " s" << std::flush;
    }
    if (!o.quiet) {
      std::cerr << "\n"
                << std::fixed << std::setprecision(3) << "ccd-query: " << o.method << " on " << moving.name << " vs "
                << fixed.name << ": " << collisions << "/" << count << " frames collide, average "
                << total_us / count / 1000.0 << " ms, worst " << worst_us / 1000.0 << " ms a query; build "
                << build_ms << " ms; memory " << method->memory_bytes() << " bytes ("
                << static_cast<double>(method->memory_bytes()) / moving.triangle_count() << " per triangle)\n";
    }

    experiments::write_whole_file(o.csv, csv.str());
  } catch (const ccd::InputError& e) {
    std::cerr << "ccd-query: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "ccd-query: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
