// ccd-bench: the Google Benchmark driver of every scenario. One benchmark per (scenario,
// frame set, model, method) cell; one benchmark iteration runs all of the cell's frames once, in
// order, and each frame keeps the median of its times over every iteration of the cell. With
// --rounds, a cell's iterations come in rounds and the rounds of all cells run in a random
// order, so a slow spell of the machine falls on every method alike. Every answer is classed
// against the reference (reference.h), computed and stored on first use.
// Usage and flags: README.md ("The benchmark driver"), or ccd-bench --help.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <unistd.h>

#include "ccd/mesh.h"
#include "command_line.h"
#include "frames.h"
#include "method_registry.h"
#include "model_pair.h"
#include "output_file.h"
#include "reference.h"

namespace {

constexpr const char* kUsage = R"(usage: ccd-bench [--scenario=NAME] [--frames=PATH] [--models_dir=DIR] [--models=a.obj,...]
                 [--methods=rssca,... | --skip_methods=fcl,...] [--reference_dir=DIR] [--out=FILE.csv] [--models_out=FILE.csv]
                 [--limit=N] [--min_time=S] [--rounds=N] [--threshold=X] [--set=[METHOD:]KEY=VALUE]...
                 [--goals]
                 [Google Benchmark flags]
  --scenario=NAME     the scenario's name in the rows (default shoot)
  --frames=PATH       frames file; '{model}' in it stands for the model's name without extension
                      (default ../shared/bench/frames/shoot-1.json)
  --models_dir=DIR    where the models are (default ../shared/models)
  --models=LIST       model files in DIR (default torusknot.obj,golf.obj)
  --methods=LIST      methods (default: every method of the registry)
  --skip_methods=LIST every method of the registry but these (not with --methods)
  --reference_dir=DIR reference answers, DIR/<frames name>/<model name>.csv, computed when missing
                      (default results/reference)
  --out=FILE          per-frame rows (default: none); '{method}' in it: one file per method
  --models_out=FILE   one row per model and method: build time, memory (default: none); '{method}'
                      as in --out
  --limit=N           only the first N frames
  --min_time=S        least time each cell's frames are repeated for (default 1)
  --rounds=N          each cell runs its frames in N rounds of min_time/N, the rounds of all the
                      cells in a random order, so that methods compared on a model are timed in
                      the same spells of the machine (default 1: cell after cell)
  --threshold=X       contact distance (default: the frames file's); the reference of another
                      threshold is stored as <model name>-threshold-X.csv
  --set=KEY=VALUE     a method setting, repeatable (given to every method run)
  --set=METHOD:KEY=VALUE  a setting given to that method only (over a KEY given to every method)
  --goals             print the RSS-CA issues' targets against what was measured, per cell
                      (experiments/checks/check_goals.py on this run's rows)
The frame set of a row is the frames file's name without extension (shoot-1, drop-bunny).
)";

struct Flags {
  std::string scenario = "shoot";
  std::string frames = "../shared/bench/frames/shoot-1.json";
  std::string models_dir = "../shared/models";
  std::vector<std::string> models = {"torusknot.obj", "golf.obj"};
  std::vector<std::string> methods, skip_methods;
  std::string reference_dir = "results/reference";
  std::string out, models_out;
  long limit = -1;
  double min_time = 1.0;
  long rounds = 1;
  double threshold = -1.0;  // <= 0: the frames file's
  ccd::MethodSettings settings;                             // every method's
  std::map<std::string, ccd::MethodSettings> method_settings;  // one method's, by name
  bool goals = false;
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

[[noreturn]] void usage_error(const std::string& message) {
  std::cerr << "ccd-bench: " << message << "\n" << kUsage;
  std::exit(2);
}

// Takes the driver's own flags out of argv, leaving Google Benchmark's.
Flags take_flags(int* argc, char** argv) try {
  Flags f;
  int kept = 1;
  for (int i = 1; i < *argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    const std::string name = a.substr(0, eq), value = eq == std::string::npos ? "" : a.substr(eq + 1);
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (name == "--scenario") f.scenario = value;
    else if (name == "--frames") f.frames = value;
    else if (name == "--models_dir") f.models_dir = value;
    else if (name == "--models") f.models = split_list(value);
    else if (name == "--methods") f.methods = split_list(value);
    else if (name == "--skip_methods") f.skip_methods = split_list(value);
    else if (name == "--reference_dir") f.reference_dir = value;
    else if (name == "--out") f.out = value;
    else if (name == "--models_out") f.models_out = value;
    else if (name == "--limit") f.limit = experiments::positive_count(name, value);
    else if (name == "--min_time") f.min_time = experiments::positive_number(name, value);
    else if (name == "--rounds") f.rounds = experiments::positive_count(name, value);
    else if (name == "--threshold") f.threshold = experiments::positive_number(name, value);
    else if (name == "--set") {
      const auto kv = value.find('=');
      if (kv == std::string::npos || kv == 0) usage_error("--set expects KEY=VALUE, got '" + value + "'");
      const std::string key = value.substr(0, kv);
      const auto colon = key.find(':');
      if (colon == std::string::npos) f.settings[key] = value.substr(kv + 1);
      else if (colon == 0 || colon + 1 == key.size())
        usage_error("--set expects METHOD:KEY=VALUE, got '" + value + "'");
      else f.method_settings[key.substr(0, colon)][key.substr(colon + 1)] = value.substr(kv + 1);
    }
    else if (a == "--goals") f.goals = true;
    else argv[kept++] = argv[i];
  }
  *argc = kept;
  if (!f.skip_methods.empty() && !f.methods.empty()) usage_error("--methods and --skip_methods: give one of them");
  for (const std::string& skipped : f.skip_methods) experiments::find_method(skipped);  // a name it knows
  if (f.methods.empty()) {
    for (const auto& m : experiments::method_registry())
      if (std::find(f.skip_methods.begin(), f.skip_methods.end(), m.name) == f.skip_methods.end())
        f.methods.push_back(m.name);
    if (f.methods.empty()) usage_error("--skip_methods leaves no method to run");
  }
  for (const auto& [method, settings] : f.method_settings)
    if (std::find(f.methods.begin(), f.methods.end(), method) == f.methods.end())
      usage_error("--set " + method + ":" + settings.begin()->first + "=...: '" + method + "' is not among --methods");
  return f;
} catch (const std::invalid_argument& e) {
  usage_error(e.what());
}

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// `path` with '{name}' in it replaced by `value` (the first one; a path without it as it is).
std::string with_field(std::string path, const std::string& name, const std::string& value) {
  if (const auto at = path.find("{" + name + "}"); at != std::string::npos) path.replace(at, name.size() + 2, value);
  return path;
}

// One model with its frames and their reference answers.
struct ModelCase {
  ccd::Mesh mesh;
  std::string frame_set;  // the frames file's stem
  experiments::FramesFile frames;
  std::vector<experiments::ReferenceAnswer> references;
  std::unique_ptr<experiments::ReferenceOracle> oracle;
};

// What one (model, method) cell measured. Google Benchmark calls a cell more than once (to
// find how many iterations fill its time, and once a round); the method is built at the
// first call and kept, and every iteration of every call is a sample.
struct Cell {
  ModelCase* model = nullptr;
  std::string method;
  ccd::MethodSettings settings;
  std::string status = "not run";  // ok, not_applicable, error
  std::string note;                // why, when not ok
  std::unique_ptr<ccd::CcdMethod> built;
  double build_ms = 0.0;
  std::size_t memory = 0;
  std::vector<ccd::CcdResult> results;
  std::vector<std::vector<double>> times_us;  // per frame, one sample per iteration, sorted
  std::vector<experiments::Verdict> verdicts;
  std::vector<double> reference_distance;     // the reference's distance at each reported toc

  double median_us(std::size_t k) const { return times_us[k][times_us[k].size() / 2]; }
  double average_ms() const {
    double total = 0.0;
    for (std::size_t k = 0; k < times_us.size(); ++k) total += median_us(k);
    return times_us.empty() ? 0.0 : total / times_us.size() / 1000.0;
  }
  double worst_ms() const {
    double worst = 0.0;
    for (std::size_t k = 0; k < times_us.size(); ++k) worst = std::max(worst, median_us(k));
    return worst / 1000.0;
  }
};

using Clock = std::chrono::steady_clock;
Clock::time_point g_start;
std::size_t g_started = 0, g_cells = 0;  // for the progress line

// The cell's method, built at its first call (with a progress line), or why it is not.
void build_cell(Cell* cell) {
  const ModelCase& model = *cell->model;
  std::cerr << "ccd-bench: cell " << ++g_started << "/" << g_cells << " " << model.frame_set << " / "
            << model.mesh.name << " / " << cell->method << ", " << std::fixed << std::setprecision(0)
            << std::chrono::duration<double>(Clock::now() - g_start).count() << " s so far\n"
            << std::defaultfloat;
  const auto build_start = Clock::now();
  try {
    cell->built = experiments::find_method(cell->method).make(model.mesh, model.mesh, cell->settings);
    cell->status = "ok";
  } catch (const ccd::NotApplicable& e) {
    cell->status = "not_applicable";
    cell->note = e.what();
  } catch (const std::exception& e) {
    cell->status = "error";
    cell->note = e.what();
  }
  cell->build_ms = std::chrono::duration<double, std::milli>(Clock::now() - build_start).count();
  cell->results.assign(model.frames.frames.size(), {});
  cell->times_us.assign(model.frames.frames.size(), {});
}

void run_cell(benchmark::State& state, Cell* cell) {
  if (cell->status == "not run") build_cell(cell);
  if (cell->status != "ok") {
    state.SkipWithError((cell->status + ": " + cell->note).c_str());
    for (auto _ : state) {
    }
    return;
  }
  const ModelCase& model = *cell->model;
  const auto& frames = model.frames.frames;
  ccd::CcdMethod& method = *cell->built;
  for (auto _ : state) {
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const ccd::CcdQuery query{frames[k].moving, frames[k].fixed, model.frames.threshold};
      const auto t0 = Clock::now();
      ccd::CcdResult r = method.query(query);
      const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      cell->times_us[k].push_back(us - 1e6 * r.stats.feature_seconds);
      benchmark::DoNotOptimize(r);
      cell->results[k] = std::move(r);
    }
  }
  cell->memory = method.memory_bytes();
  for (auto& s : cell->times_us) std::sort(s.begin(), s.end());
  std::size_t collide = 0;
  for (const auto& r : cell->results) collide += r.collide ? 1 : 0;
  // The cell's samples so far (with --rounds, this round's and the rounds' before).
  state.counters["avg_ms"] = cell->average_ms();
  state.counters["worst_ms"] = cell->worst_ms();
  state.counters["collide"] = static_cast<double>(collide);
  state.counters["memory_B"] = static_cast<double>(cell->memory);
}

// Each answer against the reference, with the reference's own distance at the reported time.
void classify_cell(Cell& cell) {
  if (cell.status != "ok") return;
  const ModelCase& model = *cell.model;
  for (std::size_t k = 0; k < cell.results.size(); ++k) {
    const ccd::CcdResult& r = cell.results[k];
    const ccd::CcdQuery query{model.frames.frames[k].moving, model.frames.frames[k].fixed, model.frames.threshold};
    const double d = r.collide ? model.oracle->distance_at(query, r.toc) : NAN;
    cell.reference_distance.push_back(d);
    cell.verdicts.push_back(experiments::classify(model.references[k], r, d, query.threshold));
  }
}

// Per-frame rows, with each answer's verdict against the reference; of one method's cells
// when `method` is not empty.
std::string frame_rows(const std::string& scenario, const std::vector<Cell>& cells, const std::string& method = "") {
  std::ostringstream csv;
  csv << std::setprecision(17)
      << "scenario,frame_set,model,method,frame,collide,toc,tri_moving,tri_fixed,distance,iterations,iterations_sphere,"
         "iterations_upper,iterations_exact,bv_tests,tri_tests,time_us,time_us_min,repeats,status,verdict,"
         "toc_error,reference_distance,t_thr,t_touch,note\n";
  for (const Cell& cell : cells) {
    if (!method.empty() && cell.method != method) continue;
    const ModelCase& model = *cell.model;
    const std::string head = scenario + "," + model.frame_set + "," + model.mesh.name + "," + cell.method + ",";
    if (cell.status != "ok") {
      csv << head << "-1,,,,,,,,,,,,,,0," << cell.status << "," << cell.status << ",,,,,"
          << experiments::csv_text(cell.note) << "\n";
      continue;
    }
    for (std::size_t k = 0; k < cell.results.size(); ++k) {
      const ccd::CcdResult& r = cell.results[k];
      const experiments::ReferenceAnswer& ref = model.references[k];
      const double ref_distance = cell.reference_distance[k];
      const experiments::Verdict v = cell.verdicts[k];
      const auto& s = r.stats;
      const auto& t = cell.times_us[k];
      csv << head << k << ',' << (r.collide ? 1 : 0) << ',' << r.toc << ',' << r.tri_moving << ',' << r.tri_fixed << ','
          << r.distance << ',' << s.total_iterations() << ',' << s.iterations[0] << ',' << s.iterations[1] << ','
          << s.iterations[2] << ',' << s.bv_tests << ',' << s.tri_tests << ',' << cell.median_us(k) << ',' << t.front()
          << ',' << t.size() << ',' << ccd::query_status_name(r.status) << ',' << experiments::verdict_name(v) << ',';
      if (r.collide && ref.t_thr >= 0.0) csv << r.toc - ref.t_thr;
      csv << ',' << ref_distance << ',' << ref.t_thr << ',' << ref.t_touch << ",\n";
    }
  }
  return csv.str();
}

std::string model_rows(const std::string& scenario, const std::vector<Cell>& cells, const std::string& method = "") {
  std::ostringstream csv;
  csv << std::setprecision(10)
      << "scenario,frame_set,model,method,triangles,status,build_ms,memory_bytes,bytes_per_triangle,note\n";
  for (const Cell& c : cells) {
    if (!method.empty() && c.method != method) continue;
    const std::size_t n = c.model->mesh.triangle_count();
    csv << scenario << ',' << c.model->frame_set << ',' << c.model->mesh.name << ',' << c.method << ',' << n << ','
        << c.status << ',';
    if (c.status == "ok") csv << c.build_ms << ',' << c.memory << ',' << static_cast<double>(c.memory) / n;
    else csv << ",,";
    csv << ',' << experiments::csv_text(c.note) << '\n';
  }
  return csv.str();
}

// Writes rows("") to `path`, or with '{method}' in it rows(m) to a file of each method m.
template <class Rows>
void write_rows(const std::string& path, const std::vector<std::string>& methods, Rows rows) {
  if (path.empty()) return;
  if (path.find("{method}") == std::string::npos) return experiments::write_whole_file(path, rows(""));
  for (const std::string& m : methods) experiments::write_whole_file(with_field(path, "method", m), rows(m));
}

// The RSS-CA issues' targets against this run's rows, by the one definition of them,
// experiments/checks/check_goals.py (`make goals` runs it on a merged results folder).
// Returns 0, or 1 when the script failed (a missed target is not a failure).
int print_goals(const std::string& scenario, const std::vector<Cell>& cells) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("ccd-bench-goals-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string rows = (dir / "rows.csv").string(), models = (dir / "models.csv").string();
  experiments::write_whole_file(rows, frame_rows(scenario, cells));
  experiments::write_whole_file(models, model_rows(scenario, cells));
  std::fflush(stdout);
  const std::string command =
      std::string(CCD_PYTHON) + " " + CCD_GOALS_SCRIPT + " --rows " + rows + " --models " + models;
  const int status = std::system(command.c_str());
  fs::remove_all(dir);
  if (status != 0) std::cerr << "ccd-bench: '" << command << "' failed\n";
  return status == 0 ? 0 : 1;
}

// Per model and method: collisions, average and worst ms, memory, and the verdicts that
// are not 'correct', by kind.
void print_summary(const std::vector<Cell>& cells) {
  std::printf("\n%-16s %-13s %8s %9s %9s %12s  %s\n", "model", "method", "collide", "avg_ms", "worst_ms", "memory_B",
              "verdicts not correct");
  for (const Cell& c : cells) {
    if (c.status != "ok") {
      std::printf("%-16s %-13s %s: %s\n", c.model->mesh.name.c_str(), c.method.c_str(), c.status.c_str(), c.note.c_str());
      continue;
    }
    std::size_t collide = 0;
    for (const auto& r : c.results) collide += r.collide ? 1 : 0;
    std::map<std::string, int> wrong;
    for (experiments::Verdict v : c.verdicts)
      if (v != experiments::Verdict::correct) ++wrong[experiments::verdict_name(v)];
    std::string wrong_text;
    for (const auto& [name, n] : wrong) wrong_text += name + " " + std::to_string(n) + "  ";
    std::printf("%-16s %-13s %8zu %9.3f %9.3f %12zu  %s\n", c.model->mesh.name.c_str(), c.method.c_str(), collide,
                c.average_ms(), c.worst_ms(), c.memory, wrong_text.empty() ? "none" : wrong_text.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Flags flags = take_flags(&argc, argv);
  // Rounds of every cell in a random order: Google Benchmark's random interleaving (a flag
  // given after it still wins).
  std::vector<char*> args(argv, argv + argc);
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  if (flags.rounds > 1) args.insert(args.begin() + 1, interleave.data());
  int arg_count = static_cast<int>(args.size());
  benchmark::Initialize(&arg_count, args.data());
  if (benchmark::ReportUnrecognizedArguments(arg_count, args.data())) return 2;

  std::vector<std::unique_ptr<ModelCase>> models;
  try {
    for (const std::string& m : flags.methods) experiments::find_method(m);
    for (const std::string& name : flags.models) {
      auto c = std::make_unique<ModelCase>();
      c->mesh = experiments::load_model(flags.models_dir + "/" + name, true);
      const std::string frames_path = with_field(flags.frames, "model", stem(name));
      c->frames = experiments::load_frames(frames_path);
      c->frame_set = stem(frames_path);
      const bool own_threshold = flags.threshold > 0.0 && flags.threshold != c->frames.threshold;
      if (flags.threshold > 0.0) c->frames.threshold = flags.threshold;
      if (flags.limit > 0 && static_cast<std::size_t>(flags.limit) < c->frames.frames.size())
        c->frames.frames.resize(static_cast<std::size_t>(flags.limit));
      c->oracle = std::make_unique<experiments::ReferenceOracle>(c->mesh, c->mesh);
      // The reference, computed once per frames file and model and stored.
      std::ostringstream ref_name;
      ref_name << stem(name);
      if (own_threshold) ref_name << "-threshold-" << c->frames.threshold;
      const std::filesystem::path ref_path =
          std::filesystem::path(flags.reference_dir) / c->frame_set / (ref_name.str() + ".csv");
      if (std::filesystem::exists(ref_path)) c->references = experiments::read_references(ref_path.string());
      if (c->references.size() < c->frames.frames.size()) {
        std::cerr << "ccd-bench: computing the reference for " << name << " on " << frames_path << " ("
                  << c->frames.frames.size() << " frames) into " << ref_path.string() << "\n";
        c->references = experiments::reference_answers(*c->oracle, c->frames.frames, c->frames.frames.size(),
                                                       c->frames.threshold, 1e-9, "ccd-bench: " + name);
        std::filesystem::create_directories(ref_path.parent_path());
        experiments::write_whole_file(ref_path.string(), experiments::references_csv(c->references));
      }
      models.push_back(std::move(c));
    }
  } catch (const std::exception& e) {
    std::cerr << "ccd-bench: " << e.what() << "\n";
    return 2;
  }

  std::vector<Cell> cells;
  cells.reserve(models.size() * flags.methods.size());
  for (const auto& model : models)
    for (const std::string& method : flags.methods) {
      Cell& cell = cells.emplace_back();
      cell.model = model.get();
      cell.method = method;
      cell.settings = flags.settings;
      if (const auto own = flags.method_settings.find(method); own != flags.method_settings.end())
        for (const auto& [key, value] : own->second) cell.settings[key] = value;  // over every method's
      auto* b = benchmark::RegisterBenchmark(
          (flags.scenario + "/" + model->frame_set + "/" + stem(model->mesh.name) + "/" + method).c_str(), run_cell,
          &cell);
      b->Unit(benchmark::kMillisecond)->MinTime(flags.min_time / static_cast<double>(flags.rounds))->UseRealTime();
      if (flags.rounds > 1) b->Repetitions(static_cast<int>(flags.rounds));
    }
  g_cells = cells.size();
  g_start = std::chrono::steady_clock::now();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  try {
    for (Cell& c : cells) classify_cell(c);
    write_rows(flags.out, flags.methods, [&](const std::string& m) { return frame_rows(flags.scenario, cells, m); });
    write_rows(flags.models_out, flags.methods,
               [&](const std::string& m) { return model_rows(flags.scenario, cells, m); });
    print_summary(cells);
    return flags.goals ? print_goals(flags.scenario, cells) : 0;
  } catch (const std::exception& e) {
    std::cerr << "ccd-bench: " << e.what() << "\n";
    return 2;
  }
}
