// Ehmann and Lin's virtual-face test: the pairwise crossing test on hand-made triangles,
// and on small meshes, by brute force over every triangle, that no patch's hull face
// crosses the surface outside its patch, while convexity alone lets some do.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ccd/triangle_distance.h"
#include "fast/convex_decomposition.h"
#include "fast/virtual_faces.h"
#include "test_support.h"

namespace {

using ccd::Vec3;

// A welded "mesh" of loose triangles, for the pairwise test (no neighbours needed).
fast::WeldedMesh loose(const std::vector<Vec3>& vertices, const std::vector<fast::VertexTriple>& triangles) {
  fast::WeldedMesh m;
  m.vertices = vertices;
  m.triangles = triangles;
  return m;
}

TEST(TrianglesCross, SharedVertexEdgeAndNone) {
  // Face 0 = (0, 1, 2) in the plane z = 0.
  const std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0},
                               {0.2, 0.2, -1}, {0.2, 0.2, 1},    // 3, 4: a segment through the face
                               {-1, -1, 1}, {-1, -2, 1},         // 5, 6: away from the face
                               {0.5, 0.5, 0.5}, {2, 2, 2},      // 7, 8
                               {0.3, 0.3, 0},                    // 9: in the face's plane, inside it
                               {2, -0.5, 1}, {2, 0.5, -1}};      // 10, 11: a triangle through edge (0, 1)
  const fast::WeldedMesh m = loose(v, {{0, 1, 2}, {0, 3, 4}, {0, 5, 6}, {1, 2, 7}, {1, 2, 9}, {3, 4, 8}, {5, 6, 8}, {9, 4, 8}, {0, 10, 11}});
  const fast::VertexTriple face{0, 1, 2};
  const double tol = 1e-12;
  EXPECT_FALSE(fast::triangles_cross(m, face, 0, tol));  // the same triangle
  EXPECT_TRUE(fast::triangles_cross(m, face, 1, tol));   // shares vertex 0 and passes through the face
  EXPECT_FALSE(fast::triangles_cross(m, face, 2, tol));  // shares vertex 0 only
  EXPECT_FALSE(fast::triangles_cross(m, face, 3, tol));  // shares edge (1, 2), bent away
  EXPECT_FALSE(fast::triangles_cross(m, face, 4, tol));  // shares edge (1, 2), in the face's plane
  EXPECT_TRUE(fast::triangles_cross(m, face, 5, tol));   // no shared vertex, pierces the face
  EXPECT_FALSE(fast::triangles_cross(m, face, 6, tol));  // no shared vertex, apart
  EXPECT_TRUE(fast::triangles_cross(m, face, 7, tol));   // no shared vertex, touches the face at vertex 9
  EXPECT_FALSE(fast::triangles_cross(m, face, 8, tol));  // shares vertex 0, meets the face's edge only
}

// Whether hull face `face` meets triangle t beyond their shared vertices, independently of
// triangles_cross: the face shrunk towards its centroid keeps away from t exactly when
// the two meet in their shared vertices only (small enough a shrink for these meshes).
// A triangle in the face's plane lies on the hull's boundary and is not counted.
bool meets_brute_force(const fast::WeldedMesh& m, const fast::VertexTriple& face, std::int32_t t) {
  ccd::Triangle a{{m.vertices[face[0]], m.vertices[face[1]], m.vertices[face[2]]}};
  const Vec3 c = (a.v[0] + a.v[1] + a.v[2]) / 3.0;
  const Vec3 n = (a.v[1] - a.v[0]).cross(a.v[2] - a.v[0]).normalized();
  bool in_plane = true;
  for (std::int32_t v : m.triangles[t]) in_plane &= std::abs(n.dot(m.vertices[v] - a.v[0])) <= 1e-9;
  if (in_plane) return false;
  for (Vec3& p : a.v) p = c + (1.0 - 1e-6) * (p - c);
  const ccd::Triangle b{{m.vertices[m.triangles[t][0]], m.vertices[m.triangles[t][1]], m.vertices[m.triangles[t][2]]}};
  return ccd::triangle_distance(a, b).distance <= 1e-12;
}

// Patches with a hull face that meets a triangle outside the patch (brute force).
int crossing_patches(const fast::WeldedMesh& m, const fast::ConvexDecomposition& d) {
  int crossing = 0;
  for (std::size_t p = 0; p < d.patch_count(); ++p) {
    std::vector<std::int32_t> ids;
    for (std::int32_t k = d.patch_start[p]; k < d.patch_start[p + 1]; ++k)
      for (std::int32_t v : m.triangles[d.patch_triangles[k]])
        if (std::find(ids.begin(), ids.end(), v) == ids.end()) ids.push_back(v);
    bool crosses = false;
    for (const fast::VertexTriple& face : fast::hull_faces(m, ids))
      for (std::size_t t = 0; !crosses && t < m.triangles.size(); ++t)
        crosses = d.patch_of_triangle[t] != static_cast<std::int32_t>(p) &&
                  meets_brute_force(m, face, static_cast<std::int32_t>(t));
    crossing += crosses;
  }
  return crossing;
}

TEST(VirtualFaces, NoPatchHullCrossesTheSurface) {
  for (const ccd::Mesh& mesh : {ccd_test::torus_mesh(1.0, 0.35, 24, 10), ccd_test::sphere_mesh(1.0, 12, 18, 0.15),
                                ccd_test::sphere_mesh(1.0, 10, 16)}) {
    const fast::WeldedMesh w = fast::weld(mesh);
    const fast::DecompositionOptions options = fast::default_decomposition_options(w);
    ASSERT_EQ(options.bound, fast::PatchBound::virtual_faces);
    EXPECT_EQ(crossing_patches(w, fast::decompose_convex(w, options)), 0) << mesh.name;
  }
}

TEST(VirtualFaces, ConvexityAloneLetsAHullCrossTheTorus) {
  // The convex outer half of the torus is one patch by convexity alone; its hull's top
  // face meets the inner half's ring at the same height. The test must see that.
  const fast::WeldedMesh w = fast::weld(ccd_test::torus_mesh(1.0, 0.35, 24, 10));
  fast::DecompositionOptions convex_only = fast::default_decomposition_options(w, fast::PatchBound::depth);
  convex_only.max_depth = INFINITY;
  EXPECT_GT(crossing_patches(w, fast::decompose_convex(w, convex_only)), 0);
  EXPECT_GT(fast::decompose_convex(w, fast::default_decomposition_options(w)).patch_count(),
            fast::decompose_convex(w, convex_only).patch_count());
}

TEST(VirtualFaces, ConvexSolidIsOnePatch) {
  const fast::WeldedMesh ball = fast::weld(ccd_test::icosphere_mesh(1.0, 3));
  EXPECT_EQ(fast::decompose_convex(ball, fast::default_decomposition_options(ball)).patch_count(), 1u);
}

TEST(PatchBound, NamesRoundTripAndBadNamesAreRefused) {
  for (fast::PatchBound b : {fast::PatchBound::virtual_faces, fast::PatchBound::depth})
    EXPECT_EQ(fast::patch_bound_from_name(fast::patch_bound_name(b)), b);
  EXPECT_THROW(fast::patch_bound_from_name("hull"), std::invalid_argument);
}

}  // namespace
