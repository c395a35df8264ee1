// The front of a bounding-volume traversal tree (BVTT): the node pairs where the last
// traversal stopped. Every pair of triangles lies below exactly one front node, so a
// front is a complete, non-overlapping cover of the models' pairs.
#pragma once

#include <cstdint>
#include <vector>

#include "ccd/types.h"

namespace ccd {

struct FrontNode {
  std::int32_t a;        // node of the moving model
  std::int32_t b;        // node of the fixed model
  std::int16_t depth_a;
  std::int16_t depth_b;
  double distance;       // lower bound on the distance of the geometry below the pair
  Vec3 normal;           // unit normal of a slab of width `distance` between a and b (fixed model
                         // frame); zero when the bound is not a slab (a leaf pair's triangles)
  double time;           // the time on the motion at which `distance` and `normal` held
};

using FrontList = std::vector<FrontNode>;

// Fraction of `current`'s nodes that are not in `previous` (0: same front).
double front_change(const FrontList& previous, const FrontList& current);

}  // namespace ccd
