#include "node_pair_bound.h"

#include <algorithm>
#include <cmath>

#include "origin_support.h"

namespace ccd {

PlacedNode::PlacedNode(const RssNode& n, const Pose* pose)
    : node_(&n), pose_(pose), center_(n.center_point()), sphere_radius_(n.sphere_radius()) {
  if (pose != nullptr) center_ = pose->apply(center_);
}

void PlacedNode::place_axes() {
  const Mat3 own = node_->axes();
  if (pose_ == nullptr) {
    axes_ = own;
  } else {  // rotation * own, as scalars (Eigen's product went through memory)
    const Mat3& r = pose_->rotation;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) axes_(i, j) = r(i, 0) * own(0, j) + r(i, 1) * own(1, j) + r(i, 2) * own(2, j);
  }
  has_axes_ = true;
}

double PlacedNode::origin_reach(const Vec3& origin, const Vec3& u, OriginSupport* supports, bool search,
                                double search_within) {
  if (has_origin_reach_) return origin_reach_;
  has_origin_reach_ = true;
  const double rho = node_->radius_bound;
  // A support found already, at this time or carried from the one searched, is as tight as
  // the cut ball or nearly, and costs no roots. (An empty table is skipped before the
  // direction is taken into the model's frame: most models never find a support.)
  double found;
  if (supports != nullptr && !supports->empty() &&
      supports->bound_along(*node_, pose_ != nullptr ? Vec3(pose_->rotation.transpose() * u) : u, &found))
    return origin_reach_ = std::min(rho, found);
  if (!node_->hugs_origin_ball()) return origin_reach_ = rho;  // the ball alone: no cut worth its cost
  double reach = origin_ball_reach(*node_, axes(), center_ - origin, u);
  // Cut by its box the ball still reaches about as far: the node's surface passes through
  // the line, and only its vertices say how far it reaches.
  if (supports != nullptr && search && reach >= rho - search_within) reach = std::min(reach, supports->of(*node_));
  return origin_reach_ = reach;
}

double origin_ball_reach(const RssNode& n, const Mat3& e, const Vec3& from_origin, const Vec3& u, double enough) {
  // Along u the ball reaches rho; where its farthest point lies beyond a face's plane
  // m.(x - origin) = delta, the ball cut by that face reaches only as far as the disk the
  // plane cuts from it (centre origin + delta m, radius sqrt(rho^2 - delta^2)): delta m.u +
  // that radius times |u - (m.u) m|. The least of these and the volume's own reach bounds
  // the node's.
  const double rho = n.radius_bound;
  const double r = n.radius;
  const double half_length[2] = {0.5 * n.length[0], 0.5 * n.length[1]};
  const double half_box[3] = {half_length[0] + r, half_length[1] + r, r};
  const double along[3] = {e.col(0).dot(u), e.col(1).dot(u), e.col(2).dot(u)};
  double reach = std::min(rho, u.dot(from_origin) + half_length[0] * std::abs(along[0]) +
                                   half_length[1] * std::abs(along[1]) + r);
  for (int i = 0; i < 3; ++i) {
    if (reach <= enough) return reach;
    const double offset = e.col(i).dot(from_origin);
    for (const double side : {1.0, -1.0}) {  // the faces m = e_i and m = -e_i
      const double m_u = side * along[i], delta = side * offset + half_box[i];
      if (rho * m_u > delta && delta >= -rho)  // (delta < -rho only by rounding: no cut)
        reach = std::min(reach, delta * m_u + std::sqrt(std::max(0.0, (rho * rho - delta * delta) * (1.0 - m_u * m_u))));
    }
  }
  return reach;
}

NodePairBound node_pair_bound(PlacedNode& a, PlacedNode& b, const Pose& a_to_b, double cutoff, bool exact,
                              bool long_axes, const OriginLine* origin_line) {
  const Vec3& ca = a.center();
  const double ra = a.sphere_radius(), rb = b.sphere_radius();
  const Vec3 between = b.center() - ca;
  const double sphere_reach = cutoff + ra + rb;
  if (between.squaredNorm() > sphere_reach * sphere_reach) {
    const double length = between.norm();
    return {{length - ra - rb, between / length}, ra >= rb};
  }
  const RssNode& na = a.node();
  const RssNode& nb = b.node();
  const Mat3& axes_a = a.axes();
  const Mat3& axes_b = b.axes();
  // The separating-axis test of two oriented boxes, for rectangles swept by spheres: along
  // a unit axis n a volume reaches half its rectangle's extent along n plus its radius from
  // its centre; along its own axes that is its half length (0 along its normal).
  // c_ij = |e_i(a) . e_j(b)| gives the extent along the other volume's axes (the eight
  // the six axes need, written out: Eigen's 3 x 3 product kept them in memory).
  const Vec3 a0 = axes_a.col(0), a1 = axes_a.col(1), a2 = axes_a.col(2);
  const Vec3 b0 = axes_b.col(0), b1 = axes_b.col(1), b2 = axes_b.col(2);
  const double c00 = std::abs(a0.dot(b0)), c01 = std::abs(a0.dot(b1)), c02 = std::abs(a0.dot(b2));
  const double c10 = std::abs(a1.dot(b0)), c11 = std::abs(a1.dot(b1)), c12 = std::abs(a1.dot(b2));
  const double c20 = std::abs(a2.dot(b0)), c21 = std::abs(a2.dot(b1));
  // Half lengths and radii of the two volumes (ra, rb above are their bounding spheres).
  const double ha0 = 0.5 * na.length[0], ha1 = 0.5 * na.length[1], radius_a = na.radius;
  const double hb0 = 0.5 * nb.length[0], hb1 = 0.5 * nb.length[1], radius_b = nb.radius;
  // Each axis's gap: |between . n| - reach of a - reach of b. The normals first (the
  // usual separating axis of two flat volumes), then the edges; the first best is kept.
  const double along[6] = {a2.dot(between), b2.dot(between), a0.dot(between),
                           b0.dot(between), a1.dot(between), b1.dot(between)};
  const double reach_a[6] = {radius_a,       ha0 * c02 + ha1 * c12 + radius_a, ha0 + radius_a,
                             ha0 * c00 + ha1 * c10 + radius_a, ha1 + radius_a, ha0 * c01 + ha1 * c11 + radius_a};
  const double reach_b[6] = {hb0 * c20 + hb1 * c21 + radius_b, radius_b,       hb0 * c00 + hb1 * c01 + radius_b,
                             hb0 + radius_b,       hb0 * c10 + hb1 * c11 + radius_b, hb1 + radius_b};
  int best = 0;
  double best_gap = std::abs(along[0]) - reach_a[0] - reach_b[0];
  for (int i = 1; i < 6; ++i) {
    const double gap = std::abs(along[i]) - reach_a[i] - reach_b[i];
    if (gap > best_gap) best_gap = gap, best = i;
  }
  bool a_reaches_farther = reach_a[best] >= reach_b[best];
  if (long_axes && best_gap <= cutoff) {
    // The seventh axis, n = a0 x b0 / |a0 x b0|: along it each rectangle's long side has no
    // extent, so each volume reaches its half width |e1 . n| plus its radius. Two long thin
    // volumes that cross (slivers, shafts) are apart along their common perpendicular, where
    // the six axes, each tilted towards a long side, see them overlap. (Parallel long axes:
    // no such axis.)
    const double nx = a0.y() * b0.z() - a0.z() * b0.y(), ny = a0.z() * b0.x() - a0.x() * b0.z(),
                 nz = a0.x() * b0.y() - a0.y() * b0.x();
    const double length2 = nx * nx + ny * ny + nz * nz;
    if (length2 > 1e-12) {
      const double inverse = 1.0 / std::sqrt(length2);
      const Vec3 n(nx * inverse, ny * inverse, nz * inverse);
      const double along_n = n.dot(between);
      const double reach_a_n = ha1 * std::abs(a1.dot(n)) + radius_a, reach_b_n = hb1 * std::abs(b1.dot(n)) + radius_b;
      const double gap = std::abs(along_n) - reach_a_n - reach_b_n;
      if (gap > best_gap) {
        best_gap = gap;
        a_reaches_farther = reach_a_n >= reach_b_n;
        if (gap > 0.0 && (!exact || gap > cutoff)) return {{gap, along_n > 0.0 ? n : Vec3(-n)}, a_reaches_farther};
      }
    }
  }
  if (origin_line != nullptr && best_gap <= cutoff && (na.hugs_origin_ball() || nb.hugs_origin_ball())) {
    // The line through the two models' origins: two round models come close about it, and
    // there each node reaches no farther than its origin ball cut by its box. Of two curved
    // caps, the flat volumes overlap where the balls' cuts leave a gap.
    const Vec3& u = origin_line->direction;
    const bool search = origin_line->search_supports;
    const double reach_a_o = a.origin_reach(a_to_b.translation, u, origin_line->moving_support, search, cutoff);
    const double reach_b_o = b.origin_reach(Vec3::Zero(), -u, origin_line->fixed_support, search, cutoff);
    const double gap = origin_line->length - reach_a_o - reach_b_o;
    if (gap > best_gap) {
      best_gap = gap;
      // Which reaches farther past its own centre.
      a_reaches_farther = reach_a_o - u.dot(a.center() - a_to_b.translation) >= reach_b_o + u.dot(b.center());
      if (gap > 0.0 && (!exact || gap > cutoff)) return {{gap, u}, a_reaches_farther};
    }
  }
  if (!exact || best_gap > cutoff) {
    if (best_gap <= 0.0) return {{0.0, Vec3::Zero()}, a_reaches_farther};  // overlapping slabs: no bound, no direction
    const Vec3* axis[6] = {&a2, &b2, &a0, &b0, &a1, &b1};
    return {{best_gap, along[best] > 0.0 ? *axis[best] : Vec3(-*axis[best])}, a_reaches_farther};
  }
  return {slab_of(rss_distance(na.rss().transformed(a_to_b.rotation, a_to_b.translation), nb.rss())),
          a_reaches_farther};
}

SlabBound leaf_vertex_bound(const RssBvh& leaf_bvh, const RssNode& leaf, const Pose* leaf_pose, PlacedNode& other) {
  const Vec3 n = other.axes().col(2);
  // n.(R v + t) = (R^T n).v + n.t: the normal taken into the leaf's model frame once,
  // rather than each vertex out of it.
  const Vec3 n_leaf = leaf_pose != nullptr ? Vec3(leaf_pose->rotation.transpose() * n) : n;
  const double offset = (leaf_pose != nullptr ? n.dot(leaf_pose->translation) : 0.0) - n.dot(other.center());
  double lo = INFINITY, hi = -INFINITY;  // the leaf's vertices along n, from the other node's plane
  for (std::int32_t s = leaf.first(); s < leaf.first() + leaf.count(); ++s)
    for (const std::int32_t v : leaf_bvh.slot_triangle(s)) {
      const double h = n_leaf.dot(leaf_bvh.vertex(v)) + offset;
      lo = std::min(lo, h), hi = std::max(hi, h);
    }
  const double radius = other.node().radius;
  const double beyond = lo - radius, below = -radius - hi;  // the leaf past either face
  const double gap = std::max(beyond, below);
  if (!(gap > 0.0)) return {0.0, Vec3::Zero()};
  // From the leaf towards the other node, then from side a towards side b.
  const Vec3 towards_other = beyond >= below ? Vec3(-n) : n;
  return {gap, leaf_pose != nullptr ? towards_other : Vec3(-towards_other)};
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
