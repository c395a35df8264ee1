// Closest points of two segments; the building block of the rectangle and triangle
// distances.
#pragma once

#include "ccd/types.h"

namespace ccd {

struct ClosestPoints {
  double distance;
  Vec3 point_a;
  Vec3 point_b;
};

// Segments [p0, p1] and [q0, q1]; either may be a single point.
ClosestPoints segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

}  // namespace ccd
