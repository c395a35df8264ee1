// ccd-stability-gen: writes the stability set (stability_cases.h) into a folder: one mesh
// pair (OBJ) and one frames file per case, and cases.csv with each case's known answer.
//
//   ccd-stability-gen --out DIR [--reference] [--quiet]
//   ccd-stability-gen --distance CASE --dir DIR --times T1,T2,...
//
// --reference runs the reference oracle (reference.h: FCL's distance with certified time
// subdivision) on every case that has geometry: cases without a closed form take their
// answer from it, the others are cross-checked against it (column reference_agrees).
// --distance prints, for the case's files in DIR, the distance at each time: the closed
// form (nan when the case has none) and the reference oracle's, for run_stability.py's
// independent check of a reported time of contact.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "ccd/mesh.h"
#include "frames.h"
#include "output_file.h"
#include "reference.h"
#include "stability_cases.h"

namespace {

constexpr const char* kUsage = R"(usage: ccd-stability-gen --out DIR [--reference] [--quiet]
       ccd-stability-gen --distance CASE --dir DIR --times T1,T2,...
Writes the stability cases (meshes, frames, cases.csv with the known answers) into DIR;
--reference also runs the reference oracle on each case (answers of the cases without a
closed form; a cross-check of the others). --distance prints "t,analytic,reference" for
the case's files in DIR. Exit status: 0 done, 1 a self-check failed, 2 bad usage.
)";

[[noreturn]] void usage_error(const std::string& message) {
  std::cerr << "ccd-stability-gen: " << message << "\n" << kUsage;
  std::exit(2);
}

std::string num(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

// The time of an answer, -1 for never, as cases.csv writes it.
std::string time_field(double t) { return t < 0.0 ? "-1" : num(t); }

ccd::CcdQuery query_of(const experiments::Frame& f, double threshold) { return {f.moving, f.fixed, threshold}; }

bool same_time(double a, double b, double tolerance) {
  if (a < 0.0 || b < 0.0) return a < 0.0 && b < 0.0;
  return std::abs(a - b) <= tolerance;
}

struct Loaded {
  ccd::Mesh moving, fixed;
  experiments::FramesFile frames;
};

Loaded load_case(const experiments::StabilityCase& c, const std::filesystem::path& dir) {
  return {ccd::load_mesh((dir / c.moving_file()).string()), ccd::load_mesh((dir / c.fixed_file()).string()),
          experiments::load_frames((dir / c.frames_file()).string())};
}

// What assimp read back must be the geometry written: same triangles, same coordinates.
std::string check_mesh(const experiments::CaseMesh& written, const ccd::Mesh& read) {
  if (read.triangle_count() != written.triangles.size())
    return written.file + ": read " + std::to_string(read.triangle_count()) + " triangles, wrote " +
           std::to_string(written.triangles.size());
  for (std::size_t t = 0; t < written.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (read.vertices[read.triangles[t][k]] != written.vertices[written.triangles[t][k]])
        return written.file + ": triangle " + std::to_string(t) + " reads back different coordinates";
  return "";
}

int generate(const std::filesystem::path& dir, bool reference, bool quiet) {
  std::filesystem::create_directories(dir);
  const auto cases = experiments::stability_cases();
  std::ostringstream csv;
  csv << "case,category,moving,fixed,frames,threshold,expected,source,t_thr,t_touch,min_distance,offender,"
         "ref_t_thr,ref_t_touch,ref_uncertain,reference_agrees,description\n";
  int failures = 0;
  auto fail = [&](const std::string& name, const std::string& what) {
    std::cerr << "ccd-stability-gen: " << name << ": self-check failed: " << what << "\n";
    ++failures;
  };
  for (experiments::StabilityCase c : cases) {
    if (c.write_moving) experiments::write_whole_file((dir / c.moving_file()).string(), experiments::obj_text(c.moving));
    else std::filesystem::remove(dir / c.moving_file());
    experiments::write_whole_file((dir / c.fixed_file()).string(), experiments::obj_text(c.fixed));
    experiments::write_whole_file((dir / c.frames_file()).string(), experiments::frames_text(c));

    std::string ref_thr, ref_touch, ref_uncertain, agrees;
    if (c.expected == experiments::Expected::refusal) {
      // A bad-input case must really be bad: loading it throws, naming the offending file.
      try {
        load_case(c, dir);
        fail(c.name, "the input loads without an error");
      } catch (const ccd::InputError& e) {
        if (std::string(e.what()).find(c.offender) == std::string::npos)
          fail(c.name, std::string("the error does not name ") + c.offender + ": " + e.what());
      }
    } else {
      const Loaded in = load_case(c, dir);
      for (const auto& [mesh, read] : {std::pair{&c.moving, &in.moving}, std::pair{&c.fixed, &in.fixed}}) {
        const std::string problem = check_mesh(*mesh, *read);
        if (!problem.empty()) fail(c.name, problem);
      }
      if (in.frames.threshold != c.threshold) fail(c.name, "the frames file's threshold reads back different");
      const ccd::CcdQuery query = query_of(in.frames.frames.at(0), c.threshold);
      // The closed form at its own answer: the threshold at t_thr (unless the models start
      // within it) and 0 at t_touch.
      if (c.distance) {
        if (c.t_thr > 0.0 && std::abs(c.distance(c.t_thr) - c.threshold) > 1e-6 * c.threshold)
          fail(c.name, "closed-form distance at t_thr is " + num(c.distance(c.t_thr)));
        if (c.t_touch >= 0.0 && c.distance(c.t_touch) > 1e-9 * c.threshold)
          fail(c.name, "closed-form distance at t_touch is " + num(c.distance(c.t_touch)));
      }
      if (reference) {
        experiments::ReferenceOracle oracle(in.moving, in.fixed);
        const experiments::ReferenceAnswer r = oracle.answer(query);
        ref_thr = time_field(r.t_thr);
        ref_touch = time_field(r.t_touch);
        ref_uncertain = std::to_string(r.uncertain_intervals);
        if (c.source == "reference") {
          c.expected = r.t_thr >= 0.0 ? experiments::Expected::contact : experiments::Expected::none;
          c.t_thr = r.t_thr;
          c.t_touch = r.t_touch;
          agrees = "yes";
        } else {
          // Times agree to 1e-6 (the reference's resolution is 1e-9; FCL's distances are
          // accurate to far better than the threshold at these sizes).
          const bool ok = same_time(r.t_thr, c.t_thr, 1e-6) && same_time(r.t_touch, c.t_touch, 1e-6);
          // And the distances along the motion, up to the first touch.
          double worst = 0.0;
          if (c.distance) {
            const double end = c.t_touch >= 0.0 ? c.t_touch : 1.0;
            for (int k = 0; k <= 16; ++k) {
              const double t = end * k / 16.0;
              worst = std::max(worst, std::abs(oracle.distance_at(query, t) - c.distance(t)));
            }
          }
          const bool close = worst <= 1e-6 * c.threshold + 1e-12;
          agrees = ok && close ? "yes" : "no";
          if (!ok || !close)
            std::cerr << "ccd-stability-gen: " << c.name << ": the reference disagrees with the closed form (t_thr "
                      << ref_thr << " vs " << time_field(c.t_thr) << ", t_touch " << ref_touch << " vs "
                      << time_field(c.t_touch) << ", worst distance difference " << worst << ")\n";
        }
      }
    }
    csv << c.name << ',' << c.category << ',' << c.moving_file() << ',' << c.fixed_file() << ',' << c.frames_file()
        << ',' << num(c.threshold) << ',' << experiments::expected_name(c.expected) << ','
        << (c.source == "reference" && !reference ? "reference (not run: use --reference)" : c.source) << ','
        << (c.expected == experiments::Expected::contact || c.expected == experiments::Expected::none
                ? time_field(c.t_thr)
                : "")
        << ','
        << (c.expected == experiments::Expected::contact || c.expected == experiments::Expected::none
                ? time_field(c.t_touch)
                : "")
        << ',' << (c.min_distance >= 0.0 ? num(c.min_distance) : "") << ',' << c.offender << ',' << ref_thr << ','
        << ref_touch << ',' << ref_uncertain << ',' << agrees << ",\"" << c.description << "\"\n";
    if (!quiet) std::cerr << "ccd-stability-gen: " << c.name << ": " << experiments::expected_name(c.expected) << "\n";
  }
  experiments::write_whole_file((dir / "cases.csv").string(), csv.str());
  if (!quiet) std::cerr << "ccd-stability-gen: " << cases.size() << " cases in " << dir.string() << "\n";
  return failures == 0 ? 0 : 1;
}

int distances(const std::string& name, const std::filesystem::path& dir, const std::string& times) {
  for (const experiments::StabilityCase& c : experiments::stability_cases()) {
    if (c.name != name) continue;
    if (c.expected == experiments::Expected::refusal) usage_error("case '" + name + "' is bad input: no distance");
    const Loaded in = load_case(c, dir);
    experiments::ReferenceOracle oracle(in.moving, in.fixed);
    const ccd::CcdQuery query = query_of(in.frames.frames.at(0), c.threshold);
    std::cout << "t,analytic,reference\n" << std::setprecision(17);
    std::stringstream list(times);
    for (std::string item; std::getline(list, item, ',');) {
      char* end = nullptr;
      const double t = std::strtod(item.c_str(), &end);
      if (end == item.c_str() || *end != '\0' || !(t >= 0.0 && t <= 1.0)) usage_error("bad time '" + item + "'");
      std::cout << t << ',' << (c.distance ? c.distance(t) : std::nan("")) << ',' << oracle.distance_at(query, t)
                << '\n';
    }
    return 0;
  }
  usage_error("no case named '" + name + "'");
}

}  // namespace

int main(int argc, char** argv) {
  std::string out, dir, distance_case, times;
  bool reference = false, quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (flag == "--out") out = value();
    else if (flag == "--reference") reference = true;
    else if (flag == "--quiet") quiet = true;
    else if (flag == "--distance") distance_case = value();
    else if (flag == "--dir") dir = value();
    else if (flag == "--times") times = value();
    else usage_error("unknown flag '" + flag + "'");
  }
  try {
    if (!distance_case.empty()) {
      if (dir.empty() || times.empty()) usage_error("--distance needs --dir and --times");
      return distances(distance_case, dir, times);
    }
    if (out.empty()) usage_error("--out is required");
    return generate(out, reference, quiet);
  } catch (const std::exception& e) {
    std::cerr << "ccd-stability-gen: " << e.what() << "\n";
    return 2;
  }
}
