// The baseline applies to closed 2-manifolds only and refuses anything else with a reason.
#include <gtest/gtest.h>

#include <string>

#include "fast/fast_ca.h"
#include "fast/manifold_check.h"
#include "test_support.h"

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
  for (const ccd::Mesh& m : {ccd_test::sphere_mesh(1.0, 6, 10), ccd_test::torus_mesh(1.0, 0.3, 12, 6)}) {
    const fast::ManifoldReport r = fast::check_manifold(fast::weld(m));
    EXPECT_TRUE(r.closed_manifold()) << m.name << ": " << r.describe();
    EXPECT_EQ(r.edges, 3 * m.triangle_count() / 2);
    EXPECT_EQ(refusal(m), "");
  }
}

TEST(ManifoldCheck, UnweldedSoupIsWeldedFirst) {
  const ccd::Mesh soup = ccd_test::unwelded_mesh(ccd_test::torus_mesh(1.0, 0.3, 12, 6));
  const fast::WeldedMesh w = fast::weld(soup);
  EXPECT_EQ(w.vertices.size(), 12u * 6u);
  EXPECT_TRUE(fast::check_manifold(w).closed_manifold());
  EXPECT_EQ(refusal(soup), "");
}

// The check counts `boundary` boundary and `non_manifold` non-manifold edges, and the
// refusal names both counts.
void expect_refused(const ccd::Mesh& mesh, std::size_t boundary, std::size_t non_manifold) {
  const fast::ManifoldReport r = fast::check_manifold(fast::weld(mesh));
  EXPECT_EQ(r.boundary_edges, boundary);
  EXPECT_EQ(r.non_manifold_edges, non_manifold);
  const std::string why = refusal(mesh);
  EXPECT_NE(why.find(std::to_string(boundary) + " boundary edges"), std::string::npos) << why;
  EXPECT_NE(why.find(std::to_string(non_manifold) + " non-manifold edges"), std::string::npos) << why;
}

TEST(ManifoldCheck, OpenMeshIsRefusedWithItsBoundaryEdges) {
  ccd::Mesh open = ccd_test::sphere_mesh(1.0, 6, 10);
  open.triangles.erase(open.triangles.begin() + 7);  // a hole of three edges
  expect_refused(open, 3, 0);
}

TEST(ManifoldCheck, NonManifoldMeshIsRefusedWithItsNonManifoldEdges) {
  // A fin on one edge: that edge gets three faces, the fin's other two edges one.
  expect_refused(ccd_test::with_fin(ccd_test::torus_mesh(1.0, 0.3, 12, 6), 5, ccd::Vec3(0.0, 0.0, 2.0)), 2, 1);
}

TEST(ManifoldCheck, EitherModelOpenIsRefused) {
  ccd::Mesh open = ccd_test::sphere_mesh(1.0, 6, 10);
  open.triangles.pop_back();
  const ccd::Mesh closed = ccd_test::torus_mesh(1.0, 0.3, 12, 6);
  EXPECT_THROW(fast::FastCa(closed, open, no_cache()), ccd::NotApplicable);
  EXPECT_THROW(fast::FastCa(open, closed, no_cache()), ccd::NotApplicable);
}

}  // namespace
