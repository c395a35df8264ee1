// Google Benchmark driver of the shoot scenario (scenario.md): every method of the
// registry over every frame of a frames file, per model. One benchmark iteration runs all
// frames once; per frame the median over iterations is kept, and the run reports the
// average and worst of those medians, the colliding frames and the memory.
//
//   bench-shoot --models_dir=DIR --frames=FILE [--models=torusknot.obj,golf.obj]
//               [--methods=rssca,...] [--limit=N] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "ccd/mesh.h"
#include "frames.h"
#include "method_registry.h"

namespace {

struct Flags {
  std::string models_dir = "../shared/models";
  std::string frames = "../shared/bench/frames/shoot-1.json";
  std::vector<std::string> models = {"torusknot.obj", "golf.obj"};
  std::vector<std::string> methods;  // empty: every method in the registry
  long limit = -1;
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// Takes the driver's own flags out of argv, leaving Google Benchmark's.
Flags take_flags(int* argc, char** argv) {
  Flags f;
  int kept = 1;
  for (int i = 1; i < *argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const std::string& name) { return a.substr(name.size() + 3); };
    if (a.rfind("--models_dir=", 0) == 0) f.models_dir = value("models_dir");
    else if (a.rfind("--frames=", 0) == 0) f.frames = value("frames");
    else if (a.rfind("--models=", 0) == 0) f.models = split_list(value("models"));
    else if (a.rfind("--methods=", 0) == 0) f.methods = split_list(value("methods"));
    else if (a.rfind("--limit=", 0) == 0) f.limit = std::stol(value("limit"));
    else argv[kept++] = argv[i];
  }
  *argc = kept;
  if (f.methods.empty())
    for (const auto& m : experiments::method_registry()) f.methods.push_back(m.name);
  return f;
}

// What one (model, method) cell measured, for the summary after the run.
struct CellSummary {
  std::string model, method, status;
  std::size_t triangles = 0, memory = 0, frames = 0, collisions = 0;
  double average_ms = 0.0, worst_ms = 0.0;
};
std::vector<CellSummary> g_summaries;

void run_cell(benchmark::State& state, const ccd::Mesh* mesh, const std::string& method_name,
              const std::vector<experiments::Frame>* frames, double threshold, CellSummary* summary) {
  std::unique_ptr<ccd::CcdMethod> method;
  try {
    method = experiments::find_method(method_name).make(*mesh, *mesh, {});
  } catch (const ccd::NotApplicable& e) {
    summary->status = std::string("not applicable: ") + e.what();
    state.SkipWithError(summary->status.c_str());
    for (auto _ : state) {
    }
    return;
  }
  using Clock = std::chrono::steady_clock;
  std::vector<std::vector<double>> samples(frames->size());
  std::size_t collisions = 0;
  for (auto _ : state) {
    collisions = 0;
    for (std::size_t k = 0; k < frames->size(); ++k) {
      const ccd::CcdQuery query{(*frames)[k].moving, (*frames)[k].fixed, threshold};
      const auto t0 = Clock::now();
      const ccd::CcdResult r = method->query(query);
      samples[k].push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      benchmark::DoNotOptimize(r.toc);
      collisions += r.collide ? 1 : 0;
    }
  }
  double total = 0.0, worst = 0.0;
  for (auto& s : samples) {
    std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
    const double median = s[s.size() / 2];
    total += median;
    worst = std::max(worst, median);
  }
  summary->status = "ok";
  summary->triangles = mesh->triangle_count();
  summary->memory = method->memory_bytes();
  summary->frames = frames->size();
  summary->collisions = collisions;
  summary->average_ms = total / frames->size();
  summary->worst_ms = worst;
  state.counters["avg_ms"] = summary->average_ms;
  state.counters["worst_ms"] = summary->worst_ms;
  state.counters["collide"] = static_cast<double>(collisions);
  state.counters["memory_B"] = static_cast<double>(summary->memory);
  state.counters["B_per_tri"] = static_cast<double>(summary->memory) / summary->triangles;
}

// The goals the RSS-CA issue sets for this driver, checked against what ran.
void print_summary() {
  std::printf("\n%-14s %-13s %8s %9s %9s %8s %12s %9s\n", "model", "method", "collide", "avg_ms", "worst_ms",
              "frames", "memory_B", "B/tri");
  for (const CellSummary& s : g_summaries) {
    if (s.status != "ok") {
      std::printf("%-14s %-13s %s\n", s.model.c_str(), s.method.c_str(), s.status.c_str());
      continue;
    }
    std::printf("%-14s %-13s %8zu %9.3f %9.3f %8zu %12zu %9.1f\n", s.model.c_str(), s.method.c_str(), s.collisions,
                s.average_ms, s.worst_ms, s.frames, s.memory, static_cast<double>(s.memory) / s.triangles);
  }
  struct Goal {
    const char* model;
    double average_ms, worst_ms;  // <= 0: no goal
  };
  const Goal goals[] = {{"torusknot.obj", 0.8, 4.0}, {"golf.obj", 0.4, 0.0}};
  std::printf("\nRSS-CA goals (issue: RSS-CA): average and worst ms a query, at most 120 bytes a triangle\n");
  for (const CellSummary& s : g_summaries) {
    if (s.method != "rssca" || s.status != "ok") continue;
    const double per_tri = static_cast<double>(s.memory) / s.triangles;
    std::printf("  %-14s memory %6.1f B/tri (goal 120): %s\n", s.model.c_str(), per_tri, per_tri <= 120 ? "met" : "MISSED");
    for (const Goal& g : goals) {
      if (s.model != g.model) continue;
      std::printf("  %-14s average %.3f ms (goal %.1f): %s\n", s.model.c_str(), s.average_ms, g.average_ms,
                  s.average_ms <= g.average_ms ? "met" : "MISSED");
      if (g.worst_ms > 0)
        std::printf("  %-14s worst %.3f ms (goal %.1f): %s\n", s.model.c_str(), s.worst_ms, g.worst_ms,
                    s.worst_ms <= g.worst_ms ? "met" : "MISSED");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Flags flags = take_flags(&argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;

  std::vector<std::unique_ptr<ccd::Mesh>> meshes;
  experiments::FramesFile frames;
  try {
    frames = experiments::load_frames(flags.frames);
    if (flags.limit > 0 && static_cast<std::size_t>(flags.limit) < frames.frames.size())
      frames.frames.resize(static_cast<std::size_t>(flags.limit));
    for (const std::string& m : flags.methods) experiments::find_method(m);
    for (const std::string& name : flags.models) {
      auto mesh = std::make_unique<ccd::Mesh>(ccd::load_mesh(flags.models_dir + "/" + name));
      ccd::normalize_mesh(*mesh);
      meshes.push_back(std::move(mesh));
    }
  } catch (const std::exception& e) {
    std::cerr << "bench-shoot: " << e.what() << "\n";
    return 2;
  }
  g_summaries.reserve(meshes.size() * flags.methods.size());
  for (const auto& mesh : meshes)
    for (const std::string& method : flags.methods) {
      g_summaries.push_back({mesh->name, method, "not run"});
      CellSummary* summary = &g_summaries.back();
      benchmark::RegisterBenchmark(("shoot/" + mesh->name + "/" + method).c_str(), run_cell, mesh.get(), method,
                                   &frames.frames, frames.threshold, summary)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(1.0)
          ->UseRealTime();
    }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_summary();
  return 0;
}
