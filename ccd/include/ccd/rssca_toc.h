// RSS-CA-ToC: the suite's best conservative advancement on the RSS hierarchy of RSS-CA.
// Where RSS-CA advances the whole model in lock-step (one time for every pair, a new
// distance query at each step), RSS-CA-ToC gives every pair of the bounding-volume
// traversal tree its own time: a best-first search over the pairs' certified
// time-of-contact bounds. The pair with the earliest bound is looked at next, at its own
// time: far apart, it is advanced by its own conservative step; close, it is split; a
// triangle pair within the threshold at the earliest time of all is the contact. No
// distance is computed more exactly than the step needs, and a pair that stays clear
// longer than the contact is never looked at again (time-of-contact culling).
// ccd/README.md ("RSS-CA-ToC") gives the algorithm and why every step is conservative.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "ccd/bvh.h"
#include "ccd/front_list.h"
#include "ccd/method.h"
#include "ccd/slab_bound.h"

namespace ccd {

class NodeHulls;      // node_hulls.h
class PlacedNode;     // node_pair_bound.h
class OriginSupport;  // origin_support.h

// Every addition over RSS-CA can be switched off, for the ablation.
struct RssCaTocOptions {
  bool sphere_stage = true;    // the search starts when the bounding spheres come within reach (thesis 3.3)
  bool directional = true;     // eq. 3.4 for every pair; off: eq. 3.5 with the pair's own radius
  bool center_bound = true;    // also the bound about the moving side's own centre (motion_bound.h)
  bool long_axes = true;       // a close node pair: also the cross product of the two long axes
  // A close node pair of which a node hugs its ball about the model origin: also the line
  // through the two origins, each node cut by that ball (ccd/README.md, "The origin line").
  bool origin_line = true;
  // With the origin line, at a time the search descends from the root pair: a node whose
  // cut ball reaches about as far as its ball (within the pair's split distance) reaches
  // only as far as its vertices' exact support, searched over its subtree; at that search's
  // later times, the supports found then, carried to the line's new direction (origin_support.h;
  // ccd/README.md, "The exact supports along the origin line").
  bool origin_support = true;
  bool exact_rss = false;      // the exact RSS distance where the cheap bounds would split a pair
  bool plane_bound = true;     // a close triangle pair's planes as separating axes before its exact distance
  bool leaf_vertices = true;   // a close pair with a leaf: the leaf's vertices along the other node's normal
  // A node pair taken again from the heap that its volumes would split, both of whose nodes
  // have a hull kept with the hierarchy (node_hulls.h): GJK on the two hulls, until it
  // decides the split (ccd/README.md, "The hull bound").
  bool hull_bound = true;
  // With hull_bound: also on the pairs split below such a pair at its time, each child pair
  // the cheap bounds would split (not below the root pair: there the volumes split the pairs
  // that are close). A long pass's pairs are large curved nodes whose volumes overlap where
  // the surfaces come close (MEASUREMENTS.md, "Convex hulls").
  bool hull_descent = true;
  // With hull_bound: also on a pair of which only one node has a kept hull, where the other
  // node's triangles have at most hull_vertices / 2 corners (21 triangles by default): GJK
  // between the hull and those corners, whose hull holds the node's triangles. A grazing pass
  // goes down to small nodes against large flat-sided ones, whose volumes overlap where the
  // hull does not (MEASUREMENTS.md, "Convex hulls").
  bool hull_corners = true;
  int hull_vertices = 128;  // the most vertices of a hull kept for GJK's scans (NodeHulls)
  bool split_by_reach = true;  // split the node reaching farther along the bound's axis; off: the larger (PQP)
  // With split_by_reach: a node more than breadth_ratio times as broad as the other
  // (RssNode::breadth_radius) is split whatever the reach, which then decides only between
  // nodes of about one size. Edge-on, a narrow node reaches farther along the axis than a
  // broad curved band face-on, so the reach alone splits the narrow side down to its leaves
  // while the band stays whole (ccd/README.md, "Which node is split"). 0: the reach always.
  double breadth_ratio = 4.0;
  // The features query starts from the waiting pairs that may be closer than the contact,
  // each judged by its own step's certificate; off: by eq. 3.5 over its whole wait.
  bool step_aging = true;
  // A pair closer than split_ratio * (the sum of its two nodes' sizes) is split, a farther
  // one advanced: far from each other, two children are no closer than their parents, so
  // splitting would only double the work.
  double split_ratio = 0.01;
  // A node's size there is its breadth (RssNode::breadth_radius): a long thin node's
  // children are as thin as it and as close, so its length says little about what a split
  // gains (ccd/README.md, "Splitting by breadth"). Off: its bounding-sphere radius.
  bool split_by_breadth = true;
  // Steps keep every pair contact_margin * threshold apart, so the models never touch
  // before the reported time and a motion whose distance reaches that clearance is never
  // stepped over (ccd/README.md). Closer to 1 than RSS-CA's 0.9: each pair steps on its
  // own clock, so the smaller room near the threshold costs only the closest pairs' steps.
  double contact_margin = 0.99;
  std::int64_t max_evaluations = 200000000;  // pair evaluations per query; beyond: iteration_limit
  // Bytes a triangle of the moving model the method may hold, hierarchy included (0, the
  // default: no cap). The waiting pairs get what the hierarchy leaves, and never less than
  // memory_floor bytes; when they fill it the search starts again from the root pair at
  // the earliest waiting time (ccd/README.md, "The heap's memory and its cap"). Off by
  // default: where a query needs more than the cap, restarts cost many times the query and
  // save little memory.
  double memory_budget = 0.0;
  // With a budget: a model of a few thousand triangles or fewer has a budget its hierarchy
  // nearly fills (a 12-triangle box's is less than its hierarchy), so the cap would buy
  // only restarts, for memory too small to matter.
  double memory_floor = 65536.0;
  // The hierarchy: split by the area heuristic (bvh.h), which leaves fewer pairs to
  // evaluate than PQP's rule (longest_axis, RSS-CA's) on every public model, into leaves of
  // up to three triangles (RSS-CA's: two). A leaf pair's triangles are placed once and most
  // of its triangle pairs are settled by their spheres or planes, so the level of node pairs
  // saved costs more than the triangle pairs it adds on every round model (the car pays
  // 2-3.5%), and the hierarchy holds 0.83-0.88 nodes a triangle instead of 1.15-1.19
  // (MEASUREMENTS.md, "Leaf sizes").
  BvhOptions bvh{3, BvhOptions::Split::area_heuristic};
};

// Reads "key=value" settings (stage1, directional, center_bound, long_axes, origin_line,
// origin_support, exact_rss, plane_bound, leaf_vertices, hull_bound, hull_descent, hull_corners, hull_vertices,
// split_by_reach,
// breadth_ratio, step_aging, split_ratio, split_by_breadth, contact_margin, max_evaluations,
// memory_budget, memory_floor, leaf_size, hierarchy_split);
// throws std::invalid_argument naming an unknown key or a bad value.
RssCaTocOptions rssca_toc_options(const MethodSettings& settings);

class RssCaToc final : public CcdMethod {
 public:
  // The two models may be the same mesh object: then one hierarchy serves both.
  RssCaToc(const Mesh& moving, const Mesh& fixed, const RssCaTocOptions& options = {});
  ~RssCaToc() override;

  CcdResult query(const CcdQuery& query) override;
  std::size_t memory_bytes() const override;

  const RssBvh& moving_bvh() const { return *moving_; }

  // A pair of the traversal tree waiting at its certified time: every triangle pair below
  // it stays farther apart than the clearance before `time`. `distance` is the bound it
  // had when last evaluated, at `evaluated`: the contact's features query ages it to skip
  // the pair. Both are rounded down to single precision (24 bytes a pair, the heap can
  // hold tens of thousands): an earlier time ages the bound more, so it stays a bound.
  // Triangle pairs have a < 0 (slot ~a of the moving model, slot b of the fixed one).
  struct TimedPair {
    double time;
    float evaluated;
    float distance;
    std::int32_t a, b;
  };
  // A pair's bound at the time being looked at: a slab between convex sets holding its
  // sides, the moving side within `radius` of `center_a` and within `radius_bound` of the
  // model origin.
  struct EvaluatedPair {
    std::int32_t a, b;  // as TimedPair
    // A node pair's two nodes in the placed-node stack (node_pair_bound.h), and that
    // stack's size when the pair was pushed: what it placed after is its descendants'.
    std::int32_t placed_a, placed_b, placed_end;
    bool split_a;  // the node split_by_reach (or PQP's rule) would split; breadth_ratio may overrule it at the split
    SlabBound bound;
    Vec3 center_a;
    double radius, radius_bound;
    // Farther than this, the pair is advanced; closer, split (a node pair) or, for a
    // triangle pair whose bound is then its exact distance, a contact.
    double split_distance;
  };

 private:
  std::shared_ptr<const RssBvh> moving_;
  std::shared_ptr<const RssBvh> fixed_;
  // The nodes' convex sets for the hull bound (null when it is off), shared as the hierarchies are.
  std::shared_ptr<const NodeHulls> moving_hulls_;
  std::shared_ptr<const NodeHulls> fixed_hulls_;
  RssCaTocOptions options_;
  // Kept between queries so a warm query allocates nothing.
  std::vector<TimedPair> queue_;  // time_heap.h: the earliest time on top
  std::size_t max_waiting_ = 0;   // pairs the heap may hold, from options_.memory_budget
  std::vector<EvaluatedPair> stack_;  // pairs looked at within one time
  std::vector<PlacedNode> placed_;    // the nodes of the stack's pairs, placed at that time
  std::vector<OriginSupport> supports_;  // the moving and the fixed model's, along the origin line
  std::vector<std::int32_t> corners_;    // a small node's corners for the hull bound (hull_corners)
  // The closest-features query at the contact time: where it starts, and its stopping
  // front, which it is told not to keep (always empty).
  FrontList start_front_, unused_front_;
};

}  // namespace ccd
