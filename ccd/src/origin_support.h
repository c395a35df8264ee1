// The exact support of a node's vertices along one direction: max over them of u.x, x from
// the model origin, the farthest the node's triangles reach along u (each is the convex hull
// of its vertices). The origin line's cut ball (node_pair_bound.h) bounds it from above, and
// is loose where the node's surface passes through the line: there every node from the
// root down reaches its ball's full radius, while the vertices fall short of it (between
// them, or in a golf ball's dimple). Internal to the library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "ccd/bvh.h"

namespace ccd {

// For one model and one direction, each node's support, found by branch and bound over the
// node's subtree and remembered for every node it is found for until the next direction: a
// child whose reach (a leaf's support, an internal node's sphere or cut ball) is no farther
// than the support already found in its sibling holds no farther vertex and is not searched
// (ccd/README.md, "The exact supports along the origin line").
class OriginSupport {
 public:
  // A new direction: unit `u`, in the model's own frame.
  void reset(const RssBvh& bvh, const Vec3& u);
  // Node `n` (of the model reset with): max of u.x over its vertices.
  double of(const RssNode& n) { return of(index(n)); }
  // An upper bound on node `n`'s support along unit `w` (its model's frame) from the support
  // already found for it along `u`, without a search; false where none was found. A support
  // is sublinear, h(u + d) <= h(u) + h(d), and the node's vertices lie in its bounding sphere
  // (centre c, radius r), so h(w) <= h(u) + (w - u).c + r |w - u|: h(u) itself along u, and
  // valid along the origin line of a later time, whose direction has moved from u.
  bool bound_along(const RssNode& n, const Vec3& w, double* bound) const;
  // Whether no support has been found along `u`: then bound_along finds none.
  bool empty() const { return used_ == 0; }
  // The table's bytes, kept between queries.
  std::size_t memory_bytes() const { return table_.capacity() * sizeof(Entry); }

 private:
  struct Entry {
    std::int32_t node;
    std::uint32_t direction;  // the direction it was found for (direction_)
    double support;
  };
  std::int32_t index(const RssNode& n) const { return static_cast<std::int32_t>(&n - bvh_->nodes().data()); }
  double of(std::int32_t node);
  double search(std::int32_t node);
  double leaf_support(const RssNode& leaf) const;
  const Entry* find(std::int32_t node) const;  // its slot, or the empty one where it would go
  Entry* find(std::int32_t node) { return const_cast<Entry*>(std::as_const(*this).find(node)); }
  void grow();

  const RssBvh* bvh_ = nullptr;
  Vec3 u_ = Vec3::Zero();
  std::uint32_t direction_ = 0;  // 0: no entry is current
  std::size_t used_ = 0;
  std::vector<Entry> table_;  // open addressing by node index, at most half full
};

}  // namespace ccd
