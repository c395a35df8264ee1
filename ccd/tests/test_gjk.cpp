// GJK against brute force: the distance of two hulls from the exhaustive distance of
// their boundary triangles (zero when one holds a vertex of the other).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "ccd/motion.h"
#include "ccd/triangle_distance.h"
#include "ccd/convex_hull.h"
#include "ccd/gjk_distance.h"

namespace {

using ccd::Vec3;

struct Cloud {
  std::vector<Vec3> points;
  ccd::ConvexHull hull;
  std::vector<Vec3> vertices;  // the hull's vertices, what GJK gets
};

Cloud random_cloud(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> n(4, 40);
  Cloud c;
  const Vec3 scale(0.2 + std::abs(u(rng)), 0.2 + std::abs(u(rng)), 0.2 + std::abs(u(rng)));
  for (int i = n(rng); i > 0; --i) c.points.push_back(Vec3(u(rng), u(rng), u(rng)).cwiseProduct(scale));
  c.hull = ccd::convex_hull(c.points);
  for (std::int32_t v : c.hull.vertices) c.vertices.push_back(c.points[v]);
  return c;
}

bool inside(const Cloud& c, const Vec3& x) {
  Vec3 centre = Vec3::Zero();
  for (const Vec3& v : c.vertices) centre += v;
  centre /= static_cast<double>(c.vertices.size());
  for (const auto& f : c.hull.facets) {
    const Vec3 &a = c.points[f[0]], n = (c.points[f[1]] - a).cross(c.points[f[2]] - a);
    if (n.dot(x - a) * n.dot(centre - a) < 0.0) return false;
  }
  return true;
}

double brute_distance(const Cloud& a, const ccd::Pose& pose, const Cloud& b) {
  std::vector<Vec3> moved;
  for (const Vec3& p : a.points) moved.push_back(pose.apply(p));
  for (const Vec3& v : a.vertices)
    if (inside(b, pose.apply(v))) return 0.0;
  const ccd::Pose back = pose.inverse();
  for (const Vec3& v : b.vertices)
    if (inside(a, back.apply(v))) return 0.0;
  double best = INFINITY;
  for (const auto& fa : a.hull.facets)
    for (const auto& fb : b.hull.facets) {
      const ccd::Triangle ta{{moved[fa[0]], moved[fa[1]], moved[fa[2]]}};
      const ccd::Triangle tb{{b.points[fb[0]], b.points[fb[1]], b.points[fb[2]]}};
      best = std::min(best, ccd::triangle_distance(ta, tb).distance);
    }
  return best;
}

ccd::Pose random_pose(std::mt19937& rng, double offset) {
  std::normal_distribution<double> g;
  ccd::Pose p;
  p.rotation = ccd::Quat(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  p.translation = Vec3(g(rng), g(rng), g(rng)).normalized() * offset;
  return p;
}

// Checks one answer: a lower bound within the tolerance, and the half-spaces along n.
void expect_valid(const ccd::GjkResult& r, const Cloud& a, const ccd::Pose& pose, const Cloud& b, double tol) {
  const double exact = brute_distance(a, pose, b);
  EXPECT_LE(r.lower_bound, exact + 1e-9);
  EXPECT_GE(r.lower_bound, exact - tol - 2e-3 * exact);
  EXPECT_NEAR(r.normal.norm(), 1.0, 1e-9);
  double max_a = -INFINITY, min_b = INFINITY;
  for (const Vec3& v : a.vertices) max_a = std::max(max_a, pose.apply(v).dot(r.normal));
  for (const Vec3& v : b.vertices) min_b = std::min(min_b, v.dot(r.normal));
  if (r.lower_bound > 0.0) {  // no half-spaces for overlap
    EXPECT_GE(min_b - max_a, r.lower_bound - 1e-9);
  }
}

TEST(Gjk, MatchesBruteForceAndWarmStartsFromTheLastSimplex) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> offset(0.0, 4.0);
  const double tol = 1e-6;
  long cold_iterations = 0, warm_iterations = 0;
  int separated = 0, overlapping = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Cloud a = random_cloud(rng), b = random_cloud(rng);
    ASSERT_TRUE(a.hull.full_dimensional && b.hull.full_dimensional);
    ccd::Pose pose = random_pose(rng, offset(rng));
    const ccd::ConvexVertices va{a.vertices.data(), static_cast<std::int32_t>(a.vertices.size())};
    const ccd::ConvexVertices vb{b.vertices.data(), static_cast<std::int32_t>(b.vertices.size())};
    ccd::GjkSimplex simplex;
    const ccd::GjkResult cold = ccd::gjk_distance(va, pose.rotation, pose.translation, vb, simplex, Vec3::UnitX(), tol);
    expect_valid(cold, a, pose, b, tol);
    (cold.lower_bound > 0.0 ? separated : overlapping)++;
    // A small motion, as between two CA iterations: the warm start from the simplex.
    const ccd::Pose nudge = random_pose(rng, 0.01);
    pose.rotation = Eigen::AngleAxisd(0.01, nudge.rotation.col(0)).toRotationMatrix() * pose.rotation;
    pose.translation += nudge.translation;
    ccd::GjkSimplex fresh;
    cold_iterations += ccd::gjk_distance(va, pose.rotation, pose.translation, vb, fresh, Vec3::UnitX(), tol).iterations;
    const ccd::GjkResult warm = ccd::gjk_distance(va, pose.rotation, pose.translation, vb, simplex, Vec3::UnitX(), tol);
    expect_valid(warm, a, pose, b, tol);
    warm_iterations += warm.iterations;
  }
  EXPECT_GT(separated, 50);
  EXPECT_GT(overlapping, 10);
  EXPECT_LT(warm_iterations, cold_iterations);
}

TEST(Gjk, StopsWhenTheBoundsDecideAgainstAValueOverIndexedSets) {
  // The hull bound's use: sets picked from a larger vertex array by index (repeats and
  // all), and a stop once the distance is known to be above or at most a value. The answer
  // stays a lower bound with its half-spaces, and decides the comparison it was asked.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> offset(0.0, 4.0), fraction(0.2, 1.5);
  int above = 0, at_most = 0;
  long decided_iterations = 0, full_iterations = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Cloud a = random_cloud(rng), b = random_cloud(rng);
    const ccd::Pose pose = random_pose(rng, offset(rng));
    // Each hull vertex listed twice, out of order, as indices into the cloud's points.
    std::vector<std::int32_t> ia, ib;
    for (int pass = 0; pass < 2; ++pass) {
      ia.insert(ia.end(), a.hull.vertices.rbegin(), a.hull.vertices.rend());
      ib.insert(ib.end(), b.hull.vertices.begin(), b.hull.vertices.end());
    }
    const ccd::ConvexVertices va{a.points.data(), static_cast<std::int32_t>(ia.size()), nullptr, nullptr, ia.data()};
    const ccd::ConvexVertices vb{b.points.data(), static_cast<std::int32_t>(ib.size()), nullptr, nullptr, ib.data()};
    const double exact = brute_distance(a, pose, b);
    const double value = fraction(rng) * exact;
    ccd::GjkSimplex s1, s2;
    const ccd::GjkResult decided =
        ccd::gjk_distance(va, pose.rotation, pose.translation, vb, s1, Vec3::UnitX(), 0.25 * value, value);
    const ccd::GjkResult full = ccd::gjk_distance(va, pose.rotation, pose.translation, vb, s2, Vec3::UnitX(), 1e-9);
    expect_valid(decided, a, pose, b, INFINITY);  // a lower bound with its half-spaces, however loose
    expect_valid(full, a, pose, b, 1e-9);
    decided_iterations += decided.iterations;
    full_iterations += full.iterations;
    if (decided.lower_bound > value) {
      ++above;
    } else if (exact > value * (1.0 + 1e-9)) {
      // Not shown above: GJK stopped by its own gap, a quarter of the value, or 1e-3.
      EXPECT_LE(exact - decided.lower_bound, 0.25 * value + 1e-3 * exact + 1e-9);
    } else {
      ++at_most;
    }
  }
  EXPECT_GT(above, 50);
  EXPECT_GT(at_most, 50);
  EXPECT_LT(decided_iterations, full_iterations);
}

TEST(Gjk, TheGuessSlabDecidesBeforeAnyIteration) {
  // A guess along which the hulls are already more than the value apart decides without an
  // iteration, with the gap along the guess as its bound; any other guess still gives a
  // valid bound. The gap is found here by scanning every vertex.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> offset(2.0, 6.0), fraction(0.05, 1.0);
  std::normal_distribution<double> g;
  int decided_by_guess = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Cloud a = random_cloud(rng), b = random_cloud(rng);
    const ccd::Pose pose = random_pose(rng, offset(rng));
    const ccd::ConvexVertices va{a.vertices.data(), static_cast<std::int32_t>(a.vertices.size())};
    const ccd::ConvexVertices vb{b.vertices.data(), static_cast<std::int32_t>(b.vertices.size())};
    // Half the trials guess the line between the centres, half a random direction.
    const Vec3 guess = trial % 2 == 0 ? Vec3(pose.translation) : Vec3(g(rng), g(rng), g(rng));
    const Vec3 n = guess.normalized();
    double max_a = -INFINITY, min_b = INFINITY;
    for (const Vec3& v : a.vertices) max_a = std::max(max_a, pose.apply(v).dot(n));
    for (const Vec3& v : b.vertices) min_b = std::min(min_b, v.dot(n));
    const double gap = min_b - max_a;
    const double value = fraction(rng) * std::max(gap, 0.1);
    ccd::GjkSimplex s;
    const ccd::GjkResult r = ccd::gjk_distance(va, pose.rotation, pose.translation, vb, s, guess, 0.25 * value, value);
    expect_valid(r, a, pose, b, INFINITY);
    if (gap > value) {
      ++decided_by_guess;
      EXPECT_EQ(r.iterations, 0);
      EXPECT_NEAR(r.lower_bound, gap, 1e-12);
      EXPECT_NEAR(r.normal.dot(n), 1.0, 1e-12);
    }
  }
  EXPECT_GT(decided_by_guess, 50);
}

TEST(Gjk, FlatAndTinySetsKeepEveryDistinctPoint) {
  const std::vector<Vec3> square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}, {1, 0, 0}};
  const ccd::ConvexHull flat = ccd::convex_hull(square);
  EXPECT_FALSE(flat.full_dimensional);
  EXPECT_EQ(flat.vertices.size(), 5u);
  const std::vector<Vec3> segment{{0, 0, 0}, {1, 2, 3}};
  EXPECT_EQ(ccd::convex_hull(segment).vertices.size(), 2u);
  // GJK on the flat square against a point above its middle.
  const Vec3 apex(0.5, 0.5, 2.0);
  std::vector<Vec3> sq;
  for (std::int32_t i : flat.vertices) sq.push_back(square[i]);
  ccd::GjkSimplex s;
  const ccd::GjkResult r = ccd::gjk_distance({sq.data(), static_cast<std::int32_t>(sq.size())}, ccd::Mat3::Identity(),
                                               Vec3::Zero(), {&apex, 1}, s, Vec3::UnitX(), 1e-9);
  EXPECT_NEAR(r.lower_bound, 2.0, 1e-6);
  EXPECT_NEAR(r.normal.z(), 1.0, 1e-6);
}

}  // namespace
