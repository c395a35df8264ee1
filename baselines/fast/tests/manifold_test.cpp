// The baseline applies to closed 2-manifolds only and refuses anything else with a reason.
#include <gtest/gtest.h>

#include <string>

#include "fast/fast_ca.h"
#include "fast/manifold_check.h"
#include "test_meshes.h"

namespace {

fast::FastCaOptions no_cache() {
  fast::FastCaOptions o;
  o.cache_dir.clear();
  return o;
}

// The NotApplicable message the constructor gives, or "" when it accepts the mesh.
std::string refusal(const ccd::Mesh& mesh) {
  try {
    fast::FastCa method(mesh, mesh, no_cache());
  } catch (const ccd::NotApplicable& e) {
    return e.what();
  }
  return "";
}

TEST(ManifoldCheck, ClosedMeshesAreAccepted) {
  for (const ccd::Mesh& m : {fast_test::sphere(10, 6, 1.0), fast_test::torus(12, 6, 1.0, 0.3)}) {
    const fast::ManifoldReport r = fast::check_manifold(fast::weld(m));
    EXPECT_TRUE(r.closed_manifold()) << m.name << ": " << r.describe();
    EXPECT_EQ(r.edges, 3 * m.triangle_count() / 2);
    EXPECT_EQ(refusal(m), "");
  }
}

TEST(ManifoldCheck, UnweldedSoupIsWeldedFirst) {
  const ccd::Mesh soup = fast_test::unwelded(fast_test::torus(12, 6, 1.0, 0.3));
  const fast::WeldedMesh w = fast::weld(soup);
  EXPECT_EQ(w.vertices.size(), 12u * 6u);
  EXPECT_TRUE(fast::check_manifold(w).closed_manifold());
  EXPECT_EQ(refusal(soup), "");
}

TEST(ManifoldCheck, OpenMeshIsRefusedWithItsBoundaryEdges) {
  ccd::Mesh open = fast_test::sphere(10, 6, 1.0);
  open.triangles.erase(open.triangles.begin() + 7);  // a hole of three edges
  const fast::ManifoldReport r = fast::check_manifold(fast::weld(open));
  EXPECT_EQ(r.boundary_edges, 3u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  const std::string why = refusal(open);
  EXPECT_NE(why.find("3 boundary edges"), std::string::npos) << why;
  EXPECT_NE(why.find("0 non-manifold edges"), std::string::npos) << why;
}

TEST(ManifoldCheck, NonManifoldMeshIsRefusedWithItsNonManifoldEdges) {
  ccd::Mesh m = fast_test::torus(12, 6, 1.0, 0.3);
  // A fin on one edge: that edge gets three faces, the fin's other two edges one.
  const auto t = m.triangles[5];
  m.vertices.push_back(ccd::Vec3(0.0, 0.0, 2.0));
  m.triangles.push_back({t[0], t[1], static_cast<std::int32_t>(m.vertices.size() - 1)});
  const fast::ManifoldReport r = fast::check_manifold(fast::weld(m));
  EXPECT_EQ(r.non_manifold_edges, 1u);
  EXPECT_EQ(r.boundary_edges, 2u);
  const std::string why = refusal(m);
  EXPECT_NE(why.find("1 non-manifold edges"), std::string::npos) << why;
  EXPECT_NE(why.find("2 boundary edges"), std::string::npos) << why;
}

TEST(ManifoldCheck, EitherModelOpenIsRefused) {
  ccd::Mesh open = fast_test::sphere(10, 6, 1.0);
  open.triangles.pop_back();
  const ccd::Mesh closed = fast_test::torus(12, 6, 1.0, 0.3);
  EXPECT_THROW(fast::FastCa(closed, open, no_cache()), ccd::NotApplicable);
  EXPECT_THROW(fast::FastCa(open, closed, no_cache()), ccd::NotApplicable);
}

}  // namespace
