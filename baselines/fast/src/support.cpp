#include "fast/support.h"

namespace fast {

std::int32_t support(const ConvexVertices& set, const ccd::Vec3& direction, std::int32_t start) {
  if (set.adjacency_start != nullptr) {
    std::int32_t best = start;
    double best_dot = set.points[best].dot(direction);
    for (std::int32_t at = -1; at != best;) {
      at = best;  // the steepest neighbour of `at` becomes the next vertex
      for (std::int32_t k = set.adjacency_start[at]; k < set.adjacency_start[at + 1]; ++k) {
        const std::int32_t n = set.adjacency[k];
        const double d = set.points[n].dot(direction);
        if (d > best_dot) {
          best_dot = d;
          best = n;
        }
      }
    }
    return best;
  }
  std::int32_t best = 0;
  double best_dot = set.points[0].dot(direction);
  for (std::int32_t i = 1; i < set.count; ++i) {
    const double d = set.points[i].dot(direction);
    if (d > best_dot) {
      best_dot = d;
      best = i;
    }
  }
  return best;
}

}  // namespace fast
