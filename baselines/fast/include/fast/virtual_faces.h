// Ehmann and Lin's virtual-face test (2001, sec. 3): the faces of a patch's convex hull
// must not cross the model's surface. Tested exactly, triangle against triangle, over the
// suite's RSS hierarchy of the mesh.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "ccd/bvh.h"
#include "fast/manifold_check.h"

namespace fast {

using VertexTriple = std::array<std::int32_t, 3>;

// The boundary triangles of the convex hull of the given mesh vertices, as mesh vertex
// ids: qhull's triangulated facets, or for a flat set a fan over its planar hull (empty
// for collinear points).
std::vector<VertexTriple> hull_faces(const WeldedMesh& mesh, const std::vector<std::int32_t>& vertices);

// Whether mesh triangle `triangle` meets `face` (mesh vertex ids) anywhere but in the
// vertices they share: closer than `tolerance` when they share none, in a segment out of
// a shared vertex into the face's interior. Touching the face counts as crossing it; a
// triangle in the face's plane (within `tolerance`) lies on the hull's boundary.
bool triangles_cross(const WeldedMesh& mesh, const VertexTriple& face, std::int32_t triangle, double tolerance);

class SurfaceCrossing {
 public:
  SurfaceCrossing(const WeldedMesh& mesh, double tolerance);

  // Whether `face` crosses a triangle of the mesh other than those of patch `patch`
  // (patch_of_triangle) and `candidate`.
  bool crosses(const VertexTriple& face, const std::vector<std::int32_t>& patch_of_triangle, std::int32_t patch,
               std::int32_t candidate) const;

 private:
  const WeldedMesh& mesh_;
  ccd::RssBvh bvh_;
  double tolerance_;
  mutable std::vector<std::int32_t> stack_;
};

}  // namespace fast
