// A lower bound on the distance between a pair's two sides, as the width of a slab
// between two convex sets that hold them: the bounds of the pair tests (node_pair_bound.h)
// and of the fronts and searches that keep them.
#pragma once

#include "ccd/segment_distance.h"
#include "ccd/types.h"

namespace ccd {

// The slab's width and unit normal, from the moving side (a) towards the fixed one (b),
// for the directional motion bounds. No slab (distance <= 0): no normal (zero).
struct SlabBound {
  double distance;
  Vec3 normal;
};

// The slab of an exact distance: normal along the closest points.
inline SlabBound slab_of(const ClosestPoints& c) {
  if (!(c.distance > 0.0)) return {c.distance, Vec3::Zero()};
  return {c.distance, (c.point_b - c.point_a) / c.distance};
}

}  // namespace ccd
