// The FAST-like CCD answer against the brute-force reference of ccd_test (certified time
// subdivision) on small closed meshes: every contact is real (distance at most the
// threshold) and no later than the first touching; every "no contact" is certified to stay
// above the threshold over [0, 1].
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "fast/fast_ca.h"
#include "test_support.h"

namespace {

using ccd::Vec3;
using Kind = ccd_test::MotionReference::Kind;

// Intervals of the reference's time subdivision are certified down to this length.
constexpr double kResolution = 1e-10;

struct Counts {
  int contacts = 0, misses = 0;
};

// A random pass of `moving` near `fixed`: from one side to the other, turning by up to
// pi/2 about a random axis, aimed at a random point near the origin.
ccd::CcdQuery random_query(std::mt19937& rng, double reach, double threshold) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ccd::CcdQuery q;
  q.threshold = threshold;
  const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
  const Vec3 aim = Vec3(g(rng), g(rng), g(rng)) * 0.8 * reach;
  q.moving.start.rotation = ccd::Quat(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  q.moving.start.translation = aim - 2.0 * reach * dir;
  q.moving.end_translation = aim + 2.0 * reach * dir;
  q.moving.spin_axis = Vec3(g(rng), g(rng), g(rng)).normalized();
  q.moving.spin_angle = u(rng) * M_PI / 2.0;
  q.fixed.rotation = ccd::Quat(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  q.fixed.translation = Vec3(g(rng), g(rng), g(rng)) * 0.1;
  return q;
}

Counts check_against_reference(const ccd::Mesh& moving, const ccd::Mesh& fixed, int queries, unsigned seed,
                              fast::PatchBound decomposition) {
  fast::FastCaOptions options;
  options.cache_dir.clear();
  options.decomposition = decomposition;
  fast::FastCa method(moving, fixed, options);
  const ccd_test::CulledDistance distance(moving, fixed);
  std::mt19937 rng(seed);
  Counts counts;
  for (int k = 0; k < queries; ++k) {
    const ccd::CcdQuery q = random_query(rng, 2.0, 1e-3);
    const ccd_test::MotionReference reference(distance, moving, q, kResolution);
    // As in the scenario, the models are apart at both ends of the motion.
    if (reference.at(0.0).distance <= q.threshold || reference.at(1.0).distance <= q.threshold) continue;
    const ccd::CcdResult r = method.query(q);
    EXPECT_EQ(r.status, ccd::QueryStatus::ok);
    if (r.collide) {
      ++counts.contacts;
      // A real contact: the distance at t_c is at most the threshold ...
      const double d = reference.at(r.toc).distance;
      EXPECT_LE(d, q.threshold) << "query " << k << " at t = " << r.toc;
      EXPECT_NEAR(d, r.distance, 1e-9) << "query " << k;
      EXPECT_NEAR((r.point_moving - r.point_fixed).norm(), r.distance, 1e-9);
      // ... and the models never touch before it.
      EXPECT_EQ(reference.first_time_at_most(0.0, 0.0, r.toc).kind, Kind::none)
          << "query " << k << ": touching before t = " << r.toc;
    } else {
      ++counts.misses;
      EXPECT_EQ(reference.first_time_at_most(q.threshold).kind, Kind::none)
          << "query " << k << ": a contact was missed";
    }
  }
  return counts;
}

// Both decompositions: the hulls hold their patches either way.
class FastCaDecomposition : public ::testing::TestWithParam<fast::PatchBound> {};

TEST_P(FastCaDecomposition, TorusAgainstTorusMatchesTheReference) {
  const ccd::Mesh ring = ccd_test::torus_mesh(1.0, 0.3, 16, 8);
  const Counts c = check_against_reference(ring, ring, 60, 11, GetParam());
  EXPECT_GT(c.contacts, 10);
  EXPECT_GT(c.misses, 5);
}

TEST_P(FastCaDecomposition, BumpySphereAgainstTorusMatchesTheReference) {
  const Counts c = check_against_reference(ccd_test::sphere_mesh(0.8, 8, 14, 0.15), ccd_test::torus_mesh(1.0, 0.3, 16, 8),
                                           60, 12, GetParam());
  EXPECT_GT(c.contacts, 10);
  EXPECT_GT(c.misses, 5);
}

INSTANTIATE_TEST_SUITE_P(Bounds, FastCaDecomposition,
                         ::testing::Values(fast::PatchBound::virtual_faces, fast::PatchBound::depth),
                         [](const auto& info) { return std::string(fast::patch_bound_name(info.param)); });

TEST(FastCa, DecompositionSettingIsReadAndKeysTheCache) {
  EXPECT_EQ(fast::fast_options({{"decomposition", "depth"}}).decomposition, fast::PatchBound::depth);
  EXPECT_EQ(fast::fast_options({{"decomposition", "virtual_faces"}}).decomposition, fast::PatchBound::virtual_faces);
  EXPECT_THROW(fast::fast_options({{"decomposition", "convex"}}), std::invalid_argument);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fast_ca_test_bound_cache";
  std::filesystem::remove_all(dir);
  const ccd::Mesh ring = ccd_test::torus_mesh(1.0, 0.3, 16, 8);
  fast::FastCaOptions options;
  options.cache_dir = dir.string();
  options.decomposition = fast::PatchBound::depth;
  const fast::FastCa depth(ring, ring, options);
  options.decomposition = fast::PatchBound::virtual_faces;
  const fast::FastCa faces(ring, ring, options);
  EXPECT_FALSE(faces.moving_stats().from_cache);
  EXPECT_NE(faces.moving_stats().cache_file, depth.moving_stats().cache_file);
  EXPECT_EQ(faces.moving_stats().decomposition, fast::PatchBound::virtual_faces);
  std::filesystem::remove_all(dir);
}

TEST(FastCa, CachedTreeGivesTheSameAnswers) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fast_ca_test_cache";
  std::filesystem::remove_all(dir);
  const ccd::Mesh ring = ccd_test::torus_mesh(1.0, 0.3, 16, 8);
  fast::FastCaOptions options;
  options.cache_dir = dir.string();
  fast::FastCa built(ring, ring, options);
  fast::FastCa cached(ring, ring, options);
  EXPECT_FALSE(built.moving_stats().from_cache);
  EXPECT_TRUE(cached.moving_stats().from_cache);
  EXPECT_EQ(cached.moving_stats().pieces, built.moving_stats().pieces);
  EXPECT_EQ(cached.moving_tree().node_count(), built.moving_tree().node_count());
  std::mt19937 rng(5);
  for (int k = 0; k < 10; ++k) {
    const ccd::CcdQuery q = random_query(rng, 2.0, 1e-3);
    const ccd::CcdResult a = built.query(q), b = cached.query(q);
    EXPECT_EQ(a.collide, b.collide);
    EXPECT_EQ(a.toc, b.toc);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
