#include "ccd/convex_support.h"

namespace ccd {
namespace {

// The support over `point(i)`, i < set.count: one instance for each layout of the set, so
// the plain one reads its points as an array.
template <class Point>
std::int32_t support_of(const ConvexVertices& set, const Vec3& direction, std::int32_t start, Point point) {
  if (set.adjacency_start != nullptr) {
    std::int32_t best = start;
    double best_dot = point(best).dot(direction);
    for (std::int32_t at = -1; at != best;) {
      at = best;  // the steepest neighbour of `at` becomes the next vertex
      for (std::int32_t k = set.adjacency_start[at]; k < set.adjacency_start[at + 1]; ++k) {
        const std::int32_t n = set.adjacency[k];
        const double d = point(n).dot(direction);
        if (d > best_dot) {
          best_dot = d;
          best = n;
        }
      }
    }
    return best;
  }
  std::int32_t best = 0;
  double best_dot = point(0).dot(direction);
  for (std::int32_t i = 1; i < set.count; ++i) {
    const double d = point(i).dot(direction);
    if (d > best_dot) {
      best_dot = d;
      best = i;
    }
  }
  return best;
}

}  // namespace

std::int32_t support(const ConvexVertices& set, const Vec3& direction, std::int32_t start) {
  if (set.index != nullptr)
    return support_of(set, direction, start, [&](std::int32_t i) -> const Vec3& { return set.points[set.index[i]]; });
  return support_of(set, direction, start, [&](std::int32_t i) -> const Vec3& { return set.points[i]; });
}

}  // namespace ccd
