// A bounding-volume hierarchy of rectangle swept spheres over one mesh (as PQP).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "ccd/mesh.h"
#include "ccd/rss.h"

namespace ccd {

struct BvhOptions {
  int max_leaf_triangles = 2;  // a node with at most this many triangles is a leaf (1 to RssNode::kMaxCount)
  // How a node's triangles are shared between its two children.
  enum class Split {
    longest_axis,    // at the mean of their centroids along its longest axis (PQP's rule)
    area_heuristic,  // the cheapest of six candidates (bvh_build.cpp)
  };
  Split split = Split::longest_axis;
};

// One node, stored in single precision (44 bytes) to keep the hierarchy compact. The
// radius is fitted after rounding, against the volume rss() rebuilds, so the volume the
// queries use holds the node's triangles exactly.
struct RssNode {
  // x, y, z of the unit quaternion, w >= 0 recovered, whose matrix has columns e0, e1, normal.
  float orientation[3];
  float center[3];  // centre of the rectangle
  float length[2];
  float radius;
  float radius_bound;  // max |x| over the node's vertices, x from the model origin (thesis eq. 3.4)

  // Internal: the first child (the second is first() + 1); leaf: the first triangle slot.
  std::int32_t first() const { return static_cast<std::int32_t>(packed_ & kFirstMask); }
  // 0 for an internal node; for a leaf, its number of triangles.
  std::int32_t count() const { return static_cast<std::int32_t>((packed_ >> kFirstBits) & kCountMask); }
  bool is_leaf() const { return count() > 0; }
  // Throws std::length_error beyond kMaxFirst or kMaxCount.
  void set_children(std::int32_t first, std::int32_t count);
  // The node's vertices lie in a shell about the model origin thinner than kThinShell times
  // its bounding-sphere radius (radius_bound minus their least |x|): the ball of radius
  // radius_bound about the origin follows the node's surface, as it does a round model's
  // patches, so cutting the volume by it is worth trying (node_pair_bound.h, origin line).
  bool hugs_origin_ball() const { return (packed_ & kHugsBit) != 0; }
  void set_hugs_origin_ball(bool hugs) { packed_ = (packed_ & ~kHugsBit) | (hugs ? kHugsBit : 0u); }

  Rss rss() const;
  // rss().axes alone: columns e0, e1, normal. Inline: the queries rebuild the axes of
  // every node they test, and a call returned them through memory.
  Mat3 axes() const;
  // `center` in double precision, as the queries compute with it.
  Vec3 center_point() const { return Vec3(center[0], center[1], center[2]); }
  // A sphere about `center` that holds the whole volume: a cheap first test.
  double sphere_radius() const {
    return 0.5 * std::sqrt(double(length[0]) * length[0] + double(length[1]) * length[1]) + radius;
  }
  // The node's size across: the bounding-sphere radius of a square on the rectangle's shorter
  // side, as sphere_radius() for a square node and far below it for a long thin one.
  double breadth_radius() const { return 0.70710678118654752 * double(std::min(length[0], length[1])) + radius; }

  static constexpr int kFirstBits = 25;
  static constexpr std::int32_t kMaxFirst = (std::int32_t{1} << kFirstBits) - 1;  // ~16M triangles a model
  static constexpr std::int32_t kMaxCount = 63;
  static constexpr double kThinShell = 0.25;

 private:
  static constexpr std::uint32_t kFirstMask = (std::uint32_t{1} << kFirstBits) - 1;
  static constexpr std::uint32_t kCountMask = 63;
  static constexpr std::uint32_t kHugsBit = std::uint32_t{1} << 31;
  std::uint32_t packed_ = 0;  // first (low 25 bits), count (6 bits), hugs_origin_ball (the top bit)
};

// The rotation of the stored quaternion q = (w, x, y, z), w = sqrt(1 - x^2 - y^2 - z^2).
// Then |q| = 1 up to the rounding of w, so the matrix is that of q itself, no division;
// only when rounding leaves x^2 + y^2 + z^2 above 1 (w = 0) is it that of q / |q|. Either
// way a rotation up to rounding, and the one the stored radius was measured against.
inline Mat3 RssNode::axes() const {
  const double x = orientation[0], y = orientation[1], z = orientation[2];
  const double xyz = x * x + y * y + z * z;
  const double w = xyz < 1.0 ? std::sqrt(1.0 - xyz) : 0.0;
  const double s = xyz < 1.0 ? 2.0 : 2.0 / xyz;
  const double xs = x * s, ys = y * s, zs = z * s;
  const double wx = w * xs, wy = w * ys, wz = w * zs, xx = x * xs, xy = x * ys, xz = x * zs;
  const double yy = y * ys, yz = y * zs, zz = z * zs;
  Mat3 m;
  m << 1.0 - (yy + zz), xy - wz, xz + wy,
       xy + wz, 1.0 - (xx + zz), yz - wx,
       xz - wy, yz + wx, 1.0 - (xx + yy);
  return m;
}

class RssBvh {
 public:
  RssBvh(const Mesh& mesh, const BvhOptions& options = {});

  const std::vector<RssNode>& nodes() const { return nodes_; }
  const RssNode& node(std::int32_t i) const { return nodes_[static_cast<std::size_t>(i)]; }
  // Triangle slot -> vertices (indices into the hierarchy's own, vertex()), in leaf order.
  std::array<std::int32_t, 3> slot_triangle(std::int32_t slot) const {
    const std::size_t i = 3 * static_cast<std::size_t>(slot);
    if (narrow_) return {narrow_slots_[i], narrow_slots_[i + 1], narrow_slots_[i + 2]};
    return {wide_slots_[i], wide_slots_[i + 1], wide_slots_[i + 2]};
  }
  // The triangle slots of node i's subtree, [first, second): the build gives every node a
  // contiguous range of the leaf order, from its leftmost leaf's first slot to its rightmost
  // leaf's last.
  std::pair<std::int32_t, std::int32_t> slot_range(std::int32_t i) const {
    const RssNode* first = &node(i);
    while (!first->is_leaf()) first = &node(first->first());
    const RssNode* last = &node(i);
    while (!last->is_leaf()) last = &node(last->first() + 1);
    return {first->first(), last->first() + last->count()};
  }
  // Appends the vertex indices of the slots in `range` ([first, second)), three a slot,
  // repeats and all: the corners whose hull holds those triangles.
  void append_corners(std::pair<std::int32_t, std::int32_t> range, std::vector<std::int32_t>& out) const {
    for (std::int32_t s = range.first; s < range.second; ++s)
      for (const std::int32_t v : slot_triangle(s)) out.push_back(v);
  }
  // Triangle slot -> index in the mesh's triangle list.
  std::int32_t slot_triangle_id(std::int32_t slot) const { return slot_ids_[slot]; }
  // The distinct positions of the vertices the triangles use, in the mesh's order (a soup
  // that repeats a shared corner for each triangle holds it once).
  const Vec3& vertex(std::int32_t i) const { return vertices_[static_cast<std::size_t>(i)]; }
  const Vec3* vertex_data() const { return vertices_.data(); }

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
  // The slots' vertex indices, three a slot: in 16 bits where the vertices number at most
  // kNarrowVertices (6 bytes a triangle instead of 12), else in 32.
  static constexpr std::size_t kNarrowVertices = 65536;
  bool narrow_ = false;
  std::vector<std::uint16_t> narrow_slots_;
  std::vector<std::int32_t> wide_slots_;
  std::vector<std::int32_t> slot_ids_;
  int depth_ = 0;
  Vec3 sphere_center_ = Vec3::Zero();
  double sphere_radius_ = 0.0;
};

}  // namespace ccd
