// fast-decompose: FAST's offline preprocessing of each model (convex surface
// decomposition and hull tree), written to the cache FastCa reads; reports the time and
// the number of convex pieces.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "ccd/method.h"
#include "fast/preprocess.h"

namespace {

constexpr const char* kUsage = R"(usage: fast-decompose [--cache DIR] [--no-normalize] MODEL...
Builds the FAST-like baseline's convex decomposition and hull tree of each model and writes
it to DIR (default $FAST_CACHE_DIR, else results/cache/fast), keyed by the mesh's content.
Models are normalised as ccd-query does (scenario.md) unless --no-normalize.
Exit status: 0 done, 2 bad usage or input, 3 some model is not a closed 2-manifold.
)";

}  // namespace

int main(int argc, char** argv) {
  std::string cache = fast::default_cache_dir();
  bool normalize = true;
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--cache" && i + 1 < argc) cache = argv[++i];
    else if (a == "--no-normalize") normalize = false;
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
  for (const std::string& path : models) {
    try {
      ccd::Mesh mesh = ccd::load_mesh(path);
      if (normalize) ccd::normalize_mesh(mesh);
      const fast::Preprocessed p = fast::preprocess(mesh, cache, /*rebuild=*/true);
      const fast::HullTree& t = *p.tree;
      std::cout << mesh.name << ": " << mesh.triangle_count() << " triangles, " << p.stats.pieces
                << " convex pieces, decomposition " << p.stats.decomposition_seconds << " s, hull tree "
                << p.stats.tree_seconds << " s (" << t.node_count() << " nodes, depth " << t.depth() << ", "
                << t.hull_vertex_count() << " hull vertices, " << t.memory_bytes() << " bytes) -> "
                << p.stats.cache_file << "\n";
    } catch (const ccd::NotApplicable& e) {
      std::cout << path << ": not applicable: " << e.what() << "\n";
      status = 3;
    } catch (const ccd::InputError& e) {
      std::cerr << "fast-decompose: " << e.what() << "\n";
      return 2;
    }
  }
  return status;
}
