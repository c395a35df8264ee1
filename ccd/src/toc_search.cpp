// RSS-CA-ToC's query: best-first search over the traversal tree's pairs by their certified
// time-of-contact bounds (rssca_toc.h; ccd/README.md, "RSS-CA-ToC").
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ccd/distance_query.h"
#include "ccd/gjk_distance.h"
#include "ccd/motion_bound.h"
#include "ccd/node_hulls.h"
#include "ccd/rssca_toc.h"
#include "ccd/time_heap.h"
#include "node_pair_bound.h"
#include "origin_support.h"
#include "round_up.h"

namespace ccd {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

using TimedPair = RssCaToc::TimedPair;
using Evaluated = RssCaToc::EvaluatedPair;

class TocSearch {
 public:
  struct Contact {
    std::int32_t slot_a = -1, slot_b = -1;
    ClosestPoints points{kNever, Vec3::Zero(), Vec3::Zero()};
  };

  TocSearch(const RssBvh& moving, const RssBvh& fixed, const RssCaTocOptions& options, const LinearMotion& motion,
            double threshold, std::vector<TimedPair>& queue, std::size_t max_waiting, std::vector<Evaluated>& stack,
            std::vector<PlacedNode>& placed, std::vector<OriginSupport>& supports, const NodeHulls* moving_hulls,
            const NodeHulls* fixed_hulls, std::vector<std::int32_t>& corners, CcdResult& result)
      : a_(moving), b_(fixed), hulls_a_(moving_hulls), hulls_b_(fixed_hulls), options_(options), poses_(motion),
        velocity_{motion.linear_velocity(), motion.angular_velocity()}, threshold_(threshold),
        clearance_(options.contact_margin * threshold), queue_(queue), max_waiting_(max_waiting), stack_(stack),
        placed_(placed), supports_(supports), corners_(corners), result_(result) {}

  // The earliest time at which a triangle pair is within the threshold, every pair having
  // kept the clearance before it; false when there is none in [0, 1] (or the search gave up).
  bool run(double start, double* toc, Contact* contact) {
    queue_.clear();
    queue_.push_back({start, round_down(start), 0.0f, 0, 0});
    QueryStats& stats = result_.stats;
    while (!queue_.empty()) {
      if (queue_.size() > max_waiting_ - max_waiting_ / 4) restart();
      const TimedPair next = time_heap_pop(queue_);
      ++stats.iterations[2];
      now_ = next.time;
      pose_ = poses_.at(now_);
      origin_line_.length = pose_.translation.norm();  // the fixed model's origin is its frame's
      origin_line_.direction = origin_line_.length > 0.0 ? Vec3(-pose_.translation / origin_line_.length) : Vec3::Zero();
      const bool from_root = next.a == 0 && next.b == 0;
      search_supports(from_root);
      hulls_in_descent_ = hulls_a_ != nullptr && options_.hull_descent && !from_root;
      // Every pair below `next` is looked at now, at next.time: the earliest of all. Depth
      // first, the nearer child first, so a contact below is reached early.
      stack_.clear();
      placed_.clear();
      stack(next.a < 0 ? triangle_pair(~next.a, next.b) : taken_pair(next.a, next.b));
      while (!stack_.empty()) {
        if (stats.bv_tests + stats.tri_tests >= options_.max_evaluations) {
          result_.status = QueryStatus::iteration_limit;
          return false;
        }
        const Evaluated& e = stack_.back();  // valid until the stack grows: advance only queues
        placed_.erase(placed_.begin() + e.placed_end, placed_.end());  // the nodes of pairs already done
        if (e.bound.distance > e.split_distance) {
          advance(e);
          stack_.pop_back();
        } else if (e.a < 0) {  // a triangle pair, exactly: within the threshold
          // Its closest points again (the stack keeps only a pair's slab): once a query.
          contact->slot_a = ~e.a;
          contact->slot_b = e.b;
          contact->points = triangle_distance(slot_triangle_at(a_, ~e.a, pose_), slot_triangle_of(b_, e.b));
          *toc = now_;
          return true;
        } else {
          const std::int32_t a = e.a, b = e.b, placed_a = e.placed_a, placed_b = e.placed_b;
          const bool split_a = e.split_a;
          stack_.pop_back();
          split(a, placed_a, b, placed_b, split_a);
        }
      }
    }
    return false;
  }

  // What is left of the search at the contact time that can still be closer than
  // `cutoff`: the pairs of the contact time itself, and each waiting pair whose bound at
  // now, from the certificate of its own step, does not exceed it. A pair evaluated at `e`
  // with bound d and put to wait until T had a step over which the gain of its bound,
  // g(s) (linear, or alpha s + beta s^2 with beta >= 0: convex, g(0) = 0), stays within
  // d - c; by convexity g(now - e) <= (now - e) / (T - e) * (d - c), so the pair is at least
  // d - (d - c) (now - e) / (T - e) apart now (ccd/README.md, "RSS-CA-ToC"). Every other
  // triangle pair lies below a pair left out, or was dropped (farther than the threshold
  // to the end), so a distance query from this front finds the closest pair.
  void remaining_front(double cutoff, FrontList& front) const {
    front.clear();
    // More than a quarter of the heap's room would be needed: the root pair covers it all.
    const std::size_t max_entries = std::max<std::size_t>(16, max_waiting_ / 4);
    bool overflow = false;
    auto add = [&](std::int32_t a, std::int32_t b, double bound_now) {
      if (overflow || bound_now > cutoff) return;
      if (front.size() == max_entries) {
        overflow = true;
        return;
      }
      if (front.size() == front.capacity()) front.reserve(std::min(max_entries, std::max<std::size_t>(16, 2 * front.size())));
      const bool triangles = a < 0;
      front.push_back({triangles ? ~a : a, b, triangles ? FrontNode::kTrianglePair : std::int16_t{0}, 0, 0.0f,
                       bound_now, Vec3::Zero(), now_});
    };
    for (const TimedPair& p : queue_) {
      // Rounded down, `evaluated` and `distance` only lower the bound; a pair put to wait at
      // t = 1 had a step at least that long. A restart's root pair (distance 0) is taken.
      const double d = p.distance;
      if (!(d > cutoff && now_ > p.evaluated)) {  // else p.time >= now_ > p.evaluated
        add(p.a, p.b, d);
      } else if (options_.step_aging) {
        // Above the cutoff by more than half of d - cutoff wherever (d - cutoff) (T - e) >
        // 2 (d - c) (now - e): left out without the division, as add() would leave it.
        const double wait = p.time - p.evaluated, waited = now_ - p.evaluated;
        if ((d - cutoff) * wait > 2.0 * (d - clearance_) * waited) continue;
        add(p.a, p.b, d - (d - clearance_) * waited / wait);
      } else {  // eq. 3.5 over the wait (FrontAging's argument)
        const float radius_a = p.a < 0 ? round_up(slot_radius_bound(a_, ~p.a)) : a_.node(p.a).radius_bound;
        add(p.a, p.b, d - motion_bound_undirected(velocity_, radius_a) * (now_ - p.evaluated));
      }
    }
    for (const Evaluated& e : stack_) add(e.a, e.b, e.bound.distance);
    if (overflow) {
      front.clear();
      front.push_back(root_front(a_).front());
    }
  }

 private:
  // The nodes' exact supports along the origin line, searched only at a time the search
  // descends from the root pair (the first, and after a restart): there every pair about
  // the line is split from the root down, each node reaching its ball's full radius, and a
  // search over one tree at a time costs less than the pairs it spares. Later times start
  // from small pairs, which the searches would cost more than they save; there the supports
  // found at that time still bound their nodes' reach along the line (bound_along).
  void search_supports(bool from_root) {
    if (!from_root) {  // the tables of the last search stay, for their supports found
      origin_line_.search_supports = false;
      return;
    }
    const bool search = options_.origin_line && options_.origin_support && origin_line_.length > 0.0;
    origin_line_.moving_support = search ? &supports_[0] : nullptr;
    origin_line_.fixed_support = search ? &supports_[1] : nullptr;
    origin_line_.search_supports = search;
    if (!search) return;
    // The moving model's vertices x reach u.(R x) from its origin: along R^T u in its frame.
    supports_[0].reset(a_, pose_.rotation.transpose() * origin_line_.direction);
    supports_[1].reset(b_, -origin_line_.direction);
  }

  // Every waiting pair is clear until its time, none earlier than the heap's top, so the
  // root pair at that time covers them all (ccd/README.md, "The heap's memory and its
  // cap"): the heap drops to one pair, once per time (again at the same time it would only
  // rebuild the same heap).
  void restart() {
    const double earliest = queue_.front().time;
    if (!(earliest > restarted_at_)) return;
    restarted_at_ = earliest;
    queue_.clear();
    queue_.push_back({earliest, round_down(earliest), 0.0f, 0, 0});
  }

  // Puts a pair to wait in the heap, grown by a quarter of its size when full (not
  // doubled: the heap is the search's memory, and what it holds beyond a query's peak is
  // held for nothing; the copies are a cold query's only), up to its room.
  void wait(const TimedPair& p) {
    if (queue_.size() == queue_.capacity()) {
      const std::size_t grown = std::max<std::size_t>(64, queue_.size() + queue_.size() / 4);
      queue_.reserve(queue_.size() < max_waiting_ ? std::min(grown, max_waiting_) : grown);
    }
    time_heap_push(queue_, p);
  }

  // Places node `i` of the moving (fixed) model at the time looked at; returns its index
  // in placed_.
  std::int32_t place_a(std::int32_t i) {
    placed_.emplace_back(a_.node(i), &pose_);
    return static_cast<std::int32_t>(placed_.size() - 1);
  }
  std::int32_t place_b(std::int32_t i) {
    placed_.emplace_back(b_.node(i), nullptr);
    return static_cast<std::int32_t>(placed_.size() - 1);
  }

  // Nodes ia and ib, placed at placed_[pa] and placed_[pb]. Close, a leaf's own vertices
  // may still keep the pair farther than the split distance.
  Evaluated node_pair(std::int32_t ia, std::int32_t pa, std::int32_t ib, std::int32_t pb) {
    ++result_.stats.bv_tests;
    PlacedNode& na = placed_[static_cast<std::size_t>(pa)];
    PlacedNode& nb = placed_[static_cast<std::size_t>(pb)];
    const double size = options_.split_by_breadth ? na.node().breadth_radius() + nb.node().breadth_radius()
                                                  : na.sphere_radius() + nb.sphere_radius();
    const double split_distance = std::max(threshold_, options_.split_ratio * size);
    const NodePairBound bound =
        node_pair_bound(na, nb, pose_, split_distance, options_.exact_rss, options_.long_axes,
                        options_.origin_line && origin_line_.length > 0.0 ? &origin_line_ : nullptr);
    // Member by member: a braced initializer had the pair zeroed first (rep stos, 3% of a query).
    Evaluated e;
    e.a = ia, e.b = ib, e.placed_a = pa, e.placed_b = pb, e.placed_end = 0;
    e.split_a = options_.split_by_reach ? bound.a_reaches_farther : split_size(na.node()) >= split_size(nb.node());
    e.bound = bound.slab;
    e.center_a = na.center();
    e.radius = na.sphere_radius();
    e.radius_bound = na.node().radius_bound;
    e.split_distance = split_distance;
    if (options_.leaf_vertices && !(e.bound.distance > split_distance)) {
      if (na.node().is_leaf()) keep_wider(leaf_vertex_bound(a_, na.node(), &pose_, nb), &e.bound);
      if (nb.node().is_leaf()) keep_wider(leaf_vertex_bound(b_, nb.node(), nullptr, na), &e.bound);
    }
    return e;
  }

  // A node pair taken from the heap. If the volumes would split it, the hull bound may
  // still keep it apart; the root pair, whose nodes are the whole models, and the pairs
  // below it at the same time never get it: there the volumes split the pairs that are
  // close, and GJK would cost more than it saves. node_pair's own bounds, a leaf's vertices
  // among them, come first: they are cheaper.
  Evaluated taken_pair(std::int32_t ia, std::int32_t ib) {
    const std::int32_t pa = place_a(ia), pb = place_b(ib);
    Evaluated e = node_pair(ia, pa, ib, pb);
    if (hulls_a_ != nullptr && !(ia == 0 && ib == 0)) tighten_by_hulls(e);
    return e;
  }

  // The hull bound on a node pair the cheap bounds would split (hull_bound below).
  void tighten_by_hulls(Evaluated& e) {
    if (e.bound.distance > e.split_distance) return;
    keep_wider(hull_bound(e.a, placed_[static_cast<std::size_t>(e.placed_a)], e.b,
                          placed_[static_cast<std::size_t>(e.placed_b)], e.bound, e.split_distance),
               &e.bound);
  }

  // GJK on the two nodes' hulls (node_hulls.h), or on one node's hull and the other's
  // corners (hull_corners), only until it decides on which side of the split distance the
  // pair lies. Its lower bound and normal are a slab between the two sets, whose hulls hold
  // the nodes' triangles. It starts from the cheap slab's normal, where the volumes are
  // apart; where they overlap, from the last hull slab's normal found at this query (nearby
  // pairs of one contact region share their separating direction), else from the line
  // between the centres. Any first direction gives a valid bound.
  SlabBound hull_bound(std::int32_t ia, const PlacedNode& na, std::int32_t ib, const PlacedNode& nb,
                       const SlabBound& cheap, double split_distance) {
    const SlabBound none{-kNever, Vec3::Zero()};
    const bool hull_a = hulls_a_->has_hull(ia), hull_b = hulls_b_->has_hull(ib);
    ConvexVertices set_a{}, set_b{};
    if (hull_a && hull_b) {
      set_a = hulls_a_->hull(ia);
      set_b = hulls_b_->hull(ib);
    } else if (hull_b && options_.hull_corners && node_corners(a_, ia, &set_a)) {
      set_b = hulls_b_->hull(ib);
    } else if (hull_a && options_.hull_corners && node_corners(b_, ib, &set_b)) {
      set_a = hulls_a_->hull(ia);
    } else {
      return none;
    }
    ++result_.stats.bv_tests;
    GjkSimplex cold;
    const Vec3 guess = cheap.distance > 0.0          ? cheap.normal
                       : last_hull_normal_.isZero() ? Vec3(nb.center() - na.center())
                                                     : last_hull_normal_;
    const GjkResult g = gjk_distance(set_a, pose_.rotation, pose_.translation, set_b, cold, guess,
                                     kHullTolerance * split_distance, split_distance);
    if (!(g.lower_bound > 0.0)) return none;
    last_hull_normal_ = g.normal;
    return {g.lower_bound, g.normal};
  }
  // Node i's triangles' corners, repeats and all, where they number at most half a kept
  // hull's most vertices (a scan of them costs no more than half a hull's): the triangles
  // lie in the hull of their corners, as a node's lie in its kept hull.
  bool node_corners(const RssBvh& bvh, std::int32_t i, ConvexVertices* set) {
    const auto slots = bvh.slot_range(i);
    if (3 * (slots.second - slots.first) > options_.hull_vertices / 2) return false;
    corners_.clear();
    bvh.append_corners(slots, corners_);
    *set = {bvh.vertex_data(), static_cast<std::int32_t>(corners_.size()), nullptr, nullptr, corners_.data()};
    return true;
  }

  // GJK's own stopping gap, a fraction of the split distance: the decision usually comes first.
  static constexpr double kHullTolerance = 0.25;

  static void keep_wider(const SlabBound& candidate, SlabBound* bound) {
    if (candidate.distance > bound->distance) *bound = candidate;
  }

  // A triangle placed at the time looked at, with its bounding sphere (and, on the moving
  // side, its reach from the model origin): placed once for every pair of a leaf pair it is in.
  struct PlacedTriangle {
    Triangle triangle;
    Vec3 center;
    double radius;
    double radius_bound;  // the moving side's only
  };
  PlacedTriangle place_triangle_a(std::int32_t slot) const {
    return placed_triangle(slot_triangle_at(a_, slot, pose_), slot_radius_bound(a_, slot));
  }
  PlacedTriangle place_triangle_b(std::int32_t slot) const { return placed_triangle(slot_triangle_of(b_, slot), 0.0); }
  static PlacedTriangle placed_triangle(const Triangle& triangle, double radius_bound) {
    PlacedTriangle t{triangle, Vec3::Zero(), 0.0, radius_bound};
    triangle_sphere(t.triangle, &t.center, &t.radius);
    return t;
  }

  Evaluated triangle_pair(std::int32_t sa, std::int32_t sb) {
    return triangle_pair(sa, place_triangle_a(sa), sb, place_triangle_b(sb));
  }

  // Far, a triangle pair's bound is its spheres'; close, its planes' when they keep it
  // farther than the split distance; else its exact distance.
  Evaluated triangle_pair(std::int32_t sa, const PlacedTriangle& ta, std::int32_t sb, const PlacedTriangle& tb) {
    // Every member given: a braced initializer that leaves one out has the pair zeroed first.
    auto evaluated = [&](const SlabBound& bound, double split_distance) -> Evaluated {
      return {~sa, sb, -1, -1, 0, false, bound, ta.center, ta.radius, ta.radius_bound, split_distance};
    };
    const Vec3 between = tb.center - ta.center;
    const double length = between.norm();
    const double far = std::max(threshold_, options_.split_ratio * (ta.radius + tb.radius));
    if (length - ta.radius - tb.radius > far) return evaluated({length - ta.radius - tb.radius, between / length}, far);
    if (options_.plane_bound) {
      const SlabBound planes = triangle_plane_bound(ta.triangle, tb.triangle, ta.center);
      if (planes.distance > far) return evaluated(planes, far);
    }
    ++result_.stats.tri_tests;
    return evaluated(slab_of(triangle_distance(ta.triangle, tb.triangle)), threshold_);
  }

  // Evaluates a close pair's children now: the far ones advanced at once, the close ones
  // stacked, the nearer on top. The node kept is paired, as placed, with both children of
  // the other. `prefer_a`: the pair's choice of node to split (Evaluated::split_a) while
  // neither is a leaf, overruled by breadth_ratio (broader_or): decided here, where only the
  // pairs split pay for the two breadths, not every pair evaluated.
  void split(std::int32_t ia, std::int32_t placed_a, std::int32_t ib, std::int32_t placed_b, bool prefer_a) {
    const RssNode& na = a_.node(ia);
    const RssNode& nb = b_.node(ib);
    if (na.is_leaf() && nb.is_leaf()) {  // the BVTT's leaves: one triangle pair each
      PlacedTriangle fixed[RssNode::kMaxCount];
      for (std::int32_t k = 0; k < nb.count(); ++k) fixed[k] = place_triangle_b(nb.first() + k);
      for (std::int32_t sa = na.first(); sa < na.first() + na.count(); ++sa) {
        const PlacedTriangle moving = place_triangle_a(sa);
        for (std::int32_t k = 0; k < nb.count(); ++k) look_at(triangle_pair(sa, moving, nb.first() + k, fixed[k]));
      }
      return;
    }
    const bool split_a = !na.is_leaf() && (nb.is_leaf() || broader_or(prefer_a, na, nb));
    const std::int32_t c = split_a ? na.first() : nb.first();
    const std::int32_t p0 = split_a ? place_a(c) : place_b(c), p1 = split_a ? place_a(c + 1) : place_b(c + 1);
    Evaluated first = split_a ? node_pair(c, p0, ib, placed_b) : node_pair(ia, placed_a, c, p0);
    Evaluated second = split_a ? node_pair(c + 1, p1, ib, placed_b) : node_pair(ia, placed_a, c + 1, p1);
    if (hulls_in_descent_) {  // below a pair taken again, as on it (RssCaTocOptions::hull_descent)
      tighten_by_hulls(first);
      tighten_by_hulls(second);
    }
    const bool second_farther = first.bound.distance < second.bound.distance;
    look_at(second_farther ? second : first);
    look_at(second_farther ? first : second);
  }

  // The reach's choice of node to split decides only between nodes of about one breadth: a
  // node more than breadth_ratio times as broad as the other is split (ccd/README.md,
  // "Which node is split").
  bool broader_or(bool prefer_a, const RssNode& na, const RssNode& nb) const {
    const double ratio = options_.breadth_ratio;
    if (!options_.split_by_reach || !(ratio > 0.0)) return prefer_a;
    const double breadth_a = na.breadth_radius(), breadth_b = nb.breadth_radius();
    if (breadth_a > ratio * breadth_b) return true;
    if (breadth_b > ratio * breadth_a) return false;
    return prefer_a;
  }

  void look_at(const Evaluated& e) {
    if (e.bound.distance > e.split_distance) advance(e);
    else stack(e);
  }

  // Pushes a pair to be looked at within this time, with the placed nodes' stack size.
  void stack(const Evaluated& e) {
    stack_.push_back(e);
    stack_.back().placed_end = static_cast<std::int32_t>(placed_.size());
  }

  // Queues a pair farther apart than the threshold at the end of its conservative step.
  void advance(const Evaluated& e) {
    if (now_ >= 1.0) return;  // t = 1 evaluated: farther than the threshold at the end
    const Vec3& n = e.bound.normal;
    const ApproachBound approach =
        !options_.directional  ? ApproachBound::undirected(velocity_, e.radius_bound)
        : options_.center_bound ? ApproachBound(velocity_, n, e.radius_bound, e.center_a - pose_.translation, e.radius)
                                : ApproachBound(velocity_, n, e.radius_bound);
    // Farther than the threshold to the end (the test without the step's root): dropped.
    if (approach.stays_within(e.bound.distance - threshold_, 1.0 - now_)) return;
    // Else clear of the clearance until its step ends, or evaluated at t = 1.
    const double next = now_ + approach.step(e.bound.distance - clearance_);
    wait({std::min(next, 1.0), round_down(now_), round_down(e.bound.distance), e.a, e.b});
  }

  const RssBvh& a_;
  const RssBvh& b_;
  const NodeHulls* const hulls_a_;  // null: no hull bound
  const NodeHulls* const hulls_b_;
  const RssCaTocOptions& options_;
  const MotionSampler poses_;
  const RelativeVelocity velocity_;
  const double threshold_;
  const double clearance_;
  std::vector<TimedPair>& queue_;
  const std::size_t max_waiting_;
  std::vector<Evaluated>& stack_;
  std::vector<PlacedNode>& placed_;
  std::vector<OriginSupport>& supports_;
  std::vector<std::int32_t>& corners_;  // node_corners' set
  CcdResult& result_;
  double now_ = 0.0;
  double restarted_at_ = -1.0;
  bool hulls_in_descent_ = false;  // the hull bound on the pairs split at this time too
  Vec3 last_hull_normal_ = Vec3::Zero();  // hull_bound's first direction where the volumes overlap
  Pose pose_;
  OriginLine origin_line_{Vec3::Zero(), 0.0};  // at pose_
};

}  // namespace

CcdResult RssCaToc::query(const CcdQuery& query) {
  if (!(query.threshold > 0.0) || !std::isfinite(query.threshold))
    throw std::invalid_argument("rssca-toc: the distance threshold must be positive and finite");
  CcdResult result;
  const LinearMotion motion = query.moving.relative_to(query.fixed);
  double start = 0.0;
  if (options_.sphere_stage) {  // thesis eq. 3.2, as RSS-CA's stage 1
    result.stats.iterations[0] = 1;
    const double reach = moving_->origin_sphere_radius() + fixed_->sphere_radius() + query.threshold;
    start = sphere_reach_time(motion.start.translation - fixed_->sphere_center(), motion.linear_velocity(), reach);
    if (start > 1.0) return result;
  }
  TocSearch search(*moving_, *fixed_, options_, motion, query.threshold, queue_, max_waiting_, stack_, placed_, supports_,
                   moving_hulls_.get(), fixed_hulls_.get(), corners_, result);
  double toc = 1.0;
  TocSearch::Contact contact;
  if (!search.run(start, &toc, &contact)) return result;
  // The pair found is within the threshold; report the closest pair at that time: a
  // distance query from what is left of the search, looking only for pairs closer than the
  // one found (none can be when the pair found touches), keeping no front of its own; with
  // the long axes as the search has them (two flat sides of slivers that meet hold many
  // pairs about as close as the contact, which the six axes alone split to their triangles).
  DistanceResult closest;
  if (contact.points.distance > 0.0) {
    search.remaining_front(contact.points.distance, start_front_);
    FrontKeeping no_front;
    no_front.max_entries = 0;
    closest = distance_query(*moving_, *fixed_, motion.at(toc), start_front_, kFullDepth, unused_front_, nullptr,
                             contact.points.distance, no_front, options_.long_axes);
  }
  result.stats.bv_tests += closest.bv_tests;
  result.stats.tri_tests += closest.tri_tests;
  result.collide = true;
  result.toc = toc;
  if (closest.tri_a >= 0) {
    result.distance = closest.distance;
    result.tri_moving = closest.tri_a;
    result.tri_fixed = closest.tri_b;
    result.point_moving = query.fixed.apply(closest.point_a);
    result.point_fixed = query.fixed.apply(closest.point_b);
  } else {
    result.distance = contact.points.distance;
    result.tri_moving = moving_->slot_triangle_id(contact.slot_a);
    result.tri_fixed = fixed_->slot_triangle_id(contact.slot_b);
    result.point_moving = query.fixed.apply(contact.points.point_a);
    result.point_fixed = query.fixed.apply(contact.points.point_b);
  }
  return result;
}

}  // namespace ccd
