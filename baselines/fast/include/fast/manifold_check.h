// Welding and the closed 2-manifold test: FAST's convex surface decomposition (Ehmann and
// Lin 2001) is defined on closed 2-manifolds only, so the baseline refuses anything else.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ccd/mesh.h"

namespace fast {

// The mesh with vertices merged by exact position (STL and patch soups store none shared).
struct WeldedMesh {
  std::vector<ccd::Vec3> vertices;
  std::vector<std::array<std::int32_t, 3>> triangles;  // same order as the input's triangles
  // neighbours[3 f + i]: the face across edge (v_i, v_i+1) of face f, -1 unless that edge
  // has exactly two faces.
  std::vector<std::int32_t> neighbours;
};

struct ManifoldReport {
  std::size_t edges = 0;
  std::size_t boundary_edges = 0;      // one face
  std::size_t non_manifold_edges = 0;  // three or more faces
  bool closed_manifold() const { return boundary_edges == 0 && non_manifold_edges == 0; }
  std::string describe() const;
};

WeldedMesh weld(const ccd::Mesh& mesh);
ManifoldReport check_manifold(const WeldedMesh& mesh);

// Throws ccd::NotApplicable naming the mesh and its edge counts unless it is a closed
// 2-manifold.
void require_closed_manifold(const ccd::Mesh& mesh, const ManifoldReport& report);

}  // namespace fast
