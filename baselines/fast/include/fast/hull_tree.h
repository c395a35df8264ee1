// The convex hull tree of FAST (Zhang, Lee and Kim 2006): leaves are the hulls of the
// convex patches, built bottom-up by merging neighbouring nodes pairwise, each internal
// node the hull of its children's hulls.
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "fast/convex_decomposition.h"
#include "ccd/convex_support.h"

namespace fast {

// Hulls with at least this many vertices keep their vertex adjacency, and GJK's support
// function climbs it; smaller ones are scanned, which costs less than following links.
constexpr std::int32_t kHillClimbingMinVertices = 32;

struct HullNode {
  std::int32_t first_vertex;  // the hull's vertices: hull_vertex(first_vertex ..)
  std::int32_t vertex_count;
  std::int32_t first_child;   // -1 for a leaf; else the children are first_child, first_child + 1
  std::int32_t first_slot;    // leaf: its patch's triangles are slots first_slot ..
  std::int32_t slot_count;
  float size;                 // bounding-box diagonal, to choose which node of a pair to split
  double radius_bound;        // max |x| over the hull from the model origin (thesis eq. 3.4)

  bool is_leaf() const { return first_child < 0; }
};

class HullTree {
 public:
  HullTree() = default;
  HullTree(const WeldedMesh& mesh, const ConvexDecomposition& decomposition);

  const HullNode& node(std::int32_t i) const { return nodes_[static_cast<std::size_t>(i)]; }
  std::size_t node_count() const { return nodes_.size(); }
  std::size_t leaf_count() const { return (nodes_.size() + 1) / 2; }
  const ccd::Vec3* hull_vertices(const HullNode& n) const { return hull_vertices_.data() + n.first_vertex; }
  // The node's hull for GJK, with its adjacency when it has one.
  ccd::ConvexVertices convex_vertices(const HullNode& n) const {
    const bool climbs = adjacency_start_[n.first_vertex + n.vertex_count] > adjacency_start_[n.first_vertex];
    return {hull_vertices(n), n.vertex_count, climbs ? adjacency_start_.data() + n.first_vertex : nullptr,
            climbs ? adjacency_.data() : nullptr};
  }
  std::size_t hull_vertex_count() const { return hull_vertices_.size(); }
  // Triangle slot -> its vertices (model coordinates) and its index in the mesh's list.
  const std::array<std::int32_t, 3>& slot_triangle(std::int32_t slot) const { return slot_triangles_[slot]; }
  std::int32_t slot_triangle_id(std::int32_t slot) const { return slot_ids_[slot]; }
  const ccd::Vec3& vertex(std::int32_t i) const { return vertices_[static_cast<std::size_t>(i)]; }
  int depth() const { return depth_; }

  // Bytes of nodes, hull vertices and their adjacency, mesh vertices and triangle slots.
  std::size_t memory_bytes() const;

  void save(std::ostream& out) const;
  // Throws std::runtime_error for a truncated or inconsistent stream.
  static HullTree load(std::istream& in);

 private:
  std::vector<HullNode> nodes_;  // root first; siblings adjacent
  std::vector<ccd::Vec3> hull_vertices_;
  // Hull vertex i's neighbours: adjacency_[adjacency_start_[i] .. adjacency_start_[i + 1]),
  // indices within its node; empty ranges for nodes that do not climb.
  std::vector<std::int32_t> adjacency_start_;
  std::vector<std::int32_t> adjacency_;
  std::vector<ccd::Vec3> vertices_;
  std::vector<std::array<std::int32_t, 3>> slot_triangles_;
  std::vector<std::int32_t> slot_ids_;
  int depth_ = 0;
};

}  // namespace fast
