// The convex surface decomposition covers every triangle exactly once with connected
// convex patches, and the hull tree holds every patch.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fast/convex_decomposition.h"
#include "fast/hull_tree.h"
#include "test_support.h"

namespace {

using ccd::Vec3;

std::vector<ccd::Mesh> meshes() {
  return {ccd_test::sphere_mesh(1.0, 10, 16), ccd_test::sphere_mesh(1.0, 14, 24, 0.15),
          ccd_test::torus_mesh(1.0, 0.35, 24, 10), ccd_test::unwelded_mesh(ccd_test::torus_mesh(1.0, 0.5, 16, 8))};
}

// Number of the patch's faces reachable from its first over shared edges.
std::size_t reachable(const fast::WeldedMesh& w, const fast::ConvexDecomposition& d, std::size_t p) {
  std::vector<std::int32_t> seen{d.patch_triangles[d.patch_start[p]]};
  for (std::size_t k = 0; k < seen.size(); ++k)
    for (int i = 0; i < 3; ++i) {
      const std::int32_t g = w.neighbours[3 * seen[k] + i];
      if (g >= 0 && d.patch_of_triangle[g] == static_cast<std::int32_t>(p) &&
          std::find(seen.begin(), seen.end(), g) == seen.end())
        seen.push_back(g);
    }
  return seen.size();
}

TEST(ConvexDecomposition, CoversEveryTriangleOnceWithConnectedConvexPatches) {
  for (const ccd::Mesh& m : meshes()) {
    const fast::WeldedMesh w = fast::weld(m);
    const fast::DecompositionOptions options = fast::default_decomposition_options(w);
    const fast::ConvexDecomposition d = fast::decompose_convex(w, options);
    std::vector<int> uses(m.triangle_count(), 0);
    for (std::int32_t f : d.patch_triangles) ++uses[f];
    for (std::size_t f = 0; f < uses.size(); ++f) ASSERT_EQ(uses[f], 1) << m.name << " triangle " << f;
    for (std::size_t p = 0; p < d.patch_count(); ++p) {
      const std::int32_t* faces = d.patch_triangles.data() + d.patch_start[p];
      const std::size_t count = d.patch_start[p + 1] - d.patch_start[p];
      ASSERT_GT(count, 0u);
      for (std::size_t k = 0; k < count; ++k) ASSERT_EQ(d.patch_of_triangle[faces[k]], static_cast<std::int32_t>(p));
      EXPECT_TRUE(fast::patch_is_convex(w, faces, count, options)) << m.name << " patch " << p;
      EXPECT_EQ(reachable(w, d, p), count) << m.name << " patch " << p << " is not connected";
    }
  }
}

TEST(ConvexDecomposition, ConvexSurfaceIsOnePatchAndNonConvexOneIsNot) {
  const fast::WeldedMesh ball = fast::weld(ccd_test::sphere_mesh(1.0, 10, 16));
  fast::DecompositionOptions unbounded = fast::default_decomposition_options(ball);
  unbounded.max_depth = INFINITY;
  EXPECT_EQ(fast::decompose_convex(ball, unbounded).patch_count(), 1u);
  // The depth bound splits the ball into caps no deeper than it.
  const fast::DecompositionOptions shallow{unbounded.tolerance, fast::PatchBound::depth, 0.2};
  const fast::ConvexDecomposition caps = fast::decompose_convex(ball, shallow);
  EXPECT_GT(caps.patch_count(), 2u);
  for (std::size_t p = 0; p < caps.patch_count(); ++p)
    EXPECT_TRUE(fast::patch_is_convex(ball, caps.patch_triangles.data() + caps.patch_start[p],
                                      caps.patch_start[p + 1] - caps.patch_start[p], shallow));
  const fast::WeldedMesh ring = fast::weld(ccd_test::torus_mesh(1.0, 0.35, 24, 10));
  const fast::DecompositionOptions options = fast::default_decomposition_options(ring);
  EXPECT_GT(fast::decompose_convex(ring, options).patch_count(), 2u);
  // The whole torus is not convex, so the check must be able to say no.
  std::vector<std::int32_t> all(ring.triangles.size());
  for (std::size_t f = 0; f < all.size(); ++f) all[f] = static_cast<std::int32_t>(f);
  EXPECT_FALSE(fast::patch_is_convex(ring, all.data(), all.size(), unbounded));
}

// Every point of `points` lies in the hull of `hull` (checked along many directions).
void expect_inside(const Vec3* hull, std::int32_t hull_count, const std::vector<Vec3>& points, std::mt19937& rng) {
  std::normal_distribution<double> g;
  for (int k = 0; k < 64; ++k) {
    const Vec3 dir(g(rng), g(rng), g(rng));
    double hull_max = -INFINITY, points_max = -INFINITY;
    for (std::int32_t i = 0; i < hull_count; ++i) hull_max = std::max(hull_max, hull[i].dot(dir));
    for (const Vec3& p : points) points_max = std::max(points_max, p.dot(dir));
    ASSERT_LE(points_max, hull_max + 1e-12 * dir.norm());
  }
}

TEST(HullTree, LeavesHoldTheirPatchesAndParentsTheirChildren) {
  std::mt19937 rng(7);
  for (const ccd::Mesh& m : meshes()) {
    const fast::WeldedMesh w = fast::weld(m);
    const fast::ConvexDecomposition d = fast::decompose_convex(w, fast::default_decomposition_options(w));
    const fast::HullTree tree(w, d);
    EXPECT_EQ(tree.leaf_count(), d.patch_count());
    std::vector<int> uses(m.triangle_count(), 0);
    for (std::size_t i = 0; i < tree.node_count(); ++i) {
      const fast::HullNode& n = tree.node(static_cast<std::int32_t>(i));
      std::vector<Vec3> inner;
      if (n.is_leaf()) {
        for (std::int32_t s = n.first_slot; s < n.first_slot + n.slot_count; ++s) {
          ++uses[tree.slot_triangle_id(s)];
          for (std::int32_t v : tree.slot_triangle(s)) inner.push_back(tree.vertex(v));
        }
      } else {
        for (int c = 0; c < 2; ++c) {
          const fast::HullNode& child = tree.node(n.first_child + c);
          inner.insert(inner.end(), tree.hull_vertices(child), tree.hull_vertices(child) + child.vertex_count);
        }
      }
      expect_inside(tree.hull_vertices(n), n.vertex_count, inner, rng);
      for (const Vec3& p : inner) EXPECT_LE(p.norm(), n.radius_bound);
    }
    for (std::size_t f = 0; f < uses.size(); ++f) ASSERT_EQ(uses[f], 1) << m.name << " triangle " << f;
  }
}

}  // namespace
