// A bounding-volume hierarchy of rectangle swept spheres over one mesh (as PQP).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ccd/mesh.h"
#include "ccd/rss.h"

namespace ccd {

struct BvhOptions {
  int max_leaf_triangles = 2;  // a node with at most this many triangles is a leaf
};

// One node, stored in single precision (52 bytes) to keep the hierarchy compact. The
// radius is fitted after rounding, against the volume rss() rebuilds, so the volume the
// queries use holds the node's triangles exactly.
struct RssNode {
  float orientation[4];  // unit quaternion (w, x, y, z) whose matrix has columns e0, e1, normal
  float center[3];       // centre of the rectangle
  float length[2];
  float radius;
  float radius_bound;  // max |x| over the node's vertices, x from the model origin (thesis eq. 3.4)
  std::int32_t first;  // internal: first child (the second is first + 1); leaf: first triangle slot
  std::int32_t count;  // 0 for an internal node; for a leaf, its number of triangles

  bool is_leaf() const { return count > 0; }
  Rss rss() const;
  // rss().axes alone: columns e0, e1, normal.
  Mat3 axes() const;
  // A sphere about `center` that holds the whole volume: a cheap first test.
  double sphere_radius() const {
    return 0.5 * std::sqrt(double(length[0]) * length[0] + double(length[1]) * length[1]) + radius;
  }
};

class RssBvh {
 public:
  RssBvh(const Mesh& mesh, const BvhOptions& options = {});

  const std::vector<RssNode>& nodes() const { return nodes_; }
  const RssNode& node(std::int32_t i) const { return nodes_[static_cast<std::size_t>(i)]; }
  // Triangle slot -> vertices, in leaf order.
  const std::array<std::int32_t, 3>& slot_triangle(std::int32_t slot) const { return slot_triangles_[slot]; }
  // Triangle slot -> index in the mesh's triangle list.
  std::int32_t slot_triangle_id(std::int32_t slot) const { return slot_ids_[slot]; }
  const Vec3& vertex(std::int32_t i) const { return vertices_[static_cast<std::size_t>(i)]; }

  // Depth h of the tree (the root is at depth 0).
  int depth() const { return depth_; }
  // The sphere about the model origin that holds the model: rotation leaves it unchanged.
  double origin_sphere_radius() const { return nodes_[0].radius_bound; }
  // A tight bounding sphere (not necessarily about the origin).
  const Vec3& sphere_center() const { return sphere_center_; }
  double sphere_radius() const { return sphere_radius_; }

  // Bytes of nodes, vertices and triangle slots.
  std::size_t memory_bytes() const;

 private:
  std::vector<RssNode> nodes_;
  std::vector<Vec3> vertices_;
  std::vector<std::array<std::int32_t, 3>> slot_triangles_;
  std::vector<std::int32_t> slot_ids_;
  int depth_ = 0;
  Vec3 sphere_center_ = Vec3::Zero();
  double sphere_radius_ = 0.0;
};

}  // namespace ccd
