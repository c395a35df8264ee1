// BVH distance by depth-first descent with the running minimum (as PQP's distance
// query), started from a front of the BVTT rather than always from the root pair.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ccd/distance_query.h"
#include "ccd/triangle_distance.h"
#include "node_pair_bound.h"
#include "round_up.h"

namespace ccd {
namespace {

class Traversal {
 public:
  Traversal(const RssBvh& a, const RssBvh& b, const Pose& a_to_b, int stop_depth, FrontList& front,
            const FrontAging* aging, const FrontKeeping& keeping, bool long_axes)
      : a_(a), b_(b), pose_(a_to_b), stop_depth_(stop_depth), front_(front), aging_(aging), keeping_(keeping),
        long_axes_(long_axes), now_(aging != nullptr ? aging->time : 0.0) {}

  DistanceResult run(const FrontList& start, double cutoff) {
    front_.clear();
    result_.distance = cutoff;
    if (start.empty()) return result_;
    // Algorithm 3.3: the entry that held the minimum last time first, for a tight bound early.
    const auto first = std::min_element(start.begin(), start.end(),
                                        [](const FrontNode& p, const FrontNode& q) { return p.distance < q.distance; });
    visit_start(*first);
    for (auto it = start.begin(); it != start.end(); ++it)
      if (it != first && !still_pruned(*it)) visit_start(*it);
    return result_;
  }

 private:
  // Keeps a start entry, untested, when its aged bound still exceeds the minimum so far.
  bool still_pruned(const FrontNode& entry) {
    if (aging_ == nullptr) return false;
    const double aged = entry.distance - motion_bound_undirected(aging_->velocity, entry.radius_a) * (now_ - entry.time);
    if (!(aged >= result_.distance)) return false;
    FrontNode kept = entry;
    kept.distance = aged;
    kept.time = now_;
    keep(kept);
    ++result_.kept_front_nodes;
    return true;
  }

  // Adds an entry to the front, with its CA step, while the front is within its limit.
  void keep(const FrontNode& entry) {
    if (keeping_.step != nullptr) result_.step = std::min(result_.step, front_entry_step(entry, *keeping_.step));
    if (front_.size() >= keeping_.max_entries) {
      result_.front_complete = false;
      return;
    }
    if (front_.size() == front_.capacity())  // grow by doubling, never past the limit
      front_.reserve(std::min(keeping_.max_entries, std::max<std::size_t>(16, 2 * front_.capacity())));
    front_.push_back(entry);
  }

  void visit_start(const FrontNode& entry) {
    const std::size_t before = front_.size();
    if (entry.triangle_pair()) {
      triangle_pair(entry.a, entry.b);
    } else {
      const bool exact = terminal(entry.a, entry.b, entry.depth_a, entry.depth_b);
      visit(entry.a, entry.b, entry.depth_a, entry.depth_b, bv_distance(entry.a, entry.b, result_.distance, exact));
    }
    const FrontNode* last = front_.size() == before + 1 ? &front_.back() : nullptr;
    if (last != nullptr && last->a == entry.a && last->b == entry.b && last->triangle_pair() == entry.triangle_pair())
      ++result_.kept_front_nodes;
  }

  // A lower bound on the distance of a pair's geometry, with the direction it holds in
  // (node_pair_bound.h); the exact RSS distance only when `exact` asks for it.
  SlabBound bv_distance(std::int32_t ia, std::int32_t ib, double cutoff, bool exact) {
    ++result_.bv_tests;
    return node_pair_bound(a_.node(ia), b_.node(ib), pose_, cutoff, exact, long_axes_);
  }

  // da = FrontNode::kTrianglePair for a triangle pair.
  void push(std::int32_t a, std::int32_t b, int da, int db, const SlabBound& c, float radius_a) {
    keep({a, b, static_cast<std::int16_t>(da), static_cast<std::int16_t>(db), radius_a, c.distance, c.normal, now_});
  }

  bool splittable(const RssNode& n, int depth) const { return !n.is_leaf() && depth < stop_depth_; }

  // A pair whose volume distance stands for its geometry (stage 2's stop depth): the one
  // place the exact RSS distance is worth its cost, as it bounds the step.
  bool terminal(std::int32_t ia, std::int32_t ib, int da, int db) const {
    return stop_depth_ != kFullDepth && !splittable(a_.node(ia), da) && !splittable(b_.node(ib), db);
  }

  void visit(std::int32_t ia, std::int32_t ib, int da, int db, const SlabBound& c) {
    const RssNode& na = a_.node(ia);
    const RssNode& nb = b_.node(ib);
    if (c.distance >= result_.distance) {  // nothing below can beat the minimum so far
      push(ia, ib, da, db, c, na.radius_bound);
      return;
    }
    const bool split_a = splittable(na, da);
    const bool split_b = splittable(nb, db);
    if (!split_a && !split_b) {
      if (stop_depth_ == kFullDepth) {  // two leaves: their triangle pairs are the BVTT's leaves
        for (std::int32_t sa = na.first(); sa < na.first() + na.count(); ++sa)
          for (std::int32_t sb = nb.first(); sb < nb.first() + nb.count(); ++sb) triangle_pair(sa, sb);
      } else {  // a pair at the stop depth: its volume distance stands for its geometry
        result_.distance = std::min(result_.distance, c.distance);
        push(ia, ib, da, db, c, na.radius_bound);
      }
      return;
    }
    // Descend the larger volume (as PQP), the closer child pair first.
    std::int32_t pair[2][2];
    int depth[2][2];
    if (split_a && (!split_b || split_size(na) >= split_size(nb))) {
      for (int k = 0; k < 2; ++k) {
        pair[k][0] = na.first() + k, pair[k][1] = ib;
        depth[k][0] = da + 1, depth[k][1] = db;
      }
    } else {
      for (int k = 0; k < 2; ++k) {
        pair[k][0] = ia, pair[k][1] = nb.first() + k;
        depth[k][0] = da, depth[k][1] = db + 1;
      }
    }
    const SlabBound d0 = bv_distance(pair[0][0], pair[0][1], result_.distance,
                                     terminal(pair[0][0], pair[0][1], depth[0][0], depth[0][1]));
    const SlabBound d1 = bv_distance(pair[1][0], pair[1][1], result_.distance,
                                     terminal(pair[1][0], pair[1][1], depth[1][0], depth[1][1]));
    const int near = d1.distance < d0.distance ? 1 : 0;
    const SlabBound& cn = near ? d1 : d0;
    const SlabBound& cf = near ? d0 : d1;
    visit(pair[near][0], pair[near][1], depth[near][0], depth[near][1], cn);
    visit(pair[1 - near][0], pair[1 - near][1], depth[1 - near][0], depth[1 - near][1], cf);
  }

  // A BVTT leaf: the exact triangle distance, unless the triangles' bounding spheres are
  // already farther apart than the minimum so far. Either way a slab between two convex
  // sets, so the entry's normal serves the directional bound too.
  void triangle_pair(std::int32_t sa, std::int32_t sb) {
    const Triangle tri_a = slot_triangle_at(a_, sa, pose_);
    const Triangle tri_b = slot_triangle_of(b_, sb);
    const float radius_a = round_up(slot_radius_bound(a_, sa));
    Vec3 center_a, center_b;
    double ra, rb;
    triangle_sphere(tri_a, &center_a, &ra);
    triangle_sphere(tri_b, &center_b, &rb);
    const Vec3 between = center_b - center_a;
    const double reach = result_.distance + ra + rb;
    if (between.squaredNorm() > reach * reach) {
      const double length = between.norm();
      push(sa, sb, FrontNode::kTrianglePair, 0, {length - ra - rb, between / length}, radius_a);
      return;
    }
    ++result_.tri_tests;
    const ClosestPoints c = triangle_distance(tri_a, tri_b);
    if (c.distance < result_.distance) {
      result_.distance = c.distance;
      result_.tri_a = a_.slot_triangle_id(sa);
      result_.tri_b = b_.slot_triangle_id(sb);
      result_.point_a = c.point_a;
      result_.point_b = c.point_b;
    }
    push(sa, sb, FrontNode::kTrianglePair, 0, slab_of(c), radius_a);
  }

  const RssBvh& a_;
  const RssBvh& b_;
  const Pose pose_;
  const int stop_depth_;
  FrontList& front_;
  const FrontAging* aging_;
  const FrontKeeping& keeping_;
  const bool long_axes_;
  const double now_;
  DistanceResult result_;
};

}  // namespace

DistanceResult distance_query(const RssBvh& a, const RssBvh& b, const Pose& a_to_b, const FrontList& start,
                              int stop_depth, FrontList& front, const FrontAging* aging, double cutoff,
                              const FrontKeeping& keeping, bool long_axes) {
  return Traversal(a, b, a_to_b, stop_depth, front, aging, keeping, long_axes).run(start, cutoff);
}

FrontList root_front(const RssBvh& moving) {
  return {FrontNode{0, 0, 0, 0, moving.node(0).radius_bound, 0.0, Vec3::Zero(), 0.0}};
}

}  // namespace ccd
