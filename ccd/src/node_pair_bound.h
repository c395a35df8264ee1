// Lower bounds on the distance between the geometry below two hierarchy nodes, or two
// triangles, each the width of a slab between two convex sets that hold them, so its
// direction serves the motion bounds as well as its distance (ccd/README.md, "Why the
// steps are safe"). Shared by the distance query (RSS-CA) and the time-of-contact search
// (RSS-CA-ToC). Internal to the library.
#pragma once

#include <algorithm>
#include <cmath>

#include "ccd/bvh.h"
#include "ccd/motion.h"
#include "ccd/slab_bound.h"
#include "ccd/triangle_distance.h"

namespace ccd {

class OriginSupport;  // origin_support.h

// A node in the fixed model's frame at the time looked at: what the pair bound needs of it,
// placed once for every pair it is in (RSS-CA-ToC's split pairs the node it keeps with both
// children of the other). The axes, the dearer part, only when a pair needs them.
class PlacedNode {
 public:
  // Node `n` of the moving model mapped by `pose`, or of the fixed model (`pose` null).
  PlacedNode(const RssNode& n, const Pose* pose);
  const RssNode& node() const { return *node_; }
  const Vec3& center() const { return center_; }
  double sphere_radius() const { return sphere_radius_; }  // RssNode::sphere_radius()
  // Columns e0, e1, normal, rebuilt as RssNode::rss() does, so the stored radius holds.
  const Mat3& axes() {
    if (!has_axes_) place_axes();
    return axes_;
  }
  // How far the node reaches along unit axis u from its model origin (placed at `origin`),
  // by the ball of radius radius_bound about that origin cut by its volume's box
  // (origin_ball_reach); the ball alone, radius_bound, when the node does not hug it
  // (RssNode::hugs_origin_ball). With `supports` (its model's, along u in its model's frame
  // at the time they were searched; null: none), by the support found for the node, in place
  // of the cut ball (OriginSupport::bound_along); else, at the time they are searched
  // (`search`) and where the cut ball reaches within `search_within` (the split distance of
  // the pair asking) of the ball's radius, so that it could not keep the pair from being
  // split, also by the support searched. Computed once, for the first pair that asks: a node
  // is placed for one time, whose origin line is the same for every pair.
  double origin_reach(const Vec3& origin, const Vec3& u, OriginSupport* supports, bool search, double search_within);

 private:
  void place_axes();
  const RssNode* node_;
  const Pose* pose_;
  Vec3 center_;
  double sphere_radius_;
  bool has_axes_ = false;
  bool has_origin_reach_ = false;
  double origin_reach_;
  Mat3 axes_;
};

// The line through the two models' origins at one time, from the moving one's towards the
// fixed one's: unit direction and the origins' distance. Also the exact supports of the two
// models' nodes (the moving model's along `direction`, the fixed one's along its opposite;
// PlacedNode::origin_reach): searched at a time the search descends from the root pair
// (`search_supports`), and at the later times of that search those already found.
struct OriginLine {
  Vec3 direction;
  double length;
  OriginSupport* moving_support = nullptr;
  OriginSupport* fixed_support = nullptr;
  bool search_supports = true;
};

// How far node `n` reaches along unit axis u from its model origin, by the ball of radius
// radius_bound about that origin (which holds its vertices, so its triangles) cut by its
// volume's box: |e_i.(x - c)| <= h_i + r along its rectangle's axes, |normal.(x - c)| <= r
// (ccd/README.md, "The origin line"). `axes` (columns e0, e1, normal) and `from_origin`
// (its centre minus the origin) in one frame with u. For a caller that asks only whether
// the node reaches farther than `enough`: the cuts stop once one brings the reach there,
// the value returned still an upper bound (each cut is one) but maybe not the least.
double origin_ball_reach(const RssNode& n, const Mat3& axes, const Vec3& from_origin, const Vec3& u,
                         double enough = -INFINITY);

// PQP's measure of which of a pair's two volumes to split, the larger: its rectangle's
// length and width plus its diameter (in single precision, as stored). RSS-CA's distance
// query splits by it; RSS-CA-ToC with split_by_reach off.
inline double split_size(const RssNode& n) { return n.length[0] + n.length[1] + 2.0f * n.radius; }

// A node pair's slab, and which of the two volumes reaches farther into the gap along the
// slab's axis (along the spheres' centre line, the larger sphere): splitting that one takes
// off the larger part of what keeps the bound below the pair's distance.
struct NodePairBound {
  SlabBound slab;
  bool a_reaches_farther;
};

// Node `a` of the moving model against node `b` of the fixed one, both placed at one pose
// `a_to_b`: the distance of their bounding spheres, then the best gap along the six
// rectangle axes, then, when those do not exceed `cutoff`, along the cross product of the
// two rectangles' long axes (with `long_axes`) and along `origin_line` (when given and a
// node hugs its origin ball); the exact RSS distance, the dearest, only when `exact` asks
// for it and the cheap bounds do not already exceed `cutoff`.
NodePairBound node_pair_bound(PlacedNode& a, PlacedNode& b, const Pose& a_to_b, double cutoff, bool exact,
                              bool long_axes = false, const OriginLine* origin_line = nullptr);

// The slab alone, for two nodes placed for this pair alone.
inline SlabBound node_pair_bound(const RssNode& na, const RssNode& nb, const Pose& a_to_b, double cutoff,
                                 bool exact, bool long_axes) {
  PlacedNode a(na, &a_to_b), b(nb, nullptr);
  return node_pair_bound(a, b, a_to_b, cutoff, exact, long_axes).slab;
}

// A leaf's own vertices against the other node's plane: along the other node's unit
// normal n, that node lies within its radius of its centre's plane (the RSS rectangle's),
// and the leaf's triangles between their lowest and highest vertex. The gap between the
// two intervals is a slab, from the moving side towards the fixed one as every bound here
// (distance <= 0: none). Tighter than the volumes' six axes where the leaf's few triangles
// fill little of its own volume's reach along n. `leaf_pose`: the moving model's pose (the
// leaf is then side a), or null for a leaf of the fixed model (side b).
SlabBound leaf_vertex_bound(const RssBvh& leaf_bvh, const RssNode& leaf, const Pose* leaf_pose, PlacedNode& other);

// Triangle `slot` of `bvh`, its vertices mapped by `pose`.
inline Triangle slot_triangle_at(const RssBvh& bvh, std::int32_t slot, const Pose& pose) {
  const auto& t = bvh.slot_triangle(slot);
  return {{pose.apply(bvh.vertex(t[0])), pose.apply(bvh.vertex(t[1])), pose.apply(bvh.vertex(t[2]))}};
}

// Triangle `slot` of `bvh` in its model's own coordinates.
inline Triangle slot_triangle_of(const RssBvh& bvh, std::int32_t slot) {
  const auto& t = bvh.slot_triangle(slot);
  return {{bvh.vertex(t[0]), bvh.vertex(t[1]), bvh.vertex(t[2])}};
}

// max |x| over triangle `slot`'s vertices, from the model origin (eq. 3.4's radius).
inline double slot_radius_bound(const RssBvh& bvh, std::int32_t slot) {
  const auto& t = bvh.slot_triangle(slot);
  return std::sqrt(std::max(
      {bvh.vertex(t[0]).squaredNorm(), bvh.vertex(t[1]).squaredNorm(), bvh.vertex(t[2]).squaredNorm()}));
}

// The better of the two triangles' planes as separating axes: along a unit normal n the
// pair is at least min over one side of n.x minus max over the other apart, measured from
// `center_a` (a point of tri_a's plane, so the projections stay small); distance <= 0
// when neither plane separates (or both triangles have no area).
SlabBound triangle_plane_bound(const Triangle& tri_a, const Triangle& tri_b, const Vec3& center_a);

// Centroid and the farthest vertex from it: a sphere that holds the triangle.
void triangle_sphere(const Triangle& t, Vec3* center, double* radius);

}  // namespace ccd
