// fast-decompose: FAST's offline preprocessing of each model (convex surface
// decomposition and hull tree), written to the cache FastCa reads; reports the time and
// the number of convex pieces.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <iostream>
#include <string>
#include <vector>

#include "ccd/method.h"
#include "fast/preprocess.h"

namespace {

constexpr const char* kUsage = R"(usage: fast-decompose [--cache DIR] [--csv FILE] [--no-normalize]
                      [--decomposition virtual_faces|depth] MODEL...
Builds the FAST-like baseline's convex decomposition and hull tree of each model and writes
it to DIR (default $FAST_CACHE_DIR, else results/cache/fast), keyed by the mesh's content
and the decomposition (default virtual_faces, as the fast method's setting of that name).
Models are normalised as ccd-query does (scenario.md) unless --no-normalize. --csv writes
one row per model: model, triangles, status, decomposition, pieces, decomposition_s (welding,
manifold check, decomposition), hull_tree_s, preprocess_s (their sum), note.
Exit status: 0 done, 2 bad usage or input, 3 some model is not a closed 2-manifold.
)";

}  // namespace

int main(int argc, char** argv) {
  std::string cache = fast::default_cache_dir();
  std::string csv_path;
  bool normalize = true;
  fast::PatchBound bound = fast::DecompositionOptions{}.bound;
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--cache" && i + 1 < argc) cache = argv[++i];
    else if (a == "--csv" && i + 1 < argc) csv_path = argv[++i];
    else if (a == "--no-normalize") normalize = false;
    else if (a == "--decomposition" && i + 1 < argc) {
      try {
        bound = fast::patch_bound_from_name(argv[++i]);
      } catch (const std::invalid_argument& e) {
        std::cerr << "fast-decompose: " << e.what() << "\n";
        return 2;
      }
    }
    else if (!a.empty() && a[0] == '-') {
      std::cerr << "fast-decompose: unknown flag '" << a << "'\n" << kUsage;
      return 2;
    } else models.push_back(a);
  }
  if (models.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  int status = 0;
  std::ostringstream csv;
  csv << std::setprecision(10) << "model,triangles,status,decomposition,pieces,decomposition_s,hull_tree_s,preprocess_s,note\n";
  for (const std::string& path : models) {
    try {
      ccd::Mesh mesh = ccd::load_mesh(path);
      if (normalize) ccd::normalize_mesh(mesh);
      const fast::Preprocessed p = fast::preprocess(mesh, cache, bound, /*rebuild=*/true);
      const fast::HullTree& t = *p.tree;
      std::cout << mesh.name << ": " << mesh.triangle_count() << " triangles, " << p.stats.pieces << " convex pieces ("
                << fast::patch_bound_name(bound) << "), decomposition " << p.stats.decomposition_seconds << " s, hull tree "
                << p.stats.tree_seconds << " s (" << t.node_count() << " nodes, depth " << t.depth() << ", "
                << t.hull_vertex_count() << " hull vertices, " << t.memory_bytes() << " bytes) -> "
                << p.stats.cache_file << "\n";
      csv << mesh.name << ',' << mesh.triangle_count() << ",ok," << fast::patch_bound_name(bound) << ','
          << p.stats.pieces << ',' << p.stats.decomposition_seconds << ',' << p.stats.tree_seconds << ','
          << p.stats.preprocess_seconds() << ",\n";
    } catch (const ccd::NotApplicable& e) {
      std::cout << path << ": not applicable: " << e.what() << "\n";
      std::string why = e.what();
      std::replace(why.begin(), why.end(), ',', ';');
      csv << std::filesystem::path(path).filename().string() << ",,not_applicable," << fast::patch_bound_name(bound)
          << ",,,,," << why << '\n';
      status = 3;
    } catch (const ccd::InputError& e) {
      std::cerr << "fast-decompose: " << e.what() << "\n";
      return 2;
    }
  }
  if (!csv_path.empty()) {
    std::ofstream out(csv_path + ".partial");
    out << csv.str();
    out.close();
    if (!out || std::rename((csv_path + ".partial").c_str(), csv_path.c_str()) != 0) {
      std::cerr << "fast-decompose: " << csv_path << ": cannot write\n";
      return 2;
    }
  }
  return status;
}
