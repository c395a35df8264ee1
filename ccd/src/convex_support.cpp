#include "ccd/convex_support.h"

#include <cmath>

namespace ccd {

std::int32_t support(const ConvexVertices& set, const Vec3& direction, std::int32_t start) {
  if (set.adjacency_start != nullptr) {
    std::int32_t best = start;
    double best_dot = set.at(best).dot(direction);
    for (std::int32_t at = -1; at != best;) {
      at = best;  // the steepest neighbour of `at` becomes the next vertex
      for (std::int32_t k = set.adjacency_start[at]; k < set.adjacency_start[at + 1]; ++k) {
        const std::int32_t n = set.adjacency[k];
        const double d = set.at(n).dot(direction);
        if (d > best_dot) {
          best_dot = d;
          best = n;
        }
      }
    }
    return best;
  }
  // The scan, written out with the direction in scalars: an Eigen dot through at() cost
  // about twice the instructions a point.
  const double x = direction.x(), y = direction.y(), z = direction.z();
  std::int32_t best = 0;
  double best_dot = -INFINITY;
  for (std::int32_t i = 0; i < set.count; ++i) {
    const Vec3& p = set.index != nullptr ? set.points[set.index[i]] : set.points[i];
    const double d = p.x() * x + p.y() * y + p.z() * z;
    best = d > best_dot ? i : best;
    best_dot = d > best_dot ? d : best_dot;
  }
  return best;
}

}  // namespace ccd
