#include "fast/manifold_check.h"

#include <algorithm>
#include <numeric>

#include "ccd/method.h"

namespace fast {
namespace {

struct EdgeUse {
  std::uint64_t key;  // (low vertex, high vertex)
  std::int32_t slot;  // 3 * face + local edge
};

std::vector<EdgeUse> edge_uses(const WeldedMesh& mesh) {
  std::vector<EdgeUse> uses;
  uses.reserve(3 * mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t p = static_cast<std::uint32_t>(mesh.triangles[f][i]);
      const std::uint32_t q = static_cast<std::uint32_t>(mesh.triangles[f][(i + 1) % 3]);
      if (p == q) continue;  // an edge collapsed by welding is no edge
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(p, q)) << 32) | std::max(p, q);
      uses.push_back({key, static_cast<std::int32_t>(3 * f + i)});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) { return x.key < y.key; });
  return uses;
}

// Calls f(first, last) for each run of uses of one edge.
template <class F>
void for_each_edge(const std::vector<EdgeUse>& uses, F f) {
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    f(i, j);
    i = j;
  }
}

}  // namespace

std::string ManifoldReport::describe() const {
  return std::to_string(boundary_edges) + " boundary edges and " + std::to_string(non_manifold_edges) +
         " non-manifold edges of " + std::to_string(edges) + " (after welding vertices by exact position)";
}

WeldedMesh weld(const ccd::Mesh& mesh) {
  std::vector<std::int32_t> order(mesh.vertices.size());
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](std::int32_t a, std::int32_t b) {
    const ccd::Vec3& p = mesh.vertices[a];
    const ccd::Vec3& q = mesh.vertices[b];
    return p.x() != q.x() ? p.x() < q.x() : p.y() != q.y() ? p.y() < q.y() : p.z() < q.z();
  };
  std::sort(order.begin(), order.end(), less);
  WeldedMesh w;
  std::vector<std::int32_t> new_index(mesh.vertices.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || less(order[k - 1], order[k])) w.vertices.push_back(mesh.vertices[order[k]]);
    new_index[order[k]] = static_cast<std::int32_t>(w.vertices.size() - 1);
  }
  w.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) w.triangles.push_back({new_index[t[0]], new_index[t[1]], new_index[t[2]]});

  w.neighbours.assign(3 * w.triangles.size(), -1);
  const std::vector<EdgeUse> uses = edge_uses(w);
  for_each_edge(uses, [&](std::size_t i, std::size_t j) {
    if (j - i != 2) return;
    w.neighbours[uses[i].slot] = uses[i + 1].slot / 3;
    w.neighbours[uses[i + 1].slot] = uses[i].slot / 3;
  });
  return w;
}

ManifoldReport check_manifold(const WeldedMesh& mesh) {
  ManifoldReport r;
  const std::vector<EdgeUse> uses = edge_uses(mesh);
  for_each_edge(uses, [&](std::size_t i, std::size_t j) {
    ++r.edges;
    if (j - i == 1) ++r.boundary_edges;
    if (j - i >= 3) ++r.non_manifold_edges;
  });
  return r;
}

void require_closed_manifold(const ccd::Mesh& mesh, const ManifoldReport& report) {
  if (!report.closed_manifold())
    throw ccd::NotApplicable("FAST needs a closed 2-manifold; " + mesh.name + " has " + report.describe());
}

}  // namespace fast
