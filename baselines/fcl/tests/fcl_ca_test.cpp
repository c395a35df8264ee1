// Both FCL methods against the brute-force references of ccd_test (exhaustive distance,
// certified time subdivision) on small closed meshes, in frames like the shoot scenario's.
// Asserted: what FCL documents or guarantees (conservative advancement never reports a
// contact after the models touch; the contact features are the distance at FCL's pose).
// FCL's known failures (README.md) are counted and printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fcl_ca.h"
#include "test_support.h"

namespace {

using baselines::FclCa;
using baselines::FclCaOptions;
using baselines::FclMode;
using ccd_test::random_unit_vector;
using ccd_test::ReferenceContact;

constexpr double kThreshold = 1e-3;
constexpr int kFrames = 12;

// scenario.md's shoot frames at small scale: from one side of the fixed model to the
// other, passing it at a random offset (some frames hit, some miss), spin pi/4.
std::vector<ccd::CcdQuery> shoot_frames(const ccd::Mesh& moving, const ccd::Mesh& fixed, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double reach = ccd_test::max_vertex_norm(moving) + ccd_test::max_vertex_norm(fixed);
  std::vector<ccd::CcdQuery> frames;
  for (int k = 0; k < kFrames; ++k) {
    ccd::CcdQuery q;
    q.threshold = kThreshold;
    q.fixed.rotation = Eigen::AngleAxisd(2.0 * std::acos(-1.0) * unit(rng), random_unit_vector(rng)).toRotationMatrix();
    const ccd::Vec3 direction = random_unit_vector(rng);
    ccd::Vec3 side = direction.cross(random_unit_vector(rng)).normalized();
    const ccd::Vec3 offset = side * (1.2 * reach * unit(rng));
    q.moving.start.rotation = Eigen::AngleAxisd(2.0 * std::acos(-1.0) * unit(rng), random_unit_vector(rng)).toRotationMatrix();
    q.moving.start.translation = 2.0 * reach * direction + offset;
    q.moving.end_translation = -2.0 * reach * direction + offset;
    q.moving.spin_axis = random_unit_vector(rng);
    q.moving.spin_angle = std::acos(-1.0) / 4.0;
    frames.push_back(q);
  }
  return frames;
}

struct Scene {
  std::string name;
  std::shared_ptr<const ccd::Mesh> moving, fixed;  // fixed may be the moving mesh itself
  std::vector<ccd::CcdQuery> frames;
  std::vector<ReferenceContact> reference;
};

const std::vector<Scene>& scenes() {
  static const std::vector<Scene> all = [] {
    auto sphere = std::make_shared<const ccd::Mesh>(ccd_test::icosphere_mesh(1.0, 1));
    auto ring = std::make_shared<const ccd::Mesh>(ccd_test::torus_mesh(1.0, 0.35, 10, 6));
    std::vector<Scene> s = {{"sphere vs the same sphere", sphere, sphere, {}, {}},
                            {"torus vs sphere", ring, sphere, {}, {}}};
    unsigned seed = 1;
    for (Scene& scene : s) {
      scene.frames = shoot_frames(*scene.moving, *scene.fixed, seed++);
      for (const ccd::CcdQuery& q : scene.frames)
        scene.reference.push_back(ccd_test::reference_contact(*scene.moving, *scene.fixed, q));
    }
    return s;
  }();
  return all;
}

// The triangle pair, points and distance are FCL's distance at the contact pose.
void expect_features_at_contact(const Scene& scene, const ccd::CcdQuery& q, const ccd::CcdResult& r) {
  const ccd::Pose moving = q.moving.at(r.toc);
  const auto brute = ccd_test::exhaustive_distance(*scene.moving, moving, *scene.fixed, q.fixed);
  const double tolerance = 1e-9;
  EXPECT_NEAR(r.distance, brute.distance, tolerance);
  ASSERT_GE(r.tri_moving, 0);
  ASSERT_GE(r.tri_fixed, 0);
  const ccd::Triangle tri_moving = ccd_test::triangle_at(*scene.moving, static_cast<std::size_t>(r.tri_moving), moving);
  const ccd::Triangle tri_fixed = ccd_test::triangle_at(*scene.fixed, static_cast<std::size_t>(r.tri_fixed), q.fixed);
  const double pair = ccd::triangle_distance(tri_moving, tri_fixed).distance;
  EXPECT_NEAR(pair, brute.distance, tolerance) << "the reported triangle pair does not realise the distance";
  // World coordinates: each point lies on its triangle where the models are at toc.
  EXPECT_LT(ccd_test::point_triangle_distance(r.point_moving, tri_moving), tolerance);
  EXPECT_LT(ccd_test::point_triangle_distance(r.point_fixed, tri_fixed), tolerance);
  EXPECT_NEAR((r.point_moving - r.point_fixed).norm(), r.distance, tolerance);
}

struct Tally {
  int frames = 0, contacts = 0, missed = 0, after_touch = 0, above_threshold = 0, reported_no_threshold = 0;
};

// Runs one FCL method over every scene; `check` asserts the method's documented behaviour.
void run_method(FclMode mode, const char* label,
                const std::function<void(const ReferenceContact&, const ccd::CcdResult&, double)>& check) {
  for (const Scene& scene : scenes()) {
    FclCaOptions options;
    options.mode = mode;
    FclCa method(*scene.moving, *scene.fixed, options);
    EXPECT_GE(method.memory_bytes(), scene.moving->memory_bytes()) << "FCL holds at least the mesh";
    Tally tally;
    for (std::size_t k = 0; k < scene.frames.size(); ++k) {
      SCOPED_TRACE(scene.name + ", frame " + std::to_string(k));
      const ccd::CcdQuery& q = scene.frames[k];
      const ReferenceContact& ref = scene.reference[k];
      const ccd::CcdResult r = method.query(q);
      ASSERT_GE(r.toc, 0.0);
      ASSERT_LE(r.toc, 1.0);
      EXPECT_EQ(r.stats.iterations[2], -1);
      ++tally.frames;
      double distance_at_toc = std::nan("");
      if (r.collide) {
        ++tally.contacts;
        expect_features_at_contact(scene, q, r);
        distance_at_toc = ccd_test::exhaustive_distance(*scene.moving, q.moving.at(r.toc), *scene.fixed, q.fixed).distance;
        if (distance_at_toc > q.threshold) ++tally.above_threshold;
        if (ref.touches() && r.toc >= ref.touch.t) ++tally.after_touch;
        if (!ref.reaches_threshold()) ++tally.reported_no_threshold;
      } else if (ref.reaches_threshold()) {
        ++tally.missed;
      }
      check(ref, r, distance_at_toc);
      std::printf("  %-8s %-26s frame %2zu: reference %s t_thr %.6f t_touch %.6f | FCL %s toc %.6f distance %.3g\n",
                  label, scene.name.c_str(), k, ref.reaches_threshold() ? "contact" : "miss   ", ref.threshold.t,
                  ref.touch.t, r.collide ? "contact" : "miss   ", r.toc, distance_at_toc);
    }
    std::printf("%s on %s: %d/%d contacts; missed %d, after touching %d, distance above threshold %d, "
                "contact where the reference never reaches the threshold %d\n",
                label, scene.name.c_str(), tally.contacts, tally.frames, tally.missed, tally.after_touch,
                tally.above_threshold, tally.reported_no_threshold);
  }
}

TEST(FclCa, ReferenceSeesBothHitsAndMisses) {
  for (const Scene& scene : scenes()) {
    int touching = 0, clear = 0;
    for (const ReferenceContact& ref : scene.reference) {
      touching += ref.touches() ? 1 : 0;
      clear += ref.misses() ? 1 : 0;
    }
    EXPECT_GT(touching, 0) << scene.name;
    EXPECT_GT(clear, 0) << scene.name;
  }
}

TEST(FclCa, OrientedNeverReportsContactAfterTouching) {
  run_method(FclMode::oriented, "oriented", [](const ReferenceContact& ref, const ccd::CcdResult& r, double d_toc) {
    // Conservative advancement: it cannot step past a contact, nor stop on a clear miss.
    if (ref.touches()) {
      EXPECT_TRUE(r.collide) << "missed a contact at t_touch " << ref.touch.t;
      if (r.collide) {
        EXPECT_LT(r.toc, ref.touch.t);
        EXPECT_GT(d_toc, 0.0) << "the models touch at FCL's toc";
      }
    }
    if (ref.misses()) {
      EXPECT_FALSE(r.collide) << "contact on a clear miss";
    }
  });
}

TEST(FclCa, ContinuousCollideAnswersAtItsOwnPose) {
  // FCL's public path (copies and re-transforms the models each iteration) is known to
  // report contacts where there are none and to miss them: those are counted above, not
  // asserted. What it documents: a contact time in [0, 1] and the pose there.
  run_method(FclMode::continuous_collide, "public",
             [](const ReferenceContact&, const ccd::CcdResult& r, double) { EXPECT_EQ(r.collide, r.toc < 1.0); });
}

TEST(FclCa, OverlapAtTheStartIsContactAtZero) {
  const ccd::Mesh sphere = ccd_test::icosphere_mesh(1.0, 1);
  ccd::CcdQuery q;
  q.moving.start.translation = ccd::Vec3(0.5, 0.0, 0.0);
  q.moving.end_translation = ccd::Vec3(3.0, 0.0, 0.0);
  for (const FclMode mode : {FclMode::oriented, FclMode::continuous_collide}) {
    FclCaOptions options;
    options.mode = mode;
    FclCa method(sphere, sphere, options);
    const ccd::CcdResult r = method.query(q);
    EXPECT_TRUE(r.collide);
    EXPECT_EQ(r.toc, 0.0);
  }
}

TEST(FclCa, Settings) {
  const FclCaOptions o = baselines::fcl_ca_options(FclMode::oriented, {{"bv", "rss"}, {"features", "off"}});
  EXPECT_EQ(o.bv, baselines::FclBv::rss);
  EXPECT_FALSE(o.features);
  EXPECT_THROW(baselines::fcl_ca_options(FclMode::oriented, {{"bv", "aabb"}}), std::invalid_argument);
  EXPECT_THROW(baselines::fcl_ca_options(FclMode::oriented, {{"stage1", "off"}}), std::invalid_argument);
}

}  // namespace
