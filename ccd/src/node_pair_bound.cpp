#include "node_pair_bound.h"

#include <algorithm>
#include <cmath>

namespace ccd {

ClosestPoints node_pair_bound(const RssNode& na, const RssNode& nb, const Pose& a_to_b, double cutoff, bool exact,
                              Vec3* center_a) {
  const Vec3 ca = a_to_b.apply(Vec3(na.center[0], na.center[1], na.center[2]));
  if (center_a != nullptr) *center_a = ca;
  const Vec3 cb(nb.center[0], nb.center[1], nb.center[2]);
  const double ra = na.sphere_radius(), rb = nb.sphere_radius();
  const Vec3 between = cb - ca;
  const double sphere_reach = cutoff + ra + rb;
  if (between.squaredNorm() > sphere_reach * sphere_reach) {
    const double length = between.norm();
    return slab_bound(ca, between / length, length - ra - rb, ra);
  }
  // The axes alone for the gaps (the corner only for the exact distance), rebuilt as
  // RssNode::rss() does, so the stored radius holds.
  const Mat3 axes_a = a_to_b.rotation * na.axes();
  const Mat3 axes_b = nb.axes();
  // Reach of a volume from its centre along unit axis n.
  auto reach = [](const Mat3& axes, const RssNode& node, const Vec3& n) {
    return 0.5 * (double(node.length[0]) * std::abs(n.dot(axes.col(0))) +
                  double(node.length[1]) * std::abs(n.dot(axes.col(1)))) +
           double(node.radius);
  };
  const Vec3 axes[6] = {axes_a.col(2), axes_b.col(2), axes_a.col(0), axes_a.col(1), axes_b.col(0), axes_b.col(1)};
  double best_gap = -INFINITY;
  Vec3 best_axis = Vec3::Zero();
  double best_reach = 0.0;
  for (const Vec3& n : axes) {
    const double along = n.dot(between);
    const double reach_a = reach(axes_a, na, n);
    const double gap = std::abs(along) - reach_a - reach(axes_b, nb, n);
    if (gap > best_gap) {
      best_gap = gap;
      best_axis = along > 0.0 ? n : Vec3(-n);
      best_reach = reach_a;
    }
  }
  if (!exact || best_gap > cutoff) {
    if (best_gap <= 0.0) return {0.0, ca, ca};  // overlapping slabs: no bound, no direction
    return slab_bound(ca, best_axis, best_gap, best_reach);
  }
  const Rss a = na.rss().transformed(a_to_b.rotation, a_to_b.translation);
  const Rss b = nb.rss();
  return rss_distance(a, b);
}

void triangle_sphere(const Triangle& t, Vec3* center, double* radius) {
  *center = (t.v[0] + t.v[1] + t.v[2]) / 3.0;
  *radius = std::sqrt(std::max({(t.v[0] - *center).squaredNorm(), (t.v[1] - *center).squaredNorm(),
                                (t.v[2] - *center).squaredNorm()}));
}

}  // namespace ccd
