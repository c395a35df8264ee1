#include "fast/fast_ca.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ccd/method_settings.h"
#include "ccd/triangle_distance.h"

namespace fast {
namespace {

using ccd::Vec3;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

ccd::Triangle slot_triangle(const HullTree& tree, std::int32_t slot) {
  const auto& t = tree.slot_triangle(slot);
  return {{tree.vertex(t[0]), tree.vertex(t[1]), tree.vertex(t[2])}};
}

}  // namespace

FastCaOptions fast_options(const ccd::MethodSettings& settings) {
  FastCaOptions o;
  for (const auto& [key, value] : settings) {
    if (key == "contact_margin") o.contact_margin = ccd::setting_number("fast", key, value, 0.0, 0.999);
    else if (key == "max_iterations") o.max_iterations = static_cast<int>(ccd::setting_number("fast", key, value, 1.0, 1e9));
    else if (key == "tracking") o.front_tracking = ccd::setting_switch("fast", key, value);
    else if (key == "cache") o.cache_dir = value;
    else if (key == "decomposition") o.decomposition = patch_bound_from_name(value);
    else throw std::invalid_argument("unknown fast setting '" + key + "'");
  }
  return o;
}

FastCa::FastCa(const ccd::Mesh& moving, const ccd::Mesh& fixed, const FastCaOptions& options)
    : moving_(preprocess(moving, options.cache_dir, options.decomposition)),
      fixed_(&moving == &fixed ? moving_ : preprocess(fixed, options.cache_dir, options.decomposition)),
      options_(options) {}

FastCa::Evaluated FastCa::evaluate(const FrontPair& pair, const ccd::Pose& a_to_b, const Vec3& guess,
                                   ccd::QueryStats& stats) const {
  const HullNode& na = moving_.tree->node(pair.a);
  const HullNode& nb = fixed_.tree->node(pair.b);
  Evaluated e{pair, 0.0, Vec3::Zero(), 0.0};
  const ccd::GjkResult g = ccd::gjk_distance(moving_.tree->convex_vertices(na), a_to_b.rotation, a_to_b.translation,
                                   fixed_.tree->convex_vertices(nb),
                                   e.pair.simplex, guess, 0.01 * threshold_);
  ++stats.bv_tests;
  e.lower_bound = g.lower_bound;
  e.normal = g.normal;
  // The hulls are lower_bound apart along n and each point of A closes in along n at most
  // at eq. 3.4's rate, so the pair keeps the clearance for (lower_bound - clearance) / rate.
  const double rate = ccd::motion_bound_directional(velocity_, g.normal, na.radius_bound);
  e.step = rate > 0.0 ? (g.lower_bound - clearance_) / rate : kInfinity;
  return e;
}

FastCa::Contact FastCa::patch_distance(const HullNode& a, const HullNode& b, const ccd::Pose& a_to_b,
                                       const Vec3& normal, ccd::QueryStats& stats) {
  // Each triangle with its extent along the hulls' direction n: A's farthest point along
  // n, B's nearest.
  auto place = [&](const HullTree& tree, const HullNode& n, const ccd::Pose* pose, std::vector<PlacedTriangle>& out) {
    out.clear();
    for (std::int32_t s = n.first_slot; s < n.first_slot + n.slot_count; ++s) {
      PlacedTriangle p{slot_triangle(tree, s), Vec3::Zero(), 0.0, 0.0, s};
      if (pose != nullptr)
        for (Vec3& v : p.triangle.v) v = pose->apply(v);
      p.centre = (p.triangle.v[0] + p.triangle.v[1] + p.triangle.v[2]) / 3.0;
      for (const Vec3& v : p.triangle.v) p.radius = std::max(p.radius, (v - p.centre).norm());
      double lo = kInfinity, hi = -kInfinity;
      for (const Vec3& v : p.triangle.v) {
        lo = std::min(lo, v.dot(normal));
        hi = std::max(hi, v.dot(normal));
      }
      p.extent = pose != nullptr ? hi : lo;
      out.push_back(p);
    }
  };
  place(*moving_.tree, a, &a_to_b, patch_a_);
  place(*fixed_.tree, b, nullptr, patch_b_);
  // Two triangles are at least b's extent - a's extent apart (their projections on n).
  // A's triangles farthest along n first and B's nearest first: the likely closest pairs
  // come first, and a row, then the rest, ends once that bound reaches the best distance.
  std::sort(patch_a_.begin(), patch_a_.end(), [](const PlacedTriangle& x, const PlacedTriangle& y) { return x.extent > y.extent; });
  std::sort(patch_b_.begin(), patch_b_.end(), [](const PlacedTriangle& x, const PlacedTriangle& y) { return x.extent < y.extent; });
  Contact best;
  for (const PlacedTriangle& ta : patch_a_) {
    if (patch_b_.front().extent - ta.extent >= best.distance) break;
    for (const PlacedTriangle& tb : patch_b_) {
      if (tb.extent - ta.extent >= best.distance) break;
      // Nor can a pair whose bounding spheres are no closer than the best distance.
      const double reach = best.distance + ta.radius + tb.radius;
      if ((ta.centre - tb.centre).squaredNorm() >= reach * reach) continue;
      const ccd::ClosestPoints c = ccd::triangle_distance(ta.triangle, tb.triangle);
      ++stats.tri_tests;
      if (c.distance < best.distance) {
        best.distance = c.distance;
        best.slot_a = ta.slot;
        best.slot_b = tb.slot;
        best.point_a = c.point_a;
        best.point_b = c.point_b;
      }
    }
  }
  return best;
}

double FastCa::advance(const ccd::Pose& a_to_b, double remaining, Contact& contact, ccd::QueryStats& stats) {
  const HullTree& ta = *moving_.tree;
  const HullTree& tb = *fixed_.tree;
  double step = remaining;
  bool touching = false;
  contact.distance = kInfinity;
  next_front_.clear();
  std::size_t critical = 0;
  if (critical_ < front_.size()) std::swap(front_[0], front_[critical_]);  // a tight step early

  // A first direction from A to B, used only by the root pair's first GJK call.
  const Vec3 guess = a_to_b.translation.isZero() ? Vec3::UnitX() : Vec3(-a_to_b.translation);
  for (const FrontPair& start : front_) {
    stack_.push_back(evaluate(start, a_to_b, guess, stats));
    while (!stack_.empty()) {
      const Evaluated e = stack_.back();
      stack_.pop_back();
      const HullNode& na = ta.node(e.pair.a);
      const HullNode& nb = tb.node(e.pair.b);
      // Prune a pair that stays clear for longer than the step so far (Zhang et al.'s
      // culling of BVTT nodes by their time of contact bound), or once a contact is known,
      // a pair farther than it. A pair within the threshold is always looked into.
      if (touching ? e.lower_bound >= contact.distance : e.lower_bound > threshold_ && e.step >= step) {
        next_front_.push_back(e.pair);
        continue;
      }
      if (na.is_leaf() && nb.is_leaf()) {
        double pair_step = e.step;
        if (e.lower_bound <= threshold_) {
          // Hulls may touch where the surfaces do not: only the patches' own triangles
          // decide a contact. Their distance bounds the step with eq. 3.5.
          const Contact c = patch_distance(na, nb, a_to_b, e.normal, stats);
          if (c.distance <= threshold_) {
            touching = true;
            if (c.distance < contact.distance) contact = c;
          }
          const double rate = ccd::motion_bound_undirected(velocity_, na.radius_bound);
          pair_step = std::max(pair_step, rate > 0.0 ? (c.distance - clearance_) / rate : kInfinity);
        }
        if (!touching && pair_step < step) {
          step = pair_step;
          critical = next_front_.size();
        }
        next_front_.push_back(e.pair);
        continue;
      }
      // Descend into the larger node (by bounding-box size) unless it is a leaf.
      const bool split_a = nb.is_leaf() || (!na.is_leaf() && na.size >= nb.size);
      Evaluated children[2];
      for (int k = 0; k < 2; ++k) {
        const FrontPair child{split_a ? na.first_child + k : e.pair.a, split_a ? e.pair.b : nb.first_child + k, {}};
        children[k] = evaluate(child, a_to_b, e.normal, stats);
      }
      // The child likelier to set the step is popped first.
      if (children[0].step < children[1].step) std::swap(children[0], children[1]);
      stack_.push_back(children[0]);
      stack_.push_back(children[1]);
    }
  }
  critical_ = critical;
  front_.swap(next_front_);
  return touching ? 0.0 : step;
}

ccd::CcdResult FastCa::query(const ccd::CcdQuery& query) {
  if (!(query.threshold > 0.0) || !std::isfinite(query.threshold))
    throw std::invalid_argument("fast: the distance threshold must be positive and finite");
  ccd::CcdResult result;
  const ccd::LinearMotion motion = query.moving.relative_to(query.fixed);
  velocity_ = {motion.linear_velocity(), motion.angular_velocity()};
  threshold_ = query.threshold;
  clearance_ = options_.contact_margin * query.threshold;
  const FrontPair root{0, 0, {}};
  front_.assign(1, root);
  critical_ = 0;
  double t = 0.0;
  bool at_end = false;
  for (;;) {
    if (result.stats.total_iterations() >= options_.max_iterations) {
      result.status = ccd::QueryStatus::iteration_limit;
      return result;
    }
    Contact contact;
    const double step = advance(motion.at(t), 1.0 - t, contact, result.stats);
    ++result.stats.iterations[2];
    if (contact.distance <= threshold_) {
      result.collide = true;
      result.toc = t;
      result.distance = contact.distance;
      result.tri_moving = moving_.tree->slot_triangle_id(contact.slot_a);
      result.tri_fixed = fixed_.tree->slot_triangle_id(contact.slot_b);
      result.point_moving = query.fixed.apply(contact.point_a);
      result.point_fixed = query.fixed.apply(contact.point_b);
      return result;
    }
    if (at_end) return result;  // no contact in [0, 1]
    if (!options_.front_tracking) front_.assign(1, root);
    // Every pair keeps the clearance up to t + step; t = 1 is checked like any other time.
    if (t + step >= 1.0) {
      t = 1.0;
      at_end = true;
    } else {
      t += step;
    }
  }
}

std::size_t FastCa::memory_bytes() const {
  const std::size_t state = (front_.capacity() + next_front_.capacity()) * sizeof(FrontPair) +
                            stack_.capacity() * sizeof(Evaluated) +
                            (patch_a_.capacity() + patch_b_.capacity()) * sizeof(PlacedTriangle);
  return moving_.tree->memory_bytes() + state;
}

}  // namespace fast
