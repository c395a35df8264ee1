// FAST's offline preprocessing, run once per model and cached: the manifold check, the
// convex surface decomposition and the hull tree.
#pragma once

#include <memory>
#include <string>

#include "ccd/mesh.h"
#include "fast/hull_tree.h"

namespace fast {

struct PreprocessStats {
  PatchBound decomposition = PatchBound::virtual_faces;
  std::size_t pieces = 0;               // convex patches of the decomposition
  double decomposition_seconds = 0.0;   // welding, manifold check and convex decomposition
  double tree_seconds = 0.0;            // leaf hulls and the bottom-up hull tree
  double preprocess_seconds() const { return decomposition_seconds + tree_seconds; }
  bool from_cache = false;
  std::string cache_file;               // empty when caching is off
};

struct Preprocessed {
  std::shared_ptr<const HullTree> tree;
  PreprocessStats stats;  // as recorded when the tree was built
};

// $FAST_CACHE_DIR, else results/cache/fast.
std::string default_cache_dir();

// Throws ccd::NotApplicable (with the edge counts) unless the mesh is a closed 2-manifold.
// With a cache directory the tree is read from <dir>/<hash>.fht when present (the hash of
// the mesh's content and the decomposition's options, `bound` among them), else
// built and written there; an empty directory builds without caching; `rebuild` ignores
// an existing file.
Preprocessed preprocess(const ccd::Mesh& mesh, const std::string& cache_dir, PatchBound bound, bool rebuild = false);

}  // namespace fast
