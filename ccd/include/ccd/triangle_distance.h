// Exact distance between two triangles, with closest points.
#pragma once

#include "ccd/segment_distance.h"

namespace ccd {

struct Triangle {
  Vec3 v[3];
};

// Works for any triangles, zero-area ones (segments, points) included; 0 when they
// intersect (the points are then a common point).
ClosestPoints triangle_distance(const Triangle& a, const Triangle& b);

}  // namespace ccd
