// Closest points of two segments; the building block of the rectangle and triangle
// distances.
#pragma once

#include <algorithm>

#include "ccd/types.h"

namespace ccd {

struct ClosestPoints {
  double distance;
  Vec3 point_a;
  Vec3 point_b;
};

// Squared distance of segments p0 + s d1 and q0 + t d2 (s, t in [0, 1]; either
// direction may be zero), and the parameters of the closest points (Ericson, Real-Time
// Collision Detection, 5.1.9). Inline: the rectangle and triangle distances call it in
// their inner loops.
inline double segment_distance_squared(const Vec3& p0, const Vec3& d1, const Vec3& q0, const Vec3& d2, double* s_out,
                                       double* t_out) {
  const Vec3 r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  double s = 0.0;
  double t = 0.0;
  if (a == 0.0 && e == 0.0) {
    // two points
  } else if (a == 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e == 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; 0 for parallel segments
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  *s_out = s;
  *t_out = t;
  return (r + s * d1 - t * d2).squaredNorm();
}

// Segments [p0, p1] and [q0, q1]; either may be a single point.
ClosestPoints segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

}  // namespace ccd
