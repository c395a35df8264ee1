// Convex surface decomposition (Ehmann and Lin 2001, as FAST uses): the surface is split
// into connected patches of edge-adjacent faces, each patch convex, that is, every vertex
// of the patch lies on or below the plane of every face of the patch.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "fast/manifold_check.h"

namespace fast {

struct ConvexDecomposition {
  std::vector<std::int32_t> patch_of_triangle;
  // Patch p holds triangles patch_triangles[patch_start[p] .. patch_start[p + 1]).
  std::vector<std::int32_t> patch_start{0};
  std::vector<std::int32_t> patch_triangles;

  std::size_t patch_count() const { return patch_start.size() - 1; }
};

struct DecompositionOptions {
  double tolerance = 0.0;  // distance above a face's plane still counted as on it
  // No patch vertex deeper than this below the plane of any face of its patch, which
  // keeps the patch's hull within max_depth under the surface. Ehmann and Lin keep a
  // patch's hull inside the solid (its virtual faces must not cross the surface); this is
  // the cheap stand-in (without it the whole convex outer half of a torus is one patch,
  // with a hull far outside the torus).
  double max_depth = INFINITY;
};

// Planes are taken outward: the faces' winding, flipped for the whole mesh when its signed
// volume is negative.
ConvexDecomposition decompose_convex(const WeldedMesh& mesh, const DecompositionOptions& options);

// The options the baseline uses for `mesh`: tolerance 1e-7 and depth 2e-3 of its
// bounding-box diagonal.
DecompositionOptions default_decomposition_options(const WeldedMesh& mesh);

// The patch conditions above, for the given faces (the tests' check of the growth).
bool patch_is_convex(const WeldedMesh& mesh, const std::int32_t* faces, std::size_t count,
                     const DecompositionOptions& options);

}  // namespace fast
