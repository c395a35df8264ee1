#include "origin_support.h"

#include <algorithm>
#include <cmath>

#include "node_pair_bound.h"

namespace ccd {

void OriginSupport::reset(const RssBvh& bvh, const Vec3& u) {
  bvh_ = &bvh;
  u_ = u;
  used_ = 0;
  if (++direction_ == 0) {  // wrapped: entries of an old direction could pass for current
    for (Entry& e : table_) e.direction = 0;
    direction_ = 1;
  }
}

double OriginSupport::of(std::int32_t node) {
  if (table_.empty()) grow();  // the first support a model asks for: most never do, and hold no table
  if (const Entry* e = find(node); e->direction == direction_) return e->support;
  const double support = search(node);  // may grow the table: find the slot after
  if (2 * (used_ + 1) > table_.size()) grow();
  *find(node) = {node, direction_, support};
  ++used_;
  return support;
}

double OriginSupport::search(std::int32_t node) {
  const RssNode& n = bvh_->node(node);
  if (n.is_leaf()) return leaf_support(n);
  // The child more likely to hold the farthest vertex first: a leaf by its support (a few
  // vertices), an internal node by its centre along u (no reach is needed to order them).
  // The other is searched only if it could reach past the support found: a leaf by its
  // support, an internal node by its sphere, then by its cut ball, each at least the
  // support of what lies below it.
  const std::int32_t c = n.first();
  const RssNode* child[2] = {&bvh_->node(c), &bvh_->node(c + 1)};
  auto order_key = [&](const RssNode& k) { return k.is_leaf() ? leaf_support(k) : u_.dot(k.center_point()); };
  const double key[2] = {order_key(*child[0]), order_key(*child[1])};
  const int first = key[0] >= key[1] ? 0 : 1, second = 1 - first;
  const double support = child[first]->is_leaf() ? key[first] : of(c + first);
  const RssNode& other = *child[second];
  if (other.is_leaf()) return std::max(support, key[second]);
  if (std::min<double>(other.radius_bound, key[second] + other.sphere_radius()) <= support) return support;
  if (origin_ball_reach(other, other.axes(), other.center_point(), u_, support) <= support) return support;
  return std::max(support, of(c + second));
}

double OriginSupport::leaf_support(const RssNode& leaf) const {
  double support = -INFINITY;
  for (std::int32_t s = leaf.first(); s < leaf.first() + leaf.count(); ++s)
    for (const std::int32_t v : bvh_->slot_triangle(s)) support = std::max(support, u_.dot(bvh_->vertex(v)));
  return support;
}

bool OriginSupport::bound_along(const RssNode& n, const Vec3& w, double* bound) const {
  if (used_ == 0) return false;
  const Entry* e = find(index(n));
  if (e->direction != direction_) return false;
  const Vec3 d = w - u_;
  *bound = e->support + d.dot(n.center_point()) + n.sphere_radius() * d.norm();
  return true;
}

const OriginSupport::Entry* OriginSupport::find(std::int32_t node) const {
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = static_cast<std::size_t>(node) * 2654435761u & mask;; i = (i + 1) & mask)
    if (table_[i].direction != direction_ || table_[i].node == node) return &table_[i];
}

void OriginSupport::grow() {
  std::vector<Entry> old;
  old.swap(table_);
  table_.assign(std::max<std::size_t>(64, 2 * old.size()), Entry{0, 0, 0.0});
  for (const Entry& e : old)
    if (e.direction == direction_) *find(e.node) = e;
}

}  // namespace ccd
