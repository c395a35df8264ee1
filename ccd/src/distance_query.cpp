// BVH distance by depth-first descent with the running minimum (as PQP's distance
// query), started from a front of the BVTT rather than always from the root pair.
#include <algorithm>

#include "ccd/distance_query.h"
#include "ccd/triangle_distance.h"

namespace ccd {
namespace {

class Traversal {
 public:
  Traversal(const RssBvh& a, const RssBvh& b, const Pose& a_to_b, int stop_depth, FrontList& front)
      : a_(a), b_(b), pose_(a_to_b), stop_depth_(stop_depth), front_(front) {}

  DistanceResult run(const FrontList& start) {
    front_.clear();
    if (start.empty()) return result_;
    // Algorithm 3.3: the pair that held the minimum last time first, for a tight bound early.
    const auto first = std::min_element(start.begin(), start.end(),
                                        [](const FrontNode& p, const FrontNode& q) { return p.distance < q.distance; });
    visit_start(*first);
    for (auto it = start.begin(); it != start.end(); ++it)
      if (it != first) visit_start(*it);
    return result_;
  }

 private:
  void visit_start(const FrontNode& node) {
    const std::size_t before = front_.size();
    visit(node.a, node.b, node.depth_a, node.depth_b, bv_distance(node.a, node.b));
    if (front_.size() == before + 1 && front_.back().a == node.a && front_.back().b == node.b) ++result_.kept_front_nodes;
  }

  ClosestPoints bv_distance(std::int32_t ia, std::int32_t ib) {
    ++result_.bv_tests;
    return rss_distance(a_.node(ia).rss().transformed(pose_.rotation, pose_.translation), b_.node(ib).rss());
  }

  void push(std::int32_t ia, std::int32_t ib, int da, int db, const ClosestPoints& c) {
    Vec3 normal = c.point_b - c.point_a;
    const double length = normal.norm();
    normal = length > 0.0 ? Vec3(normal / length) : Vec3::Zero();
    front_.push_back({ia, ib, static_cast<std::int16_t>(da), static_cast<std::int16_t>(db), c.distance, normal});
  }

  static double node_size(const RssNode& n) { return n.length[0] + n.length[1] + 2.0f * n.radius; }

  void visit(std::int32_t ia, std::int32_t ib, int da, int db, const ClosestPoints& c) {
    if (c.distance > result_.distance) {  // nothing below can beat the minimum so far
      push(ia, ib, da, db, c);
      return;
    }
    const RssNode& na = a_.node(ia);
    const RssNode& nb = b_.node(ib);
    const bool split_a = !na.is_leaf() && da < stop_depth_;
    const bool split_b = !nb.is_leaf() && db < stop_depth_;
    if (!split_a && !split_b) {
      if (stop_depth_ == kFullDepth) {
        leaf_pair(ia, ib, da, db);
      } else {  // a pair at the stop depth: its volume distance stands for its geometry
        result_.distance = std::min(result_.distance, c.distance);
        push(ia, ib, da, db, c);
      }
      return;
    }
    // Descend the larger volume (as PQP), the closer child pair first.
    std::int32_t pair[2][2];
    int depth[2][2];
    if (split_a && (!split_b || node_size(na) >= node_size(nb))) {
      for (int k = 0; k < 2; ++k) {
        pair[k][0] = na.first + k, pair[k][1] = ib;
        depth[k][0] = da + 1, depth[k][1] = db;
      }
    } else {
      for (int k = 0; k < 2; ++k) {
        pair[k][0] = ia, pair[k][1] = nb.first + k;
        depth[k][0] = da, depth[k][1] = db + 1;
      }
    }
    ClosestPoints d0 = bv_distance(pair[0][0], pair[0][1]);
    ClosestPoints d1 = bv_distance(pair[1][0], pair[1][1]);
    const int near = d1.distance < d0.distance ? 1 : 0;
    const ClosestPoints& cn = near ? d1 : d0;
    const ClosestPoints& cf = near ? d0 : d1;
    visit(pair[near][0], pair[near][1], depth[near][0], depth[near][1], cn);
    visit(pair[1 - near][0], pair[1 - near][1], depth[1 - near][0], depth[1 - near][1], cf);
  }

  void leaf_pair(std::int32_t ia, std::int32_t ib, int da, int db) {
    const RssNode& na = a_.node(ia);
    const RssNode& nb = b_.node(ib);
    ClosestPoints best{INFINITY, Vec3::Zero(), Vec3::Zero()};
    for (std::int32_t sa = na.first; sa < na.first + na.count; ++sa) {
      const auto& ta = a_.slot_triangle(sa);
      const Triangle tri_a{{pose_.apply(a_.vertex(ta[0])), pose_.apply(a_.vertex(ta[1])), pose_.apply(a_.vertex(ta[2]))}};
      for (std::int32_t sb = nb.first; sb < nb.first + nb.count; ++sb) {
        const auto& tb = b_.slot_triangle(sb);
        const Triangle tri_b{{b_.vertex(tb[0]), b_.vertex(tb[1]), b_.vertex(tb[2])}};
        ++result_.tri_tests;
        const ClosestPoints c = triangle_distance(tri_a, tri_b);
        if (c.distance < best.distance) best = c;
        if (c.distance < result_.distance) {
          result_.distance = c.distance;
          result_.tri_a = a_.slot_triangle_id(sa);
          result_.tri_b = b_.slot_triangle_id(sb);
          result_.point_a = c.point_a;
          result_.point_b = c.point_b;
        }
      }
    }
    push(ia, ib, da, db, best);
  }

  const RssBvh& a_;
  const RssBvh& b_;
  const Pose pose_;
  const int stop_depth_;
  FrontList& front_;
  DistanceResult result_;
};

}  // namespace

DistanceResult distance_query(const RssBvh& a, const RssBvh& b, const Pose& a_to_b, const FrontList& start,
                              int stop_depth, FrontList& front) {
  return Traversal(a, b, a_to_b, stop_depth, front).run(start);
}

FrontList root_front() { return {FrontNode{0, 0, 0, 0, 0.0, Vec3::Zero()}}; }

}  // namespace ccd
