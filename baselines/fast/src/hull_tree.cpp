#include "fast/hull_tree.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "ccd/convex_hull.h"

namespace fast {
namespace {

using ccd::Vec3;

struct BuildNode {
  std::vector<std::int32_t> hull;  // mesh vertex indices
  std::vector<std::vector<std::int32_t>> neighbours;  // per hull vertex, indices into hull; empty when flat
  std::int32_t child[2] = {-1, -1};
  std::int32_t patch = -1;
  Vec3 lo, hi;
};

using Edge = std::pair<std::int32_t, std::int32_t>;

BuildNode hull_node(const WeldedMesh& mesh, std::vector<std::int32_t> ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<Vec3> points(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) points[i] = mesh.vertices[ids[i]];
  BuildNode n;
  const ccd::ConvexHull hull = ccd::convex_hull(points);
  for (std::int32_t k : hull.vertices) n.hull.push_back(ids[k]);
  if (hull.full_dimensional) {
    // The edges of the triangulated boundary, as indices into the (sorted) vertex list.
    auto local = [&](std::int32_t k) {
      return static_cast<std::int32_t>(std::lower_bound(hull.vertices.begin(), hull.vertices.end(), k) -
                                       hull.vertices.begin());
    };
    n.neighbours.resize(n.hull.size());
    for (const auto& f : hull.facets)
      for (int e = 0; e < 3; ++e) {
        const std::int32_t a = local(f[e]), b = local(f[(e + 1) % 3]);
        n.neighbours[a].push_back(b);
        n.neighbours[b].push_back(a);
      }
    for (auto& list : n.neighbours) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }
  n.lo = n.hi = points.front();
  for (const Vec3& p : points) {
    n.lo = n.lo.cwiseMin(p);
    n.hi = n.hi.cwiseMax(p);
  }
  return n;
}

void sort_unique(std::vector<Edge>& edges) {
  for (Edge& e : edges)
    if (e.first > e.second) std::swap(e.first, e.second);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
}

// Bottom-up: each level merges pairs of neighbouring nodes, the most compact merged
// boxes first; a node left without a free neighbour waits for the next level. Only when a
// level merges nothing (separate components) are nodes paired by position.
std::vector<BuildNode> build_nodes(const WeldedMesh& mesh, const ConvexDecomposition& d) {
  std::vector<BuildNode> nodes;
  for (std::size_t p = 0; p < d.patch_count(); ++p) {
    std::vector<std::int32_t> ids;
    for (std::int32_t k = d.patch_start[p]; k < d.patch_start[p + 1]; ++k)
      for (std::int32_t v : mesh.triangles[d.patch_triangles[k]]) ids.push_back(v);
    nodes.push_back(hull_node(mesh, std::move(ids)));
    nodes.back().patch = static_cast<std::int32_t>(p);
  }
  std::vector<Edge> edges;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int i = 0; i < 3; ++i) {
      const std::int32_t g = mesh.neighbours[3 * f + i];
      if (g >= 0 && d.patch_of_triangle[f] != d.patch_of_triangle[g])
        edges.emplace_back(d.patch_of_triangle[f], d.patch_of_triangle[g]);
    }
  sort_unique(edges);

  std::vector<std::int32_t> level(nodes.size());
  for (std::size_t i = 0; i < level.size(); ++i) level[i] = static_cast<std::int32_t>(i);
  std::vector<std::int32_t> parent;
  auto merge = [&](std::int32_t a, std::int32_t b) {
    std::vector<std::int32_t> ids = nodes[a].hull;
    ids.insert(ids.end(), nodes[b].hull.begin(), nodes[b].hull.end());
    BuildNode n = hull_node(mesh, std::move(ids));
    n.child[0] = a;
    n.child[1] = b;
    nodes.push_back(std::move(n));
    parent.resize(nodes.size(), -1);
    parent[a] = parent[b] = static_cast<std::int32_t>(nodes.size() - 1);
  };
  while (level.size() > 1) {
    parent.assign(nodes.size(), -1);
    auto cost = [&](const Edge& e) {
      return (nodes[e.first].hi.cwiseMax(nodes[e.second].hi) - nodes[e.first].lo.cwiseMin(nodes[e.second].lo)).norm();
    };
    std::vector<std::pair<double, Edge>> ranked;
    for (const Edge& e : edges) ranked.emplace_back(cost(e), e);
    std::sort(ranked.begin(), ranked.end());
    bool merged = false;
    for (const auto& [c, e] : ranked) {
      if (parent[e.first] >= 0 || parent[e.second] >= 0) continue;
      merge(e.first, e.second);
      merged = true;
    }
    if (!merged) {
      Vec3 lo = nodes[level[0]].lo, hi = nodes[level[0]].hi;
      for (std::int32_t i : level) {
        lo = lo.cwiseMin(nodes[i].lo);
        hi = hi.cwiseMax(nodes[i].hi);
      }
      int axis;
      (hi - lo).maxCoeff(&axis);
      std::sort(level.begin(), level.end(), [&](std::int32_t a, std::int32_t b) {
        return nodes[a].lo[axis] + nodes[a].hi[axis] < nodes[b].lo[axis] + nodes[b].hi[axis];
      });
      for (std::size_t k = 0; k + 1 < level.size(); k += 2) merge(level[k], level[k + 1]);
    }
    std::vector<std::int32_t> next;
    std::vector<char> listed(nodes.size(), 0);
    for (std::int32_t i : level) {
      if (parent[i] < 0) parent[i] = i;  // carried up unmerged
      if (!listed[parent[i]]) next.push_back(parent[i]);
      listed[parent[i]] = 1;
    }
    for (Edge& e : edges) e = {parent[e.first], parent[e.second]};
    edges.erase(std::remove_if(edges.begin(), edges.end(), [](const Edge& e) { return e.first == e.second; }),
                edges.end());
    sort_unique(edges);
    level.swap(next);
  }
  return nodes;
}

template <class T>
void write_vector(std::ostream& out, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}

template <class T>
void read_vector(std::istream& in, std::vector<T>& v) {
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || n > (std::uint64_t{1} << 34) / sizeof(T)) throw std::runtime_error("hull tree: bad size");
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!in) throw std::runtime_error("hull tree: truncated");
}

}  // namespace

HullTree::HullTree(const WeldedMesh& mesh, const ConvexDecomposition& decomposition)
    : adjacency_start_{0}, vertices_(mesh.vertices) {
  const std::vector<BuildNode> built = build_nodes(mesh, decomposition);
  // Breadth-first from the root so that siblings sit side by side.
  std::vector<std::int32_t> order{static_cast<std::int32_t>(built.size() - 1)};
  std::vector<int> depth{0};
  nodes_.resize(built.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const BuildNode& b = built[order[k]];
    HullNode& n = nodes_[k];
    n.first_vertex = static_cast<std::int32_t>(hull_vertices_.size());
    n.vertex_count = static_cast<std::int32_t>(b.hull.size());
    n.radius_bound = 0.0;
    const bool climbs = n.vertex_count >= kHillClimbingMinVertices && !b.neighbours.empty();
    for (std::size_t i = 0; i < b.hull.size(); ++i) {
      hull_vertices_.push_back(mesh.vertices[b.hull[i]]);
      n.radius_bound = std::max(n.radius_bound, mesh.vertices[b.hull[i]].norm());
      if (climbs) adjacency_.insert(adjacency_.end(), b.neighbours[i].begin(), b.neighbours[i].end());
      adjacency_start_.push_back(static_cast<std::int32_t>(adjacency_.size()));
    }
    n.size = static_cast<float>((b.hi - b.lo).norm());
    n.first_child = -1;
    n.first_slot = n.slot_count = 0;
    depth_ = std::max(depth_, depth[k]);
    if (b.patch >= 0) {
      n.first_slot = static_cast<std::int32_t>(slot_ids_.size());
      for (std::int32_t s = decomposition.patch_start[b.patch]; s < decomposition.patch_start[b.patch + 1]; ++s) {
        const std::int32_t f = decomposition.patch_triangles[s];
        slot_ids_.push_back(f);
        slot_triangles_.push_back(mesh.triangles[f]);
      }
      n.slot_count = static_cast<std::int32_t>(slot_ids_.size()) - n.first_slot;
    } else {
      n.first_child = static_cast<std::int32_t>(order.size());
      for (std::int32_t c : b.child) {
        order.push_back(c);
        depth.push_back(depth[k] + 1);
      }
    }
  }
  // The same bytes as a tree read from the cache.
  hull_vertices_.shrink_to_fit();
  adjacency_start_.shrink_to_fit();
  adjacency_.shrink_to_fit();
  slot_triangles_.shrink_to_fit();
  slot_ids_.shrink_to_fit();
}

std::size_t HullTree::memory_bytes() const {
  return nodes_.capacity() * sizeof(HullNode) + hull_vertices_.capacity() * sizeof(Vec3) +
         (adjacency_start_.capacity() + adjacency_.capacity()) * sizeof(std::int32_t) +
         vertices_.capacity() * sizeof(Vec3) + slot_triangles_.capacity() * sizeof(slot_triangles_[0]) +
         slot_ids_.capacity() * sizeof(std::int32_t);
}

void HullTree::save(std::ostream& out) const {
  write_vector(out, nodes_);
  write_vector(out, hull_vertices_);
  write_vector(out, adjacency_start_);
  write_vector(out, adjacency_);
  write_vector(out, vertices_);
  write_vector(out, slot_triangles_);
  write_vector(out, slot_ids_);
  const std::int32_t depth = depth_;
  out.write(reinterpret_cast<const char*>(&depth), sizeof depth);
}

HullTree HullTree::load(std::istream& in) {
  HullTree t;
  read_vector(in, t.nodes_);
  read_vector(in, t.hull_vertices_);
  read_vector(in, t.adjacency_start_);
  read_vector(in, t.adjacency_);
  read_vector(in, t.vertices_);
  read_vector(in, t.slot_triangles_);
  read_vector(in, t.slot_ids_);
  std::int32_t depth = 0;
  in.read(reinterpret_cast<char*>(&depth), sizeof depth);
  if (!in || t.nodes_.empty()) throw std::runtime_error("hull tree: truncated");
  if (t.adjacency_start_.size() != t.hull_vertices_.size() + 1 || t.adjacency_start_.front() != 0 ||
      static_cast<std::size_t>(t.adjacency_start_.back()) != t.adjacency_.size())
    throw std::runtime_error("hull tree: inconsistent adjacency");
  for (const HullNode& n : t.nodes_) {
    const bool ok = n.first_vertex >= 0 && n.vertex_count > 0 &&
                    static_cast<std::size_t>(n.first_vertex) + n.vertex_count <= t.hull_vertices_.size() &&
                    (n.is_leaf() ? n.first_slot >= 0 && n.slot_count > 0 &&
                                       static_cast<std::size_t>(n.first_slot) + n.slot_count <= t.slot_ids_.size()
                                 : static_cast<std::size_t>(n.first_child) + 1 < t.nodes_.size());
    if (!ok) throw std::runtime_error("hull tree: inconsistent node");
    for (std::int32_t i = n.first_vertex; i < n.first_vertex + n.vertex_count; ++i) {
      if (t.adjacency_start_[i] > t.adjacency_start_[i + 1]) throw std::runtime_error("hull tree: inconsistent adjacency");
      for (std::int32_t k = t.adjacency_start_[i]; k < t.adjacency_start_[i + 1]; ++k)
        if (t.adjacency_[k] < 0 || t.adjacency_[k] >= n.vertex_count) throw std::runtime_error("hull tree: bad adjacency");
    }
  }
  for (const auto& tri : t.slot_triangles_)
    for (std::int32_t v : tri)
      if (v < 0 || static_cast<std::size_t>(v) >= t.vertices_.size()) throw std::runtime_error("hull tree: bad vertex");
  t.depth_ = depth;
  return t;
}

}  // namespace fast
