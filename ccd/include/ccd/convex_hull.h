// Convex hull of a point set by qhull (libqhull_r).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "ccd/types.h"

namespace ccd {

struct ConvexHull {
  std::vector<std::int32_t> vertices;                // indices into the input points
  std::vector<std::array<std::int32_t, 3>> facets;   // triangulated boundary; empty when flat
  bool full_dimensional = false;                     // false: qhull could not build a 3-d hull
};

// For fewer than four points, or points qhull finds flat (a planar patch, a segment), the
// hull's vertex set is every distinct input point: GJK only needs a superset of the
// extreme points, and keeping them all stays exact where a thickening would not.
ConvexHull convex_hull(const std::vector<Vec3>& points);

}  // namespace ccd
