// Convex hulls of an RSS hierarchy's larger nodes, for GJK where a node pair's volumes are
// too loose to decide it (RSS-CA-ToC's hull bound; ccd/README.md, "The hull bound"). A
// node's hull holds its triangles, so a lower bound on the distance of two hulls bounds
// every triangle pair below the two nodes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ccd/bvh.h"
#include "ccd/convex_support.h"

namespace ccd {

class NodeHulls {
 public:
  // Every node of more than max_vertices / 2 triangles gets its hull (qhull's, convex_hull.h;
  // each built from its children's), kept when it has at most max_vertices vertices: GJK
  // scans them linearly, which pays only while they are few. A smaller node's volume is
  // nearly as tight as its hull, and GJK on it costs about what splitting it does.
  NodeHulls(const RssBvh& bvh, int max_vertices);

  bool has_hull(std::int32_t i) const { return (kept_[static_cast<std::size_t>(i) / 64] >> (i % 64)) & 1u; }
  // Node i's hull (has_hull(i)): its vertices, picked from the hierarchy's (model coordinates).
  ConvexVertices hull(std::int32_t i) const;

  // Bytes of the kept hulls (vertex indices) and their lookup.
  std::size_t memory_bytes() const;

 private:
  struct Entry {  // a kept hull
    std::int32_t node;
    std::int32_t first;  // into vertices_
    std::int32_t count;
  };

  const RssBvh& bvh_;
  std::vector<Entry> entries_;          // in increasing node order
  std::vector<std::int32_t> vertices_;  // hull vertices, indices into the hierarchy's
  std::vector<std::uint64_t> kept_;     // a bit a node: has_hull
};

}  // namespace ccd
