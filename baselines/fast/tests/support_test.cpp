// The support function: hill climbing over a large hull's vertex adjacency finds a vertex
// as far along the direction as the brute-force scan does, from any start.
#include <gtest/gtest.h>

#include <random>

#include "fast/convex_decomposition.h"
#include "fast/hull_tree.h"
#include "ccd/convex_support.h"
#include "test_support.h"

namespace {

using ccd::Vec3;

TEST(Support, HillClimbingEqualsBruteForceOnLargeHulls) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (const ccd::Mesh& m : {ccd_test::sphere_mesh(1.0, 20, 30, 0.05), ccd_test::torus_mesh(1.0, 0.35, 32, 12)}) {
    const fast::WeldedMesh w = fast::weld(m);
    const fast::HullTree tree(w, fast::decompose_convex(w, fast::default_decomposition_options(w)));
    int climbing = 0;
    for (std::size_t i = 0; i < tree.node_count(); ++i) {
      const fast::HullNode& n = tree.node(static_cast<std::int32_t>(i));
      const ccd::ConvexVertices set = tree.convex_vertices(n);
      if (set.adjacency_start == nullptr) {
        EXPECT_LT(n.vertex_count, fast::kHillClimbingMinVertices);
        continue;
      }
      ++climbing;
      EXPECT_GE(n.vertex_count, fast::kHillClimbingMinVertices);
      const ccd::ConvexVertices scan{set.points, set.count};
      for (int k = 0; k < 50; ++k) {
        const Vec3 dir(g(rng), g(rng), g(rng));
        const std::int32_t start = static_cast<std::int32_t>(rng() % static_cast<unsigned>(set.count));
        const std::int32_t climbed = ccd::support(set, dir, start);
        const std::int32_t best = ccd::support(scan, dir);
        ASSERT_GE(climbed, 0);
        ASSERT_LT(climbed, set.count);
        EXPECT_NEAR(set.points[climbed].dot(dir), set.points[best].dot(dir), 1e-12 * dir.norm())
            << m.name << " node " << i << " from vertex " << start;
      }
    }
    EXPECT_GT(climbing, 0) << m.name << ": no hull large enough to climb";
  }
}

}  // namespace
