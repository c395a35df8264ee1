#include "node_pair_bound.h"

#include <algorithm>
#include <cmath>

namespace ccd {

PlacedNode::PlacedNode(const RssNode& n, const Pose* pose)
    : node_(&n), pose_(pose), center_(n.center[0], n.center[1], n.center[2]), sphere_radius_(n.sphere_radius()) {
  if (pose != nullptr) center_ = pose->apply(center_);
}

void PlacedNode::place_axes() {
  axes_ = pose_ != nullptr ? Mat3(pose_->rotation * node_->axes()) : node_->axes();
  has_axes_ = true;
}

SlabBound node_pair_bound(PlacedNode& a, PlacedNode& b, const Pose& a_to_b, double cutoff, bool exact) {
  const Vec3& ca = a.center();
  const double ra = a.sphere_radius(), rb = b.sphere_radius();
  const Vec3 between = b.center() - ca;
  const double sphere_reach = cutoff + ra + rb;
  if (between.squaredNorm() > sphere_reach * sphere_reach) {
    const double length = between.norm();
    return {length - ra - rb, between / length};
  }
  const RssNode& na = a.node();
  const RssNode& nb = b.node();
  const Mat3& axes_a = a.axes();
  const Mat3& axes_b = b.axes();
  // The separating-axis test of two oriented boxes, for rectangles swept by spheres: along
  // a unit axis n a volume reaches half its rectangle's extent along n plus its radius from
  // its centre; along its own axes that is its half length (0 along its normal).
  // cross(i, j) = |e_i(a) . e_j(b)| gives the extent along the other volume's axes.
  const Mat3 cross = (axes_a.transpose() * axes_b).cwiseAbs();
  const Vec3 along_a = axes_a.transpose() * between;
  const Vec3 along_b = axes_b.transpose() * between;
  const double half_a[3] = {0.5 * na.length[0], 0.5 * na.length[1], 0.0};
  const double half_b[3] = {0.5 * nb.length[0], 0.5 * nb.length[1], 0.0};
  double best_gap = -INFINITY;
  Vec3 best_axis = Vec3::Zero();
  auto consider = [&](double along, double reach_a, double reach_b, const Vec3& n) {
    const double gap = std::abs(along) - reach_a - reach_b;
    if (gap > best_gap) {
      best_gap = gap;
      best_axis = along > 0.0 ? n : Vec3(-n);
    }
  };
  // The normals first (the usual separating axis of two flat volumes), then the edges.
  for (const int k : {2, 0, 1}) {
    consider(along_a[k], half_a[k] + na.radius, half_b[0] * cross(k, 0) + half_b[1] * cross(k, 1) + nb.radius,
             axes_a.col(k));
    consider(along_b[k], half_a[0] * cross(0, k) + half_a[1] * cross(1, k) + na.radius, half_b[k] + nb.radius,
             axes_b.col(k));
  }
  if (!exact || best_gap > cutoff) {
    if (best_gap <= 0.0) return {0.0, Vec3::Zero()};  // overlapping slabs: no bound, no direction
    return {best_gap, best_axis};
  }
  return slab_of(rss_distance(na.rss().transformed(a_to_b.rotation, a_to_b.translation), nb.rss()));
}

SlabBound triangle_plane_bound(const Triangle& tri_a, const Triangle& tri_b, const Vec3& center_a) {
  double best_gap = -INFINITY;
  Vec3 best_axis = Vec3::Zero();
  for (const Triangle* t : {&tri_a, &tri_b}) {
    const Vec3 normal = (t->v[1] - t->v[0]).cross(t->v[2] - t->v[0]);
    const double area2 = normal.norm();
    if (!(area2 > 0.0)) continue;  // no area, no plane
    const Vec3 n = normal / area2;
    double min_a = INFINITY, max_a = -INFINITY, min_b = INFINITY, max_b = -INFINITY;
    for (int k = 0; k < 3; ++k) {
      const double pa = n.dot(tri_a.v[k] - center_a), pb = n.dot(tri_b.v[k] - center_a);
      min_a = std::min(min_a, pa), max_a = std::max(max_a, pa);
      min_b = std::min(min_b, pb), max_b = std::max(max_b, pb);
    }
    if (min_b - max_a > best_gap) best_gap = min_b - max_a, best_axis = n;
    if (min_a - max_b > best_gap) best_gap = min_a - max_b, best_axis = -n;
  }
  if (!(best_gap > 0.0)) return {0.0, Vec3::Zero()};
  return {best_gap, best_axis};
}

void triangle_sphere(const Triangle& t, Vec3* center, double* radius) {
  *center = (t.v[0] + t.v[1] + t.v[2]) / 3.0;
  *radius = std::sqrt(std::max({(t.v[0] - *center).squaredNorm(), (t.v[1] - *center).squaredNorm(),
                                (t.v[2] - *center).squaredNorm()}));
}

}  // namespace ccd
