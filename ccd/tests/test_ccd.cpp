// RSS-CA and RSS-CA-ToC against an independent, certified reference (exhaustive triangle distances and
// time subdivision with the undirected speed bound), in the sense of scenario.md: no
// false contact, no touching before the reported time, no missed contact. A motion whose
// minimum distance lies between (1 + contact_margin) / 2 * threshold and the threshold may
// be answered either way (rssca.h; for RSS-CA-ToC, whose steps use directional bounds, a
// minimum between the clearance and the threshold); such answers are counted, not failed.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <functional>
#include <memory>
#include <random>

#include "ccd/mesh.h"
#include "ccd/rssca.h"
#include "ccd/rssca_toc.h"
#include "ccd/triangle_distance.h"
#include "test_support.h"

using namespace ccd_test;
using ccd::CcdQuery;
using ccd::CcdResult;
using ccd::LinearMotion;
using ccd::RssCa;
using ccd::RssCaOptions;
using ccd::RssCaToc;
using ccd::RssCaTocOptions;
using Kind = MotionReference::Kind;

namespace {

constexpr double kThreshold = 1e-3;  // scenario.md: 1e-5 of the models' diameter of 100

Mesh normalized(Mesh m) {
  ccd::normalize_mesh(m);
  return m;
}

// Small models of the scenario's size (bounding-box diagonal 100), a few hundred triangles.
Mesh small_sphere() { return normalized(sphere_mesh(1.0, 10, 16)); }        // 288 triangles
Mesh small_torus() { return normalized(torus_mesh(3.0, 1.0, 16, 10)); }     // 320 triangles
Mesh small_soup() { return normalized(random_triangle_soup(300, 20.0, 12.0, 77)); }

// A polygon soup with the cases manifold code gets wrong: a fin of three triangles on one
// edge, duplicated triangles, and zero-area triangles standing proud of the surface (a
// needle, a lone point, a collinear sliver) where they are the first thing to touch.
Mesh non_manifold_soup() {
  Mesh m = box_mesh(Vec3(20, 15, 10), 3);
  const std::size_t box_triangles = m.triangles.size();
  for (std::size_t i = 0; i < box_triangles; i += 5) m.triangles.push_back(m.triangles[i]);  // duplicates
  auto add = [&](const Vec3& x) {
    m.vertices.push_back(x);
    return static_cast<std::int32_t>(m.vertices.size() - 1);
  };
  // Fin: three triangles on the top edge y = 15, z = 10.
  const std::int32_t e0 = add(Vec3(-20, 15, 10)), e1 = add(Vec3(20, 15, 10));
  m.triangles.push_back({e0, e1, add(Vec3(0, 25, 10))});
  m.triangles.push_back({e0, e1, add(Vec3(0, 22, 18))});
  m.triangles.push_back({e0, e1, add(Vec3(0, 15, 22))});
  // Needle (zero area: two vertices at one position) out of a corner.
  const std::int32_t corner = add(Vec3(20, -15, -10)), tip = add(Vec3(34, -25, -20));
  m.triangles.push_back({corner, tip, tip});
  // A lone point and a collinear sliver, off the surface.
  const std::int32_t dust = add(Vec3(-30, 0, 0));
  m.triangles.push_back({dust, dust, dust});
  m.triangles.push_back({add(Vec3(0, -30, -5)), add(Vec3(0, -30, 0)), add(Vec3(0, -30, 5))});
  return normalized(m);
}

// Counts of the outcomes, for the log: how much of each case a test really exercised.
struct Tally {
  int queries = 0;
  int contacts = 0;
  int clean_misses = 0;  // reference: the distance stays above the threshold
  int band_misses = 0;   // no contact reported, minimum within the tolerated band
  std::int64_t evaluations = 0;
};

void log_tally(const std::string& what, const Tally& t) {
  std::cout << "[ tally    ] " << what << ": " << t.queries << " queries, " << t.contacts << " contacts, "
            << t.clean_misses << " clean misses, " << t.band_misses << " misses in the tolerated band, "
            << t.evaluations << " reference distance evaluations\n";
}

// Checks one RSS-CA answer against the reference, as scenario.md defines correctness.
void expect_correct_answer(const Mesh& moving, const Mesh& fixed, const CulledDistance& distance,
                           const CcdQuery& query, const CcdResult& result, double detect_fraction, Tally* tally) {
  SCOPED_TRACE(describe(query));
  ++tally->queries;
  ASSERT_EQ(result.status, ccd::QueryStatus::ok) << "the query gave up";
  const MotionReference reference(distance, moving, query);
  if (result.collide) {
    ++tally->contacts;
    ASSERT_GE(result.toc, 0.0);
    ASSERT_LE(result.toc, 1.0);
    const PairDistance at_toc = reference.at(result.toc);
    EXPECT_LE(at_toc.distance, query.threshold)
        << "false contact: the distance at toc = " << result.toc << " is " << at_toc.distance;
    EXPECT_NEAR(result.distance, at_toc.distance, 1e-9) << "the reported distance is not the distance at toc";
    // The reported pair realises the distance; the points are world points on it.
    ASSERT_GE(result.tri_moving, 0);
    ASSERT_GE(result.tri_fixed, 0);
    ASSERT_LT(static_cast<std::size_t>(result.tri_moving), moving.triangles.size());
    ASSERT_LT(static_cast<std::size_t>(result.tri_fixed), fixed.triangles.size());
    const Triangle tri_moving = triangle_at(moving, static_cast<std::size_t>(result.tri_moving), query.moving.at(result.toc));
    const Triangle tri_fixed = triangle_at(fixed, static_cast<std::size_t>(result.tri_fixed), query.fixed);
    EXPECT_NEAR(ccd::triangle_distance(tri_moving, tri_fixed).distance, result.distance, 1e-9)
        << "the reported triangle pair does not realise the reported distance";
    EXPECT_LE(point_triangle_distance(result.point_moving, tri_moving), 1e-9)
        << "point_moving is not a world point of triangle tri_moving";
    EXPECT_LE(point_triangle_distance(result.point_fixed, tri_fixed), 1e-9)
        << "point_fixed is not a world point of triangle tri_fixed";
    EXPECT_NEAR((result.point_moving - result.point_fixed).norm(), result.distance, 1e-9);
    // The models never touch before the reported time (t_c < t_touch).
    if (result.toc > 0.0) {
      const MotionReference::Crossing touch = reference.first_time_at_most(0.0, 0.0, result.toc);
      EXPECT_EQ(touch.kind, Kind::none) << "the models touch, or cannot be certified apart, near t = " << touch.t
                                        << ", before toc = " << result.toc;
    }
  } else {
    EXPECT_EQ(result.toc, 1.0) << "toc is 1 when there is no contact";
    const double must_detect = detect_fraction * query.threshold;
    const MotionReference::Crossing hit = reference.first_time_at_most(must_detect);
    if (hit.kind == Kind::found) {
      ADD_FAILURE() << "missed contact: the distance is " << reference.at(hit.t).distance << " at t = " << hit.t
                    << " (at most " << must_detect << " must be detected)";
    } else {
      const MotionReference::Crossing near = hit.kind == Kind::unresolved ? hit : reference.first_time_at_most(query.threshold);
      if (near.kind == Kind::none) {
        ++tally->clean_misses;
      } else {
        ++tally->band_misses;
      }
    }
  }
  tally->evaluations += reference.evaluations();
}

// A method under test: how to build it, and the least distance (in thresholds) at which
// it must report a contact. RSS-CA steps with undirected bounds in its exact stage, so a
// dip to (1 + margin) / 2 thresholds cannot be stepped over (ccd/README.md); RSS-CA-ToC's
// directional steps guarantee a dip to the clearance, margin thresholds.
struct MethodUnderTest {
  const char* name;
  std::function<std::unique_ptr<ccd::CcdMethod>(const Mesh&, const Mesh&)> make;
  double detect_fraction;
};

MethodUnderTest rssca_with(const char* name, const RssCaOptions& o) {
  return {name, [o](const Mesh& a, const Mesh& b) { return std::make_unique<RssCa>(a, b, o); },
          0.5 * (1.0 + o.contact_margin)};
}

MethodUnderTest rssca_toc_with(const char* name, const RssCaTocOptions& o) {
  return {name, [o](const Mesh& a, const Mesh& b) { return std::make_unique<RssCaToc>(a, b, o); }, o.contact_margin};
}

// Runs every query through one method object (so state kept between queries is exercised too).
Tally run_and_check(const MethodUnderTest& m, const Mesh& moving, const Mesh& fixed, const std::vector<CcdQuery>& queries) {
  const std::unique_ptr<ccd::CcdMethod> method = m.make(moving, fixed);
  const CulledDistance distance(moving, fixed);
  Tally tally;
  for (const CcdQuery& q : queries) {
    const CcdResult r = method->query(q);
    expect_correct_answer(moving, fixed, distance, q, r, m.detect_fraction, &tally);
  }
  return tally;
}

// Scenario "shoot" queries: B turned at the origin (sometimes moved off it), A flying past
// with the scenario's jitter of 25 (most collide); two in three paths are also moved
// sideways by 40 to 90, for misses and near misses. The orientation turns by `spin_angle`
// (shoot-1's quarter turn unless given).
std::vector<CcdQuery> shoot_queries(std::uint32_t seed, int count, double spin_angle = 0.78539816339744831) {
  std::mt19937 rng(seed);
  std::vector<CcdQuery> queries;
  for (int i = 0; i < count; ++i) {
    CcdQuery q;
    q.moving = random_shoot_motion(rng, 150.0, 25.0, spin_angle);
    if (i % 3 != 0) {
      const Vec3 direction = q.moving.linear_velocity().normalized();
      Vec3 side = random_unit_vector(rng);
      side = (side - side.dot(direction) * direction).normalized();
      const double offset = uniform(rng, 40.0, 90.0);
      q.moving.start.translation += offset * side;
      q.moving.end_translation += offset * side;
    }
    q.fixed.rotation = random_rotation(rng);
    if (i % 4 == 0) q.fixed.translation = random_vector(rng, 10.0);
    q.threshold = kThreshold;
    queries.push_back(q);
  }
  return queries;
}

CcdQuery make_query(const LinearMotion& moving, const Pose& fixed = Pose()) {
  CcdQuery q;
  q.moving = moving;
  q.fixed = fixed;
  q.threshold = kThreshold;
  return q;
}

// Two cubes of half side 25 stood on a corner: B's corner points up at height 25 sqrt 3,
// A's points down. With A's centre at height 50 sqrt 3 + gap, the corners are `gap`
// apart when A is right above B; spinning A about the vertical through its centre leaves
// its lowest corner in place.
struct CornerPair {
  Mesh cube = box_mesh(Vec3(25, 25, 25), 4);
  Mat3 corner_up = ccd::Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), Vec3::UnitZ()).toRotationMatrix();
  Mat3 corner_down = ccd::Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitZ()).toRotationMatrix();
  double corner_height = 25.0 * std::sqrt(3.0);

  // A passes over B along x (from -x_reach to +x_reach), `gap` above it at the closest.
  CcdQuery pass_over(double gap, double x_reach, double spin, const Pose& frame) const {
    LinearMotion local;
    local.start.rotation = corner_down;
    local.start.translation = Vec3(-x_reach, 0, 2 * corner_height + gap);
    local.end_translation = Vec3(x_reach, 0, 2 * corner_height + gap);
    local.spin_axis = Vec3::UnitZ();
    local.spin_angle = spin;
    Pose fixed = frame;
    fixed.rotation = frame.rotation * corner_up;
    return make_query(motion_in_frame(local, frame), fixed);
  }
  // A comes straight down onto B, from `start_gap` to `end_gap` (corner to corner).
  CcdQuery come_down(double start_gap, double end_gap, const Pose& frame) const {
    LinearMotion local;
    local.start.rotation = corner_down;
    local.start.translation = Vec3(0, 0, 2 * corner_height + start_gap);
    local.end_translation = Vec3(0, 0, 2 * corner_height + end_gap);
    local.spin_axis = Vec3::UnitZ();
    local.spin_angle = 0.5;
    Pose fixed = frame;
    fixed.rotation = frame.rotation * corner_up;
    return make_query(motion_in_frame(local, frame), fixed);
  }
};

}  // namespace

// ---------------------------------------------------------------- the reference itself

TEST(Reference, CulledDistanceIsTheExhaustiveMinimum) {
  std::mt19937 rng(1);
  const Mesh a = small_torus(), b = non_manifold_soup();
  const CulledDistance culled(a, b);
  for (int i = 0; i < 20; ++i) {
    const Pose pa{random_rotation(rng), random_unit_vector(rng) * uniform(rng, 0.0, 120.0)};
    const Pose pb{random_rotation(rng), random_vector(rng, 5.0)};
    EXPECT_EQ(culled(pa, pb).distance, exhaustive_distance(a, pa, b, pb).distance);
  }
}

TEST(Reference, SubdivisionAgreesWithDenseSampling) {
  // A certified answer must never be contradicted by a dense sampling of the motion.
  const Mesh a = small_torus(), b = small_sphere();
  const CulledDistance culled(a, b);
  int found = 0;
  for (const CcdQuery& q : shoot_queries(2, 4)) {
    const MotionReference reference(culled, a, q);
    const MotionReference::Crossing c = reference.first_time_at_most(q.threshold);
    const double end = c.kind == Kind::none ? 1.0 : c.t - 1e-9;
    if (c.kind == Kind::found) {
      ++found;
      EXPECT_LE(reference.at(c.t).distance, q.threshold);
    }
    for (int k = 0; k <= 500; ++k) EXPECT_GT(reference.at(end * k / 500.0).distance, q.threshold) << describe(q);
  }
  EXPECT_GT(found, 0);
}

// ---------------------------------------------------------------- random scenario queries

// Every test below runs on both methods with their default settings.
class CcdMethodTest : public ::testing::TestWithParam<MethodUnderTest> {};
INSTANTIATE_TEST_SUITE_P(Methods, CcdMethodTest,
                         ::testing::Values(rssca_with("rssca", {}), rssca_toc_with("rssca_toc", {})),
                         [](const ::testing::TestParamInfo<MethodUnderTest>& info) { return std::string(info.param.name); });

TEST_P(CcdMethodTest, TorusAgainstSphere) {
  const Mesh moving = small_torus(), fixed = small_sphere();
  const Tally t = run_and_check(GetParam(), moving, fixed, shoot_queries(10, 100));
  log_tally("torus against sphere", t);
  EXPECT_GT(t.contacts, 10);
  EXPECT_GT(t.clean_misses, 5);
}

TEST_P(CcdMethodTest, SoupAgainstTorus) {
  const Mesh moving = small_soup(), fixed = small_torus();
  const Tally t = run_and_check(GetParam(), moving, fixed, shoot_queries(11, 80));
  log_tally("soup against torus", t);
  EXPECT_GT(t.contacts, 10);
}

TEST_P(CcdMethodTest, OneMeshOnBothSides) {
  // The same Mesh object for both models: RssCa shares one hierarchy.
  const Mesh torus = small_torus();
  const Tally t = run_and_check(GetParam(), torus, torus, shoot_queries(12, 80));
  log_tally("torus against itself", t);
  EXPECT_GT(t.contacts, 10);
}

namespace {

// The least distance along a query's motion, approximately: coarse samples (the exact
// distance only where the cheap bound could beat the best), then golden section.
PairDistance least_distance_along(const CulledDistance& distance, const CcdQuery& q, double* t_least) {
  PairDistance best;
  best.distance = INFINITY;
  double t_best = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 200.0;
    if (distance.lower_bound(q.moving.at(t), q.fixed) >= best.distance) continue;
    const PairDistance p = distance(q.moving.at(t), q.fixed);
    if (p.distance < best.distance) best = p, t_best = t;
  }
  double lo = std::max(0.0, t_best - 0.005), hi = std::min(1.0, t_best + 0.005);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 28; ++i) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (distance(q.moving.at(a), q.fixed).distance < distance(q.moving.at(b), q.fixed).distance) hi = b;
    else lo = a;
  }
  const PairDistance refined = distance(q.moving.at(0.5 * (lo + hi)), q.fixed);
  if (refined.distance < best.distance) best = refined, t_best = 0.5 * (lo + hi);
  *t_least = t_best;
  return best;
}

// Moves the whole path along the closest direction until the least distance along the
// motion is about `target`: queries that graze the threshold, on both sides of it.
CcdQuery grazing(CcdQuery q, const CulledDistance& distance, double target) {
  for (int round = 0; round < 3; ++round) {
    double t = 0.0;
    const PairDistance p = least_distance_along(distance, q, &t);
    if (!(p.distance > 0.0)) break;
    const Vec3 toward = (p.point_b - p.point_a) / p.distance;  // from the moving model to the fixed one
    const double shift = p.distance - target;
    q.moving.start.translation += shift * toward;
    q.moving.end_translation += shift * toward;
  }
  return q;
}

std::vector<CcdQuery> grazing_queries(const CulledDistance& distance, std::uint32_t seed, int count) {
  std::mt19937 rng(seed);
  std::vector<CcdQuery> queries = shoot_queries(seed, count);
  for (CcdQuery& q : queries) {
    // Start from a clear miss, then bring the path in.
    const Vec3 direction = q.moving.linear_velocity().normalized();
    Vec3 side = random_unit_vector(rng);
    side = (side - side.dot(direction) * direction).normalized();
    q.moving.start.translation += 120.0 * side;
    q.moving.end_translation += 120.0 * side;
    q = grazing(q, distance, uniform(rng, 0.3, 1.6) * kThreshold);
  }
  return queries;
}

}  // namespace

TEST_P(CcdMethodTest, GrazingMotionsAroundTheThreshold) {
  // Least distances from 0.3 to 1.6 thresholds: contacts that must be found, the band
  // that may go either way, and near misses that must not be reported.
  for (int pair = 0; pair < 2; ++pair) {
    const Mesh moving = pair == 0 ? small_torus() : small_soup();
    const Mesh fixed = pair == 0 ? small_sphere() : small_torus();
    const CulledDistance distance(moving, fixed);
    const Tally t = run_and_check(GetParam(), moving, fixed, grazing_queries(distance, 70 + pair, pair == 0 ? 15 : 25));
    log_tally(pair == 0 ? "grazing, torus against sphere" : "grazing, soup against torus", t);
    EXPECT_GT(t.contacts, 2);
    EXPECT_GT(t.clean_misses + t.band_misses, 2);
  }
}

TEST_P(CcdMethodTest, BumpySpheresAsGolfBalls) {
  // Two round models whose vertices fall short of their bounding spheres between them and
  // in their dimples: RSS-CA-ToC's origin line with its exact supports (origin_support.h)
  // decides most pairs at the bounding spheres' first contact. Shot at each other, then
  // passing within 0.3 to 1.6 thresholds.
  const Mesh ball = normalized(sphere_mesh(1.0, 14, 20, 0.03));  // 560 triangles
  const Tally shot = run_and_check(GetParam(), ball, ball, shoot_queries(13, 40));
  log_tally("bumpy sphere against itself", shot);
  EXPECT_GT(shot.contacts, 10);
  const Tally grazing = run_and_check(GetParam(), ball, ball, grazing_queries(CulledDistance(ball, ball), 73, 16));
  log_tally("grazing, bumpy spheres", grazing);
  EXPECT_GT(grazing.contacts, 2);
  EXPECT_GT(grazing.clean_misses + grazing.band_misses, 2);
}

// ---------------------------------------------------------------- each technique off

class TechniqueOff : public ::testing::TestWithParam<MethodUnderTest> {};

TEST_P(TechniqueOff, StillCorrect) {
  const Mesh moving = small_torus(), fixed = small_soup();
  const Tally t = run_and_check(GetParam(), moving, fixed, shoot_queries(20, 40));
  log_tally(GetParam().name, t);
  EXPECT_GT(t.contacts, 5);
}

namespace {
std::vector<MethodUnderTest> technique_variants() {
  std::vector<MethodUnderTest> v;
  RssCaOptions o;
  o.sphere_stage = false;
  v.push_back(rssca_with("rssca_no_sphere_stage", o));
  o = {};
  o.upper_stage = false;
  v.push_back(rssca_with("rssca_no_upper_stage", o));
  o = {};
  o.front_tracking = false;
  v.push_back(rssca_with("rssca_no_front_tracking", o));
  o = {};
  o.front_aging = false;
  v.push_back(rssca_with("rssca_no_front_aging", o));
  o = {};
  o.exact_bound = ccd::ExactStepBound::model_radius;  // effective radius off: eq. 3.5
  v.push_back(rssca_with("rssca_model_radius_bound", o));
  o = {};
  o.exact_bound = ccd::ExactStepBound::directional;
  v.push_back(rssca_with("rssca_directional_bound", o));
  o = {};
  o.sphere_stage = o.upper_stage = o.front_tracking = o.front_aging = false;
  o.exact_bound = ccd::ExactStepBound::model_radius;
  v.push_back(rssca_with("rssca_everything_off", o));
  o = {};
  o.contact_margin = 0.5;
  v.push_back(rssca_with("rssca_contact_margin_half", o));
  o = {};
  o.bvh.max_leaf_triangles = 1;
  v.push_back(rssca_with("rssca_leaf_size_1", o));
  o = {};
  o.bvh.split = ccd::BvhOptions::Split::area_heuristic;
  v.push_back(rssca_with("rssca_area_heuristic_hierarchy", o));
  o = {};
  o.front_budget = 0.0;  // every front but the smallest outgrows its share: nothing tracked
  v.push_back(rssca_with("rssca_no_front_budget", o));

  RssCaTocOptions t;
  t.sphere_stage = false;
  v.push_back(rssca_toc_with("toc_no_sphere_stage", t));
  t = {};
  t.directional = false;
  v.push_back(rssca_toc_with("toc_undirected", t));
  t = {};
  t.center_bound = false;
  v.push_back(rssca_toc_with("toc_no_center_bound", t));
  t = {};
  t.exact_rss = !t.exact_rss;
  v.push_back(rssca_toc_with("toc_exact_rss_switched", t));
  t = {};
  t.plane_bound = false;
  v.push_back(rssca_toc_with("toc_no_plane_bound", t));
  t = {};
  t.leaf_vertices = false;
  v.push_back(rssca_toc_with("toc_no_leaf_vertices", t));
  t = {};
  t.hull_bound = false;
  v.push_back(rssca_toc_with("toc_no_hull_bound", t));
  t = {};
  t.hull_vertices = 8;  // hulls on nodes of 5 triangles and more: the bound tried all over the small meshes
  v.push_back(rssca_toc_with("toc_hull_vertices_8", t));
  t.hull_descent = false;
  v.push_back(rssca_toc_with("toc_hull_vertices_8_no_descent", t));
  t = {};
  t.hull_corners = false;
  v.push_back(rssca_toc_with("toc_no_hull_corners", t));
  t = {};
  t.long_axes = false;
  v.push_back(rssca_toc_with("toc_no_long_axes", t));
  t = {};
  t.origin_line = !t.origin_line;
  v.push_back(rssca_toc_with("toc_origin_line_switched", t));
  t = {};
  t.origin_support = false;
  v.push_back(rssca_toc_with("toc_no_origin_support", t));
  t = {};
  t.split_by_reach = false;
  v.push_back(rssca_toc_with("toc_no_split_by_reach", t));
  t = {};
  t.breadth_ratio = 0.0;
  v.push_back(rssca_toc_with("toc_no_breadth_ratio", t));
  t = {};
  t.breadth_ratio = 1.0;  // the broader node always: the reach never decides
  v.push_back(rssca_toc_with("toc_breadth_ratio_1", t));
  t = {};
  t.step_aging = false;
  v.push_back(rssca_toc_with("toc_no_step_aging", t));
  t = {};
  t.memory_budget = 1e-9;  // room for 16 waiting pairs: the search restarts from the root again and again
  t.memory_floor = 0.0;
  v.push_back(rssca_toc_with("toc_memory_budget_tiny", t));
  t = {};
  t.memory_budget = 120.0;  // a cap, as a user may set it (the default has none)
  v.push_back(rssca_toc_with("toc_memory_budget_120", t));
  for (double ratio : {0.0, 0.03, 1.0, 4.0}) {
    t = {};
    t.split_ratio = ratio;
    static const char* names[] = {"toc_split_ratio_0", "toc_split_ratio_0_03", "toc_split_ratio_1", "toc_split_ratio_4"};
    v.push_back(rssca_toc_with(names[ratio == 0.0 ? 0 : ratio < 0.1 ? 1 : ratio < 2 ? 2 : 3], t));
  }
  t = {};
  t.split_by_breadth = false;
  v.push_back(rssca_toc_with("toc_no_split_by_breadth", t));
  t = {};
  t.contact_margin = 0.5;
  v.push_back(rssca_toc_with("toc_contact_margin_half", t));
  t = {};
  t.contact_margin = 0.9;
  v.push_back(rssca_toc_with("toc_contact_margin_0_9", t));
  t = {};
  t.bvh.max_leaf_triangles = 1;
  v.push_back(rssca_toc_with("toc_leaf_size_1", t));
  t = {};
  t.bvh.max_leaf_triangles = 2;
  v.push_back(rssca_toc_with("toc_leaf_size_2", t));
  t = {};
  t.bvh.split = ccd::BvhOptions::Split::longest_axis;
  v.push_back(rssca_toc_with("toc_longest_axis_hierarchy", t));
  t = {};
  t.sphere_stage = t.directional = t.center_bound = t.exact_rss = t.plane_bound = t.step_aging = false;
  t.leaf_vertices = t.split_by_reach = t.long_axes = t.origin_line = t.origin_support = t.hull_bound = false;
  t.bvh.split = ccd::BvhOptions::Split::longest_axis;
  v.push_back(rssca_toc_with("toc_everything_off", t));
  return v;
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(Options, TechniqueOff, ::testing::ValuesIn(technique_variants()),
                         [](const ::testing::TestParamInfo<MethodUnderTest>& info) { return std::string(info.param.name); });

// ---------------------------------------------------------------- special motions

TEST_P(CcdMethodTest, PureTranslation) {
  const Mesh moving = small_torus(), fixed = small_sphere();
  std::vector<CcdQuery> queries = shoot_queries(30, 30);
  for (CcdQuery& q : queries) q.moving.spin_angle = 0.0;
  const Tally t = run_and_check(GetParam(), moving, fixed, queries);
  log_tally("pure translation", t);
  EXPECT_GT(t.contacts, 5);
}

TEST_P(CcdMethodTest, PureRotation) {
  // A long bar turning in place next to the sphere: only rotation brings them together.
  const Mesh bar = normalized(box_mesh(Vec3(45, 5, 5), 3)), fixed = small_sphere();
  std::mt19937 rng(31);
  std::vector<CcdQuery> queries;
  for (int i = 0; i < 30; ++i) {
    LinearMotion m;
    m.start.rotation = random_rotation(rng);
    m.start.translation = random_unit_vector(rng) * uniform(rng, 32.0, 75.0);
    m.end_translation = m.start.translation;
    m.spin_axis = random_unit_vector(rng);
    m.spin_angle = uniform(rng, M_PI / 4, M_PI);
    queries.push_back(make_query(m, Pose{random_rotation(rng), Vec3::Zero()}));
  }
  const Tally t = run_and_check(GetParam(), bar, fixed, queries);
  log_tally("pure rotation", t);
  EXPECT_GT(t.contacts, 3);
  EXPECT_GT(t.clean_misses, 3);
}

TEST_P(CcdMethodTest, NoMotionAtAll) {
  const Mesh moving = small_torus(), fixed = small_sphere();
  const CulledDistance distance(moving, fixed);
  const std::unique_ptr<ccd::CcdMethod> method_owner = GetParam().make(moving, fixed);
  ccd::CcdMethod& method = *method_owner;
  std::mt19937 rng(32);
  Tally tally;
  int in_contact = 0;
  for (int i = 0; i < 30; ++i) {
    LinearMotion m;
    m.start = Pose{random_rotation(rng), random_unit_vector(rng) * uniform(rng, 30.0, 90.0)};
    m.end_translation = m.start.translation;
    m.spin_angle = 0.0;
    const CcdQuery q = make_query(m);
    const CcdResult r = method.query(q);
    // Standing still, the answer is decided at t = 0.
    const double d = exhaustive_distance(moving, m.start, fixed, Pose()).distance;
    in_contact += d <= kThreshold;
    EXPECT_EQ(r.collide, d <= kThreshold) << describe(q) << " distance " << d;
    if (r.collide) {
      EXPECT_EQ(r.toc, 0.0);
    }
    expect_correct_answer(moving, fixed, distance, q, r, GetParam().detect_fraction, &tally);
  }
  EXPECT_GT(in_contact, 0) << "some poses should be in contact";
  EXPECT_LT(in_contact, 30) << "some poses should be apart";
}

TEST_P(CcdMethodTest, TouchingAtTheStart) {
  std::mt19937 rng(33);
  const Pose frame{random_rotation(rng), random_vector(rng, 20.0)};
  // Two overlapping spheres moving apart.
  {
    const Mesh sphere = small_sphere();
    LinearMotion m;
    m.start.translation = Vec3(30, 0, 0);
    m.end_translation = Vec3(200, 0, 0);
    m.spin_axis = Vec3::UnitY();
    m.spin_angle = 0.7;
    const CcdQuery q = make_query(motion_in_frame(m, frame), frame);
    const std::unique_ptr<ccd::CcdMethod> method_owner = GetParam().make(sphere, sphere);
  ccd::CcdMethod& method = *method_owner;
    const CcdResult r = method.query(q);
    EXPECT_TRUE(r.collide);
    EXPECT_EQ(r.toc, 0.0);
    EXPECT_EQ(r.distance, 0.0);
    Tally tally;
    expect_correct_answer(sphere, sphere, CulledDistance(sphere, sphere), q, r, GetParam().detect_fraction, &tally);
  }
  // Two cubes face to face (distance exactly 0), and 0.5e-3 apart, sliding apart.
  for (double gap : {0.0, 0.5e-3}) {
    const Mesh cube = box_mesh(Vec3(25, 25, 25), 4);
    LinearMotion m;
    m.start.translation = Vec3(50.0 + gap, 0, 0);
    m.end_translation = Vec3(150, 40, 0);
    m.spin_axis = Vec3::UnitX();
    m.spin_angle = 0.3;
    const CcdQuery q = make_query(motion_in_frame(m, frame), frame);
    const std::unique_ptr<ccd::CcdMethod> method_owner = GetParam().make(cube, cube);
  ccd::CcdMethod& method = *method_owner;
    const CcdResult r = method.query(q);
    EXPECT_TRUE(r.collide) << "gap " << gap;
    EXPECT_EQ(r.toc, 0.0) << "gap " << gap;
    Tally tally;
    expect_correct_answer(cube, cube, CulledDistance(cube, cube), q, r, GetParam().detect_fraction, &tally);
  }
}

TEST_P(CcdMethodTest, CleanMisses) {
  std::mt19937 rng(34);
  // Paths far from each other.
  {
    const Mesh moving = small_torus(), fixed = small_sphere();
    LinearMotion m = random_shoot_motion(rng);
    const Vec3 side = m.linear_velocity().unitOrthogonal();
    m.start.translation += 200.0 * side;
    m.end_translation += 200.0 * side;
    const std::unique_ptr<ccd::CcdMethod> method_owner = GetParam().make(moving, fixed);
  ccd::CcdMethod& method = *method_owner;
    EXPECT_FALSE(method.query(make_query(m)).collide);
  }
  // A ball flying through the hole of a torus, spinning: the bounding spheres overlap
  // throughout the passage, the models never come within the threshold.
  const Mesh ball = sphere_mesh(12.0, 10, 16), ring = torus_mesh(35.0, 10.0, 24, 12);
  const CulledDistance distance(ball, ring);
  const std::unique_ptr<ccd::CcdMethod> method_owner = GetParam().make(ball, ring);
  ccd::CcdMethod& method = *method_owner;
  for (int i = 0; i < 5; ++i) {
    LinearMotion m;
    m.start = Pose{random_rotation(rng), Vec3(uniform(rng, -3, 3), uniform(rng, -3, 3), -120)};
    m.end_translation = Vec3(uniform(rng, -3, 3), uniform(rng, -3, 3), 120);
    m.spin_axis = random_unit_vector(rng);
    m.spin_angle = uniform(rng, 0, 2 * M_PI);
    const Pose frame{random_rotation(rng), random_vector(rng, 50.0)};
    const CcdQuery q = make_query(motion_in_frame(m, frame), frame);
    const MotionReference reference(distance, ball, q);
    ASSERT_EQ(reference.first_time_at_most(kThreshold).kind, Kind::none) << "test setup: the ball must miss";
    EXPECT_FALSE(method.query(q).collide) << describe(q);
  }
}

TEST_P(CcdMethodTest, NearMissJustAboveTheThreshold) {
  const CornerPair pair;
  const CulledDistance distance(pair.cube, pair.cube);
  const std::unique_ptr<ccd::CcdMethod> method_owner = GetParam().make(pair.cube, pair.cube);
  ccd::CcdMethod& method = *method_owner;
  std::mt19937 rng(35);
  for (double gap : {1.05e-3, 1.2e-3, 2e-3}) {
    for (double spin : {0.0, M_PI / 4}) {
      const Pose frame{random_rotation(rng), random_vector(rng, 30.0)};
      const CcdQuery q = pair.pass_over(gap, 150.0, spin, frame);
      const MotionReference reference(distance, pair.cube, q);
      // The reference certifies that the distance stays above the threshold ...
      ASSERT_EQ(reference.first_time_at_most(kThreshold).kind, Kind::none) << "gap " << gap << ": " << describe(q);
      // ... and that it does come near it (the test is a near miss).
      ASSERT_EQ(reference.first_time_at_most(gap + 1e-6).kind, Kind::found) << "gap " << gap;
      const CcdResult r = method.query(q);
      EXPECT_FALSE(r.collide) << "false contact at toc " << r.toc << " with distance " << r.distance << ", gap " << gap
                              << ": " << describe(q);
    }
  }
}

TEST_P(CcdMethodTest, NearHitClearlyBelowTheThreshold) {
  const CornerPair pair;
  const CulledDistance distance(pair.cube, pair.cube);
  const std::unique_ptr<ccd::CcdMethod> method_owner = GetParam().make(pair.cube, pair.cube);
  ccd::CcdMethod& method = *method_owner;
  std::mt19937 rng(36);
  Tally tally;
  for (double gap : {0.1e-3, 0.5e-3, 0.9e-3}) {
    for (double spin : {0.0, M_PI / 4}) {
      const Pose frame{random_rotation(rng), random_vector(rng, 30.0)};
      const CcdQuery q = pair.pass_over(gap, 150.0, spin, frame);
      const MotionReference reference(distance, pair.cube, q);
      ASSERT_EQ(reference.first_time_at_most(0.95 * kThreshold).kind, Kind::found) << "gap " << gap;
      const CcdResult r = method.query(q);
      EXPECT_TRUE(r.collide) << "missed contact, gap " << gap << ": " << describe(q);
      expect_correct_answer(pair.cube, pair.cube, distance, q, r, GetParam().detect_fraction, &tally);
    }
  }
  // Faces sliding past each other 0.5e-3 apart (many triangle pairs at the minimum).
  const Mesh cube = box_mesh(Vec3(25, 25, 25), 4);
  LinearMotion m;
  m.start.translation = Vec3(-120, 10, 50.0005);
  m.end_translation = Vec3(120, -10, 50.0005);
  m.spin_axis = Vec3::UnitZ();
  m.spin_angle = M_PI / 4;
  const CcdQuery q = make_query(m);
  const std::unique_ptr<ccd::CcdMethod> faces_owner = GetParam().make(cube, cube);
  ccd::CcdMethod& faces = *faces_owner;
  const CcdResult r = faces.query(q);
  EXPECT_TRUE(r.collide) << "missed contact of sliding faces";
  expect_correct_answer(cube, cube, CulledDistance(cube, cube), q, r, GetParam().detect_fraction, &tally);
}

TEST_P(CcdMethodTest, ContactAtTheVeryEnd) {
  const CornerPair pair;
  const CulledDistance distance(pair.cube, pair.cube);
  const std::unique_ptr<ccd::CcdMethod> method_owner = GetParam().make(pair.cube, pair.cube);
  ccd::CcdMethod& method = *method_owner;
  std::mt19937 rng(37);
  Tally tally;
  const Pose frame{random_rotation(rng), random_vector(rng, 30.0)};
  // Coming down to 0.5e-3 exactly at t = 1: contact in the last instants.
  const CcdQuery hit = pair.come_down(60.0, 0.5e-3, frame);
  const CcdResult r = method.query(hit);
  EXPECT_TRUE(r.collide);
  EXPECT_GT(r.toc, 0.99);
  expect_correct_answer(pair.cube, pair.cube, distance, hit, r, GetParam().detect_fraction, &tally);
  // Stopping 1.5e-3 short: no contact.
  const CcdQuery stop = pair.come_down(60.0, 1.5e-3, frame);
  EXPECT_EQ(MotionReference(distance, pair.cube, stop).first_time_at_most(kThreshold).kind, Kind::none);
  EXPECT_FALSE(method.query(stop).collide);
}

TEST_P(CcdMethodTest, ThinFeaturesMovingFastDoNotTunnel) {
  std::mt19937 rng(38);
  Tally tally;
  // A needle-thin triangle shot through a plate of two triangles, and a thin plate shot
  // past a ball: at t = 0, 0.1, ..., 1 they are apart, so sampling ten steps tunnels.
  Mesh needle;
  needle.vertices = {Vec3(-50, 0, 0), Vec3(50, 0, 0), Vec3(0, 0.01, 0)};
  needle.triangles = {{0, 1, 2}};
  Mesh plate;
  plate.vertices = {Vec3(-50, -50, 0), Vec3(50, -50, 0), Vec3(50, 50, 0), Vec3(-50, 50, 0)};
  plate.triangles = {{0, 1, 2}, {0, 2, 3}};
  const Mesh thin_box = box_mesh(Vec3(50, 50, 0.01), 4);
  const Mesh ball = sphere_mesh(5.0, 8, 12);
  struct Case {
    const Mesh* moving;
    const Mesh* fixed;
    double z0;
  };
  for (const Case& c : {Case{&needle, &plate, -155.0}, Case{&thin_box, &ball, -157.0}}) {
    for (int i = 0; i < 3; ++i) {
      LinearMotion m;
      m.start = Pose{Eigen::AngleAxisd(uniform(rng, 0.005, 0.02), random_unit_vector(rng)).toRotationMatrix(),
                     Vec3(uniform(rng, -3, 3), uniform(rng, -3, 3), c.z0)};
      m.end_translation = Vec3(uniform(rng, -3, 3), uniform(rng, -3, 3), c.z0 + 300.0);
      m.spin_axis = Vec3::UnitZ();
      m.spin_angle = uniform(rng, 0, M_PI);
      const Pose frame{random_rotation(rng), random_vector(rng, 30.0)};
      const CcdQuery q = make_query(motion_in_frame(m, frame), frame);
      for (int k = 0; k <= 10; ++k)
        ASSERT_GT(exhaustive_distance(*c.moving, q.moving.at(k / 10.0), *c.fixed, q.fixed).distance, kThreshold)
            << "test setup: ten time samples must all miss";
      const CulledDistance distance(*c.moving, *c.fixed);
      ASSERT_EQ(MotionReference(distance, *c.moving, q).first_time_at_most(0.0).kind, Kind::found)
          << "test setup: they must pass through each other";
      const std::unique_ptr<ccd::CcdMethod> method_owner = GetParam().make(*c.moving, *c.fixed);
  ccd::CcdMethod& method = *method_owner;
      const CcdResult r = method.query(q);
      EXPECT_TRUE(r.collide) << "tunnelled: " << describe(q);
      expect_correct_answer(*c.moving, *c.fixed, distance, q, r, GetParam().detect_fraction, &tally);
    }
  }
}

TEST_P(CcdMethodTest, NonManifoldSoup) {
  const Mesh soup = non_manifold_soup(), sphere = small_sphere();
  EXPECT_GE(soup.degenerate_triangle_count(), 3u);
  const Tally moving_soup = run_and_check(GetParam(), soup, sphere, shoot_queries(40, 50));
  log_tally("non-manifold soup moving", moving_soup);
  EXPECT_GT(moving_soup.contacts, 5);
  const Tally fixed_soup = run_and_check(GetParam(), sphere, soup, shoot_queries(41, 30));
  log_tally("non-manifold soup fixed", fixed_soup);
  EXPECT_GT(fixed_soup.contacts, 5);
}

TEST_P(CcdMethodTest, ReportsWorldPointsAndTheTrianglePair) {
  // The fixed model far from the world origin and turned: points in its own frame, or a
  // pair not realising the distance, fail expect_correct_answer's checks.
  const Mesh moving = small_torus(), fixed = small_soup();
  std::mt19937 rng(50);
  std::vector<CcdQuery> queries;
  for (int i = 0; i < 20; ++i) {
    const Pose frame{random_rotation(rng), Vec3(300, -200, 150) + random_vector(rng, 50.0)};
    queries.push_back(make_query(motion_in_frame(random_shoot_motion(rng, 150.0, 15.0), frame), frame));
  }
  const Tally t = run_and_check(GetParam(), moving, fixed, queries);
  EXPECT_GT(t.contacts, 10);
}

// ---------------------------------------------------------------- interface

TEST(RssCaInterface, OptionsFromSettings) {
  const RssCaOptions o = ccd::rssca_options({{"stage1", "off"},
                                             {"stage2", "0"},
                                             {"tracking", "false"},
                                             {"aging", "off"},
                                             {"exact_bound", "radius"},
                                             {"contact_margin", "0.5"},
                                             {"leaf_size", "4"},
                                             {"hierarchy_split", "area_heuristic"},
                                             {"upper_start", "0.25"}});
  EXPECT_FALSE(o.sphere_stage);
  EXPECT_FALSE(o.upper_stage);
  EXPECT_FALSE(o.front_tracking);
  EXPECT_FALSE(o.front_aging);
  EXPECT_EQ(o.exact_bound, ccd::ExactStepBound::model_radius);
  EXPECT_EQ(o.contact_margin, 0.5);
  EXPECT_EQ(o.bvh.max_leaf_triangles, 4);
  EXPECT_EQ(o.bvh.split, ccd::BvhOptions::Split::area_heuristic);
  EXPECT_EQ(RssCaOptions{}.bvh.split, ccd::BvhOptions::Split::longest_axis);  // PQP's, as the thesis
  EXPECT_EQ(o.upper_start, 0.25);
  EXPECT_EQ(ccd::rssca_options({{"exact_bound", "directional"}}).exact_bound, ccd::ExactStepBound::directional);
  EXPECT_THROW(ccd::rssca_options({{"no_such_key", "1"}}), std::invalid_argument);
  EXPECT_THROW(ccd::rssca_options({{"stage1", "maybe"}}), std::invalid_argument);
  EXPECT_THROW(ccd::rssca_options({{"contact_margin", "1.5"}}), std::invalid_argument);
  EXPECT_THROW(ccd::rssca_options({{"leaf_size", "2x"}}), std::invalid_argument);
}

TEST(RssCaInterface, RejectsABadThresholdAndReportsGivingUp) {
  const Mesh torus = small_torus();
  RssCa method(torus, torus);
  CcdQuery q = shoot_queries(60, 1).front();
  q.threshold = 0.0;
  EXPECT_THROW(method.query(q), std::invalid_argument);
  q.threshold = NAN;
  EXPECT_THROW(method.query(q), std::invalid_argument);
  // Too few iterations allowed: the query says it gave up instead of answering.
  RssCaOptions few;
  few.max_iterations = 2;
  few.sphere_stage = false;
  RssCa limited(torus, torus, few);
  CcdQuery hit = shoot_queries(61, 1).front();
  hit.moving.end_translation = hit.fixed.translation;  // straight at the fixed model
  hit.moving.start.translation = hit.fixed.translation + Vec3(150, 0, 0);
  const CcdResult r = limited.query(hit);
  EXPECT_EQ(r.status, ccd::QueryStatus::iteration_limit);
  EXPECT_LE(r.stats.total_iterations(), 2);
  EXPECT_GT(limited.memory_bytes(), 0u);
}

TEST(RssCaTocInterface, OptionsFromSettings) {
  const RssCaTocOptions o = ccd::rssca_toc_options({{"stage1", "off"},
                                                    {"directional", "0"},
                                                    {"center_bound", "false"},
                                                    {"long_axes", "off"},
                                                    {"origin_line", "on"},
                                                    {"origin_support", "off"},
                                                    {"exact_rss", "on"},
                                                    {"plane_bound", "off"},
                                                    {"leaf_vertices", "off"},
                                                    {"hull_bound", "off"},
                                                    {"hull_descent", "off"},
                                                    {"hull_corners", "off"},
                                                    {"hull_vertices", "64"},
                                                    {"split_by_reach", "off"},
                                                    {"breadth_ratio", "2.5"},
                                                    {"step_aging", "off"},
                                                    {"memory_budget", "80"},
                                                    {"memory_floor", "1024"},
                                                    {"split_ratio", "0.5"},
                                                    {"split_by_breadth", "off"},
                                                    {"contact_margin", "0.99"},
                                                    {"leaf_size", "4"},
                                                    {"hierarchy_split", "longest_axis"},
                                                    {"max_evaluations", "1000"}});
  EXPECT_FALSE(o.sphere_stage);
  EXPECT_FALSE(o.directional);
  EXPECT_FALSE(o.center_bound);
  EXPECT_FALSE(o.long_axes);
  EXPECT_TRUE(o.origin_line);
  EXPECT_FALSE(o.origin_support);
  EXPECT_TRUE(o.exact_rss);
  EXPECT_FALSE(o.plane_bound);
  EXPECT_FALSE(o.leaf_vertices);
  EXPECT_FALSE(o.hull_bound);
  EXPECT_FALSE(o.hull_descent);
  EXPECT_FALSE(o.hull_corners);
  EXPECT_EQ(o.hull_vertices, 64);
  EXPECT_FALSE(o.split_by_reach);
  EXPECT_EQ(o.breadth_ratio, 2.5);
  EXPECT_FALSE(o.step_aging);
  EXPECT_EQ(o.memory_budget, 80.0);
  EXPECT_EQ(o.memory_floor, 1024.0);
  EXPECT_EQ(o.split_ratio, 0.5);
  EXPECT_FALSE(o.split_by_breadth);
  EXPECT_EQ(o.contact_margin, 0.99);
  EXPECT_EQ(o.bvh.max_leaf_triangles, 4);
  EXPECT_EQ(o.bvh.split, ccd::BvhOptions::Split::longest_axis);
  EXPECT_EQ(o.max_evaluations, 1000);
  EXPECT_EQ(RssCaTocOptions{}.bvh.split, ccd::BvhOptions::Split::area_heuristic);
  EXPECT_THROW(ccd::rssca_toc_options({{"hierarchy_split", "widest"}}), std::invalid_argument);
  EXPECT_THROW(ccd::rssca_toc_options({{"no_such_key", "1"}}), std::invalid_argument);
  EXPECT_THROW(ccd::rssca_toc_options({{"split_ratio", "-1"}}), std::invalid_argument);
  EXPECT_THROW(ccd::rssca_toc_options({{"contact_margin", "1"}}), std::invalid_argument);
  EXPECT_THROW(ccd::rssca_toc_options({{"hull_vertices", "3"}}), std::invalid_argument);
  EXPECT_THROW(ccd::rssca_toc_options({{"breadth_ratio", "-1"}}), std::invalid_argument);
}

TEST(RssCaTocInterface, HullBoundIsCorrectAndUsed) {
  // With hulls on nodes of 5 triangles and more, on two smooth meshes whose small nodes have
  // few vertices: every answer correct against the reference, and GJK decides some of the
  // pairs the volumes would split, so the pair evaluations differ from the bound's off.
  const Mesh moving = small_torus(), fixed = small_sphere();
  RssCaTocOptions with_hulls, without;
  with_hulls.hull_vertices = 8;
  without.hull_bound = false;
  const std::vector<CcdQuery> queries = shoot_queries(21, 60);
  const Tally t = run_and_check(rssca_toc_with("toc_hull_vertices_8", with_hulls), moving, fixed, queries);
  log_tally("torus against sphere, hull_vertices 8", t);
  EXPECT_GT(t.contacts, 5);
  ccd::RssCaToc a(moving, fixed, with_hulls), b(moving, fixed, without);
  int differ = 0;
  for (const CcdQuery& q : queries) differ += a.query(q).stats.bv_tests != b.query(q).stats.bv_tests;
  EXPECT_GT(differ, 0) << "the hull bound never changed a query's work";
  // In the descent below a pair taken again as well, or only on that pair: both correct, and
  // the descent's tests change some query's work.
  RssCaTocOptions taken_only = with_hulls;
  taken_only.hull_descent = false;
  const Tally u = run_and_check(rssca_toc_with("toc_hull_vertices_8_no_descent", taken_only), moving, fixed, queries);
  log_tally("torus against sphere, hull_vertices 8, hull_descent off", u);
  ccd::RssCaToc c(moving, fixed, taken_only);
  differ = 0;
  for (const CcdQuery& q : queries) differ += a.query(q).stats.bv_tests != c.query(q).stats.bv_tests;
  EXPECT_GT(differ, 0) << "the hull bound in the descent never changed a query's work";
}

TEST(RssCaTocInterface, HullCornersAreCorrectAndUsed) {
  // Hulls kept on nodes of 13 triangles and more, corners on nodes of 4 triangles or fewer
  // (12 corners, half of 24): every answer correct against the reference with the corners
  // and without, and the corners decide some pairs, so the pair evaluations differ.
  const Mesh moving = small_torus(), fixed = small_sphere();
  RssCaTocOptions with_corners, without;
  with_corners.hull_vertices = 24;
  without = with_corners;
  without.hull_corners = false;
  const std::vector<CcdQuery> queries = shoot_queries(23, 60);
  const Tally t = run_and_check(rssca_toc_with("toc_hull_vertices_24", with_corners), moving, fixed, queries);
  log_tally("torus against sphere, hull_vertices 24", t);
  EXPECT_GT(t.contacts, 5);
  const Tally u = run_and_check(rssca_toc_with("toc_hull_vertices_24_no_corners", without), moving, fixed, queries);
  log_tally("torus against sphere, hull_vertices 24, hull_corners off", u);
  ccd::RssCaToc a(moving, fixed, with_corners), b(moving, fixed, without);
  int differ = 0;
  for (const CcdQuery& q : queries) differ += a.query(q).stats.bv_tests != b.query(q).stats.bv_tests;
  EXPECT_GT(differ, 0) << "the corners never changed a query's work";
}

// A setting of RSS-CA-ToC against another on `queries` of `mesh` against itself, each named
// by what it does (`with`, `without`): every answer of both correct against the reference,
// a few contacts among them, and `with` evaluating fewer pairs over all the queries.
void expect_correct_and_fewer_evaluations(const std::string& shapes, const Mesh& mesh,
                                          const std::vector<CcdQuery>& queries, const char* with_name,
                                          const std::string& with, const RssCaTocOptions& with_options,
                                          const char* without_name, const std::string& without,
                                          const RssCaTocOptions& without_options) {
  const Tally with_tally = run_and_check(rssca_toc_with(with_name, with_options), mesh, mesh, queries);
  const Tally without_tally = run_and_check(rssca_toc_with(without_name, without_options), mesh, mesh, queries);
  log_tally(shapes + ", " + with, with_tally);
  log_tally(shapes + ", " + without, without_tally);
  EXPECT_GT(with_tally.contacts, 5);
  ccd::RssCaToc a(mesh, mesh, with_options), b(mesh, mesh, without_options);
  std::int64_t work_with = 0, work_without = 0;
  for (const CcdQuery& q : queries) {
    const ccd::QueryStats sa = a.query(q).stats, sb = b.query(q).stats;
    work_with += sa.bv_tests + sa.tri_tests;
    work_without += sb.bv_tests + sb.tri_tests;
  }
  EXPECT_LT(work_with, work_without) << with << " evaluated no fewer pairs than " << without;
  std::cout << "[ work     ] pair evaluations: " << work_with << " " << with << ", " << work_without << " "
            << without << "\n";
}

TEST(RssCaTocInterface, SplitByBreadthIsCorrectAndSparesSlivers) {
  // Two shafts of sliver triangles, each as long as the model, shot at each other: by their
  // bounding spheres, bands of slivers that cross are split down to their triangles where
  // they come within a hundredth of their length.
  RssCaTocOptions by_sphere;
  by_sphere.split_by_breadth = false;
  expect_correct_and_fewer_evaluations("shaft against shaft", normalized(sliver_cylinder(5.0, 100.0, 48)),  // 96 triangles
                                       shoot_queries(31, 60), "toc_split_by_breadth", "split by breadth", {},
                                       "toc_no_split_by_breadth", "split by bounding sphere", by_sphere);
}

TEST(RssCaTocInterface, BreadthRatioIsCorrectAndSparesSliverRods) {
  // Two thin rods of sliver triangles, each as long as the model, shot at each other at
  // shoot-4's fast spin: by the reach alone, a rod's narrow bands seen edge-on are split
  // down to single slivers, each then stepped against a whole broad band of the other rod.
  RssCaTocOptions reach_alone;
  reach_alone.breadth_ratio = 0.0;
  expect_correct_and_fewer_evaluations("rod against rod", normalized(sliver_cylinder(2.0, 100.0, 80)),  // 160 triangles
                                       shoot_queries(37, 30, 3.0), "toc_breadth_ratio",
                                       "the broader node split beyond the ratio", {}, "toc_no_breadth_ratio",
                                       "the reach alone", reach_alone);
}

TEST(RssCaTocInterface, MemoryBudgetRestartsTheSearch) {
  // A budget that leaves room for 16 waiting pairs: the search restarts from the root
  // instead of growing the heap past it between times (its answers checked by
  // Options/TechniqueOff). One time's descent may still push past it: what a cell holds
  // is measured by the benchmarks, not promised here.
  const Mesh moving = small_torus(), fixed = small_soup();
  RssCaTocOptions tiny, unbounded;
  tiny.memory_budget = 1e-9;
  tiny.memory_floor = 0.0;
  unbounded.memory_budget = 0.0;
  ccd::RssCaToc a(moving, fixed, tiny), b(moving, fixed, unbounded);
  int same = 0, contacts = 0;
  for (const CcdQuery& q : shoot_queries(20, 40)) {
    const CcdResult ra = a.query(q), rb = b.query(q);
    contacts += rb.collide;
    same += ra.stats.bv_tests == rb.stats.bv_tests;
  }
  EXPECT_GT(contacts, 5);
  EXPECT_LT(same, 40) << "no query restarted: the budget was never reached";
}

TEST(RssCaTocInterface, MemoryFloorSparesASmallModelTheRestarts) {
  // A 12-triangle box's budget at 120 bytes a triangle is less than its hierarchy: without
  // the floor the heap would have room for 16 pairs and the search would restart.
  const Mesh box = box_mesh(Vec3(20, 20, 20), 1);
  RssCaTocOptions unbounded, floored, no_floor;
  unbounded.memory_budget = 0.0;
  floored.memory_budget = no_floor.memory_budget = 120.0;
  no_floor.memory_floor = 0.0;
  ccd::RssCaToc with_floor(box, box, floored), a(box, box, no_floor), b(box, box, unbounded);
  int same_floored = 0, same_no_floor = 0, contacts = 0, queries = 0;
  for (const CcdQuery& q : shoot_queries(30, 40)) {
    const CcdResult r = b.query(q);
    contacts += r.collide;
    ++queries;
    same_floored += with_floor.query(q).stats.bv_tests == r.stats.bv_tests;
    same_no_floor += a.query(q).stats.bv_tests == r.stats.bv_tests;
  }
  EXPECT_GT(contacts, 5);
  EXPECT_EQ(same_floored, queries);
  EXPECT_LT(same_no_floor, queries) << "the box never filled 16 pairs: the test shows nothing";
}

TEST(RssCaTocInterface, RejectsABadThresholdAndReportsGivingUp) {
  const Mesh torus = small_torus();
  RssCaToc method(torus, torus);
  CcdQuery q = shoot_queries(60, 1).front();
  q.threshold = -1.0;
  EXPECT_THROW(method.query(q), std::invalid_argument);
  RssCaTocOptions few;
  few.max_evaluations = 3;
  RssCaToc limited(torus, torus, few);
  CcdQuery hit = shoot_queries(61, 1).front();
  hit.moving.end_translation = hit.fixed.translation;
  hit.moving.start.translation = hit.fixed.translation + Vec3(150, 0, 0);
  const CcdResult r = limited.query(hit);
  EXPECT_EQ(r.status, ccd::QueryStatus::iteration_limit);
  EXPECT_FALSE(r.collide);
  EXPECT_LE(r.stats.bv_tests + r.stats.tri_tests, 3);
}
