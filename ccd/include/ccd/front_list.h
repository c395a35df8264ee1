// The front of a bounding-volume traversal tree (BVTT): the pairs where the last
// traversal stopped. The BVTT's leaves are triangle pairs (a leaf node of up to a few
// triangles has one child per triangle pair), so every pair of triangles lies below
// exactly one front entry: a front is a complete, non-overlapping cover of the models'
// pairs, and each entry carries a slab between its two sides.
#pragma once

#include <cstdint>
#include <vector>

#include "ccd/types.h"

namespace ccd {

// 56 bytes: fronts of thousands of entries are kept between iterations.
struct FrontNode {
  std::int32_t a;              // node of the moving model, or its triangle slot for a triangle pair
  std::int32_t b;              // node of the fixed model, or its triangle slot for a triangle pair
  std::int16_t depth_a;        // node depths; kTrianglePair marks a triangle pair
  std::int16_t depth_b;
  float radius_a;              // >= max |x| over a's vertices, from the moving model's origin
  double distance;             // lower bound on the distance of the geometry below the entry
  Vec3 normal;                 // unit normal of a slab of width `distance` from a to b (fixed
                               // model frame); zero when the two sides overlap
  double time;                 // the time on the motion at which `distance` and `normal` held

  static constexpr std::int16_t kTrianglePair = -1;
  bool triangle_pair() const { return depth_a == kTrianglePair; }
};

using FrontList = std::vector<FrontNode>;

// Fraction of `current`'s entries that are not in `previous` (0: same front).
double front_change(const FrontList& previous, const FrontList& current);

}  // namespace ccd
