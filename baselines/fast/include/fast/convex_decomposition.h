// Convex surface decomposition (Ehmann and Lin 2001, as FAST uses): the surface is split
// into connected patches of edge-adjacent faces, each patch convex, that is, every vertex
// of the patch lies on or below the plane of every face of the patch, and bounded either
// by Ehmann and Lin's virtual-face test or by a depth.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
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

// What else, besides convexity, stops a patch from growing.
enum class PatchBound {
  // Ehmann and Lin 2001, sec. 3: the virtual faces of the patch (the faces of its convex
  // hull that are not its own triangles) must not cross the model's surface.
  virtual_faces,
  // No patch vertex deeper than max_depth below the plane of any face of its patch: a
  // cheap stand-in that keeps the hull within max_depth under the patch.
  depth,
};

// "virtual_faces" or "depth"; throws std::invalid_argument for anything else.
PatchBound patch_bound_from_name(const std::string& name);
const char* patch_bound_name(PatchBound bound);

struct DecompositionOptions {
  double tolerance = 0.0;  // distance above a face's plane still counted as on it
  PatchBound bound = PatchBound::virtual_faces;  // the baseline's default
  double max_depth = INFINITY;  // bound == depth only
};

// Planes are taken outward: the faces' winding, flipped for the whole mesh when its signed
// volume is negative.
ConvexDecomposition decompose_convex(const WeldedMesh& mesh, const DecompositionOptions& options);

// The options the baseline uses for `mesh`: tolerance 1e-7 and (bound == depth) depth
// 2e-3 of its bounding-box diagonal.
DecompositionOptions default_decomposition_options(const WeldedMesh& mesh,
                                                   PatchBound bound = PatchBound::virtual_faces);

// The convexity condition above (and the depth, when that is the bound) for the given
// faces (the tests' check of the growth).
bool patch_is_convex(const WeldedMesh& mesh, const std::int32_t* faces, std::size_t count,
                     const DecompositionOptions& options);

}  // namespace fast
