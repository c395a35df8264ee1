#include "ccd/node_hulls.h"

#include <algorithm>
#include <stdexcept>

#include "ccd/convex_hull.h"

namespace ccd {
namespace {

constexpr std::size_t kCandidates = 4;

std::int32_t triangle_count(std::pair<std::int32_t, std::int32_t> range) { return range.second - range.first; }

}  // namespace

NodeHulls::NodeHulls(const RssBvh& bvh, int max_vertices) : bvh_(bvh) {
  if (max_vertices < 4) throw std::invalid_argument("node hulls: hull_vertices must be at least 4");
  const int max_triangles = max_vertices / 2;  // nodes up to this many triangles get no hull
  const auto node_count = static_cast<std::int32_t>(bvh.nodes().size());
  kept_.assign((static_cast<std::size_t>(node_count) + 63) / 64, 0);
  // Children come after their parent, so a reverse sweep sees both children first. A hull's
  // vertices are among its children's hull vertices, so each node's hull is built from
  // those (a child without a hull gives its triangles' corners); each is kept until its
  // parent is built, even where it has too many vertices to keep for GJK.
  std::vector<std::vector<std::int32_t>> hull(static_cast<std::size_t>(node_count));
  // A node whose children's hulls have more than kCandidates * max_vertices vertices between
  // them is given no hull, nor are its ancestors: their hulls are rarely small enough to
  // keep, and qhull on thousands of points was a third of the build (MEASUREMENTS.md).
  std::vector<bool> given_up(static_cast<std::size_t>(node_count), false);
  const std::size_t candidates = kCandidates * static_cast<std::size_t>(max_vertices);
  std::vector<Vec3> points;
  std::vector<std::int32_t> ids;
  for (std::int32_t i = node_count - 1; i >= 0; --i) {
    const auto slots = bvh.slot_range(i);
    if (triangle_count(slots) <= max_triangles) continue;
    ids.clear();
    const RssNode& n = bvh.node(i);
    bool give_up = false;
    if (n.is_leaf()) bvh.append_corners(slots, ids);  // a leaf this large: a large leaf_size
    for (std::int32_t c = n.first(); !n.is_leaf() && c < n.first() + 2; ++c) {
      const auto child_slots = bvh.slot_range(c);
      if (triangle_count(child_slots) <= max_triangles) {
        bvh.append_corners(child_slots, ids);
      } else {
        give_up = give_up || given_up[c];
        ids.insert(ids.end(), hull[c].begin(), hull[c].end());
        std::vector<std::int32_t>().swap(hull[c]);
      }
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    if (give_up || ids.size() > candidates) {
      given_up[i] = true;
      continue;
    }
    points.clear();
    for (std::int32_t v : ids) points.push_back(bvh.vertex(v));
    for (std::int32_t k : convex_hull(points).vertices) hull[i].push_back(ids[k]);
    const auto count = static_cast<std::int32_t>(hull[i].size());
    if (count > max_vertices) continue;
    entries_.push_back({i, static_cast<std::int32_t>(vertices_.size()), count});
    vertices_.insert(vertices_.end(), hull[i].begin(), hull[i].end());
    kept_[static_cast<std::size_t>(i) / 64] |= std::uint64_t{1} << (i % 64);
  }
  std::reverse(entries_.begin(), entries_.end());  // into increasing node order, for hull()
  entries_.shrink_to_fit();
  vertices_.shrink_to_fit();
}

ConvexVertices NodeHulls::hull(std::int32_t i) const {
  const auto e = std::lower_bound(entries_.begin(), entries_.end(), i,
                                  [](const Entry& entry, std::int32_t node) { return entry.node < node; });
  return {bvh_.vertex_data(), e->count, nullptr, nullptr, vertices_.data() + e->first};
}

std::size_t NodeHulls::memory_bytes() const {
  return entries_.capacity() * sizeof(Entry) + vertices_.capacity() * sizeof(std::int32_t) +
         kept_.capacity() * sizeof(std::uint64_t);
}

}  // namespace ccd
