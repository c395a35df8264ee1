#include "ccd/segment_distance.h"

namespace ccd {

ClosestPoints segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  double s, t;
  const Vec3 d1 = p1 - p0, d2 = q1 - q0;
  const double squared = segment_distance_squared(p0, d1, q0, d2, &s, &t);
  return {std::sqrt(squared), p0 + s * d1, q0 + t * d2};
}

}  // namespace ccd
