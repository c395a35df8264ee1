// Segment, triangle and rectangle (RSS) distances against dense point sampling, on random
// and degenerate inputs, and the RSS fit's containment promise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ccd/rss.h"
#include "ccd/segment_distance.h"
#include "ccd/triangle_distance.h"
#include "test_support.h"
#include "../src/node_pair_bound.h"  // internal: the slab bounds of the searches

using namespace ccd_test;
using ccd::ClosestPoints;
using ccd::Rss;

namespace {

// Rounding slack for shapes of size ~10: the methods are exact up to a few ulps.
constexpr double kEps = 1e-10;

// Applies a pose to a triangle, to put hand-made configurations in a random frame.
Triangle moved(const Triangle& t, const Pose& pose) {
  return Triangle{{pose.apply(t.v[0]), pose.apply(t.v[1]), pose.apply(t.v[2])}};
}

// The distance must be realised by its points, and must lie between the sampled minimum
// and the sampled minimum less the sampling resolution.
void expect_triangle_distance_matches_sampling(const Triangle& a, const Triangle& b, int n = 40) {
  const ClosestPoints c = ccd::triangle_distance(a, b);
  const double sampled = sampled_min_distance(triangle_samples(a, n), triangle_samples(b, n));
  const double resolution = triangle_sample_resolution(a, n) + triangle_sample_resolution(b, n);
  EXPECT_LE(c.distance, sampled + kEps);
  EXPECT_GE(c.distance, sampled - resolution - kEps);
  EXPECT_GE(c.distance, 0.0);
  EXPECT_NEAR((c.point_a - c.point_b).norm(), c.distance, kEps);
  EXPECT_LE(point_triangle_distance(c.point_a, a), kEps) << "point_a is not on triangle a";
  EXPECT_LE(point_triangle_distance(c.point_b, b), kEps) << "point_b is not on triangle b";
}

void expect_segment_distance_matches_sampling(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  constexpr int n = 600;
  const ClosestPoints c = ccd::segment_distance(p0, p1, q0, q1);
  const double sampled = sampled_min_distance(segment_samples(p0, p1, n), segment_samples(q0, q1, n));
  const double resolution = 0.5 * ((p1 - p0).norm() + (q1 - q0).norm()) / (n - 1);
  EXPECT_LE(c.distance, sampled + kEps);
  EXPECT_GE(c.distance, sampled - resolution - kEps);
  EXPECT_NEAR((c.point_a - c.point_b).norm(), c.distance, kEps);
  EXPECT_LE((closest_point_on_segment(c.point_a, p0, p1) - c.point_a).norm(), kEps) << "point_a is off segment p";
  EXPECT_LE((closest_point_on_segment(c.point_b, q0, q1) - c.point_b).norm(), kEps) << "point_b is off segment q";
}

Rss random_rss(std::mt19937& rng, const Vec3& center, double size, double max_radius) {
  Rss r;
  r.axes = random_rotation(rng);
  r.length[0] = uniform(rng, 0.0, size);
  r.length[1] = uniform(rng, 0.0, size);
  // Some rectangles collapse to segments or points.
  if (uniform(rng, 0, 1) < 0.1) r.length[0] = 0.0;
  if (uniform(rng, 0, 1) < 0.1) r.length[1] = 0.0;
  r.corner = center - 0.5 * (r.length[0] * r.axes.col(0) + r.length[1] * r.axes.col(1));
  r.radius = uniform(rng, 0.0, max_radius);
  return r;
}

// A rectangle in a given frame: the corner and edges as given, axes from the frame.
Rss rectangle(const Pose& frame, const Vec3& corner_local, double l0, double l1, double radius = 0.0) {
  Rss r;
  r.axes = frame.rotation;
  r.corner = frame.apply(corner_local);
  r.length[0] = l0;
  r.length[1] = l1;
  r.radius = radius;
  return r;
}

void expect_rectangle_distance_matches_sampling(const Rss& a, const Rss& b, int n = 40) {
  const ClosestPoints c = ccd::rectangle_distance(a, b);
  const double sampled = sampled_min_distance(rectangle_samples(a, n), rectangle_samples(b, n));
  const double resolution = rectangle_sample_resolution(a, n) + rectangle_sample_resolution(b, n);
  EXPECT_LE(c.distance, sampled + kEps);
  EXPECT_GE(c.distance, sampled - resolution - kEps);
  EXPECT_NEAR((c.point_a - c.point_b).norm(), c.distance, kEps);
  EXPECT_LE(point_rectangle_distance(c.point_a, a), kEps) << "point_a is not on rectangle a";
  EXPECT_LE(point_rectangle_distance(c.point_b, b), kEps) << "point_b is not on rectangle b";
}

}  // namespace

// ---------------------------------------------------------------- segments

TEST(SegmentDistance, RandomSegmentsMatchSampling) {
  std::mt19937 rng(101);
  for (int i = 0; i < 300; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const double spread = uniform(rng, 0.0, 4.0);
    const Vec3 p0 = random_vector(rng, 2.0), p1 = random_vector(rng, 2.0);
    const Vec3 q0 = random_vector(rng, 2.0) + random_vector(rng, spread), q1 = random_vector(rng, 2.0);
    expect_segment_distance_matches_sampling(p0, p1, q0, q1);
  }
}

TEST(SegmentDistance, ParallelSegmentsAtKnownOffset) {
  std::mt19937 rng(102);
  for (int i = 0; i < 50; ++i) {
    const Pose frame = random_pose(rng, 5.0);
    const double offset = uniform(rng, 0.0, 2.0);
    // Overlapping in x: the distance is the offset; shifted past each other: a corner gap.
    const double shift = uniform(rng, -4.0, 4.0);
    const Vec3 p0 = frame.apply(Vec3(0, 0, 0)), p1 = frame.apply(Vec3(2, 0, 0));
    const Vec3 q0 = frame.apply(Vec3(shift, offset, 0)), q1 = frame.apply(Vec3(shift + 1.5, offset, 0));
    const double x_gap = std::max({0.0, shift - 2.0, -(shift + 1.5)});
    const ClosestPoints c = ccd::segment_distance(p0, p1, q0, q1);
    EXPECT_NEAR(c.distance, std::hypot(offset, x_gap), kEps) << "shift " << shift << " offset " << offset;
    expect_segment_distance_matches_sampling(p0, p1, q0, q1);
    // Collinear (offset 0) and antiparallel.
    expect_segment_distance_matches_sampling(p0, p1, frame.apply(Vec3(shift + 1.5, 0, 0)),
                                             frame.apply(Vec3(shift, 0, 0)));
  }
}

TEST(SegmentDistance, CrossingAndTouchingSegmentsAreAtZero) {
  std::mt19937 rng(103);
  for (int i = 0; i < 50; ++i) {
    const Vec3 common = random_vector(rng, 3.0);
    const Vec3 u = random_unit_vector(rng), w = random_unit_vector(rng);
    // Crossing at interior points of both.
    ClosestPoints c = ccd::segment_distance(common - 0.7 * u, common + 1.3 * u, common - 0.4 * w, common + 0.9 * w);
    EXPECT_NEAR(c.distance, 0.0, kEps);
    EXPECT_NEAR((c.point_a - common).norm(), 0.0, 1e-8);
    // An endpoint touching the other's interior.
    c = ccd::segment_distance(common, common + u, common - 0.5 * w, common + 0.5 * w);
    EXPECT_NEAR(c.distance, 0.0, kEps);
    // Shared endpoint.
    c = ccd::segment_distance(common, common + u, common + w, common);
    EXPECT_EQ(c.distance, 0.0);
  }
}

TEST(SegmentDistance, PointsAndZeroLengthSegments) {
  std::mt19937 rng(104);
  for (int i = 0; i < 100; ++i) {
    const Vec3 p = random_vector(rng, 2.0), q0 = random_vector(rng, 2.0), q1 = random_vector(rng, 2.0);
    ClosestPoints c = ccd::segment_distance(p, p, q0, q1);
    EXPECT_NEAR(c.distance, (closest_point_on_segment(p, q0, q1) - p).norm(), kEps);
    c = ccd::segment_distance(q0, q1, p, p);
    EXPECT_NEAR(c.distance, (closest_point_on_segment(p, q0, q1) - p).norm(), kEps);
    c = ccd::segment_distance(p, p, q0, q0);
    EXPECT_NEAR(c.distance, (p - q0).norm(), kEps);
    expect_segment_distance_matches_sampling(p, p, q0, q1);
  }
}

// ---------------------------------------------------------------- triangles

TEST(TriangleDistance, RandomTrianglesMatchSampling) {
  std::mt19937 rng(201);
  int intersecting = 0;
  for (int i = 0; i < 200; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const Triangle a = random_triangle(rng, Vec3::Zero(), 2.0);
    // From overlapping to well apart.
    const Triangle b = random_triangle(rng, random_vector(rng, uniform(rng, 0.0, 4.0)), 2.0);
    if (ccd::triangle_distance(a, b).distance == 0.0) ++intersecting;
    expect_triangle_distance_matches_sampling(a, b);
  }
  EXPECT_GT(intersecting, 5) << "the random cases should include intersecting pairs";
}

TEST(TrianglePlaneBound, IsASlabBelowTheExactDistance) {
  // RSS-CA-ToC's cheap bound for a close triangle pair: never above the exact distance,
  // and a true slab: every vertex of a on its near side, every vertex of b beyond it.
  std::mt19937 rng(202);
  int separated = 0, tight = 0;
  for (int i = 0; i < 400; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const Triangle a = random_triangle(rng, Vec3::Zero(), 2.0);
    const Triangle b = i % 4 == 0 ? moved(a, Pose{Mat3::Identity(), random_vector(rng, uniform(rng, 0.0, 3.0))})
                                  : random_triangle(rng, random_vector(rng, uniform(rng, 0.0, 4.0)), 2.0);
    const Vec3 center = (a.v[0] + a.v[1] + a.v[2]) / 3.0;
    const ccd::SlabBound bound = ccd::triangle_plane_bound(a, b, center);
    const double exact = ccd::triangle_distance(a, b).distance;
    ASSERT_LE(bound.distance, exact + 1e-12);
    if (bound.distance <= 0.0) continue;
    ++separated;
    if (bound.distance > exact - 1e-9) ++tight;
    const Vec3& n = bound.normal;
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    double max_a = -INFINITY, min_b = INFINITY;
    for (int k = 0; k < 3; ++k) max_a = std::max(max_a, n.dot(a.v[k])), min_b = std::min(min_b, n.dot(b.v[k]));
    EXPECT_GE(min_b - max_a, bound.distance - 1e-12);
  }
  EXPECT_GT(separated, 100);
  EXPECT_GT(tight, 20) << "parallel copies are separated by their planes exactly";
}

TEST(TriangleDistance, DisjointTrianglesAreAtTheirNearestEdgeOrVertexCandidate) {
  // Two triangles on either side of a plane are closest at a pair of edges or at a vertex
  // over the other's face: the distance must be the least of those fifteen candidates,
  // each computed here on its own (segment_distance, the nearest point of a triangle),
  // whichever candidate the method stops at. Gaps from 1e-7 to 1, triangles tilted
  // anywhere or lying nearly flat against the plane (where a vertex over a face wins).
  std::mt19937 rng(210);
  for (int i = 0; i < 20000; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const Vec3 n = random_unit_vector(rng);
    const bool flat = i % 3 == 0;
    auto side = [&](double lowest) {
      Triangle t = random_triangle(rng, random_vector(rng, 2.0), 2.0);
      if (flat)
        for (Vec3& v : t.v) v -= (1.0 - uniform(rng, 0.0, 0.05)) * n.dot(v) * n;  // squashed towards the plane
      double least = INFINITY;
      for (const Vec3& v : t.v) least = std::min(least, n.dot(v));
      for (Vec3& v : t.v) v += (lowest - least) * n;
      return t;
    };
    const double gap = std::pow(10.0, uniform(rng, -7.0, 0.0));
    const Triangle above = side(gap);
    Triangle below = side(0.0);
    for (Vec3& v : below.v) v = -v;  // reflected: its highest point is now on the plane
    double candidate = INFINITY;
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k)
        candidate = std::min(candidate, ccd::segment_distance(below.v[j], below.v[(j + 1) % 3], above.v[k],
                                                              above.v[(k + 1) % 3])
                                            .distance);
      candidate = std::min({candidate, point_triangle_distance(below.v[j], above),
                            point_triangle_distance(above.v[j], below)});
    }
    const ClosestPoints c = ccd::triangle_distance(below, above);
    EXPECT_NEAR(c.distance, candidate, 1e-12);
    EXPECT_NEAR((c.point_a - c.point_b).norm(), c.distance, 1e-12);
    EXPECT_LE(point_triangle_distance(c.point_a, below), 1e-12);
    EXPECT_LE(point_triangle_distance(c.point_b, above), 1e-12);
  }
}

TEST(TriangleDistance, ParallelTrianglesAtKnownGap) {
  std::mt19937 rng(202);
  for (int i = 0; i < 40; ++i) {
    const Pose frame = random_pose(rng, 5.0);
    const double gap = uniform(rng, 1e-6, 1.0);
    // B lies in the plane z = gap above A, its projection overlapping A's interior.
    const Triangle a{{Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(0, 3, 0)}};
    const Triangle b{{Vec3(0.5, 0.5, gap), Vec3(2.0, 0.6, gap), Vec3(0.7, 1.8, gap)}};
    const ClosestPoints c = ccd::triangle_distance(moved(a, frame), moved(b, frame));
    EXPECT_NEAR(c.distance, gap, kEps);
    expect_triangle_distance_matches_sampling(moved(a, frame), moved(b, frame));
    // Larger B, so the overlap is of edges crossing in projection.
    const Triangle wide{{Vec3(-1, 1, gap), Vec3(4, 1, gap), Vec3(1, -2, gap)}};
    EXPECT_NEAR(ccd::triangle_distance(moved(a, frame), moved(wide, frame)).distance, gap, kEps);
    expect_triangle_distance_matches_sampling(moved(a, frame), moved(wide, frame));
  }
}

TEST(TriangleDistance, CoplanarTriangles) {
  std::mt19937 rng(203);
  for (int i = 0; i < 40; ++i) {
    const Pose frame = random_pose(rng, 5.0);
    const Triangle a{{Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(0, 3, 0)}};
    // Overlapping edges, one inside the other, and apart in the plane.
    const Triangle crossing{{Vec3(1, -1, 0), Vec3(2, 2, 0), Vec3(-1, 1, 0)}};
    const Triangle inside{{Vec3(0.5, 0.5, 0), Vec3(1.0, 0.5, 0), Vec3(0.5, 1.0, 0)}};
    const Triangle apart{{Vec3(4, 0, 0), Vec3(5, 1, 0), Vec3(4, 2, 0)}};
    EXPECT_NEAR(ccd::triangle_distance(moved(a, frame), moved(crossing, frame)).distance, 0.0, kEps);
    EXPECT_NEAR(ccd::triangle_distance(moved(a, frame), moved(inside, frame)).distance, 0.0, kEps);
    EXPECT_NEAR(ccd::triangle_distance(moved(inside, frame), moved(a, frame)).distance, 0.0, kEps);
    EXPECT_NEAR(ccd::triangle_distance(moved(a, frame), moved(apart, frame)).distance, 1.0, kEps);
    for (const Triangle& b : {crossing, inside, apart}) {
      expect_triangle_distance_matches_sampling(moved(a, frame), moved(b, frame));
      expect_triangle_distance_matches_sampling(moved(b, frame), moved(a, frame));
    }
  }
}

TEST(TriangleDistance, TouchingTrianglesAreAtZero) {
  std::mt19937 rng(204);
  for (int i = 0; i < 40; ++i) {
    const Pose frame = random_pose(rng, 5.0);
    const Triangle a{{Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(0, 4, 0)}};
    // A vertex of B on A's face, B above the plane.
    const Triangle vertex_on_face{{Vec3(1, 1, 0), Vec3(2, 1, 2), Vec3(1, 2, 3)}};
    // An edge of B lying on A's face.
    const Triangle edge_on_face{{Vec3(0.5, 0.5, 0), Vec3(2, 0.5, 0), Vec3(1, 1, 2)}};
    // B's edge crossing A's edge (x = 0 .. 4 on y = 0) at (2, 0, 0), B leaning away.
    const Triangle edge_on_edge{{Vec3(2, -1, 1), Vec3(2, 1, -1), Vec3(3, -2, 3)}};
    // Sharing a whole edge (a non-manifold fin).
    const Triangle shared_edge{{Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, -1, 3)}};
    for (const Triangle& b : {vertex_on_face, edge_on_face, edge_on_edge, shared_edge}) {
      const ClosestPoints c = ccd::triangle_distance(moved(a, frame), moved(b, frame));
      EXPECT_NEAR(c.distance, 0.0, kEps);
      EXPECT_LE(point_triangle_distance(c.point_a, moved(a, frame)), kEps);
      EXPECT_LE(point_triangle_distance(c.point_b, moved(b, frame)), kEps);
      EXPECT_NEAR((c.point_a - c.point_b).norm(), 0.0, kEps);
    }
  }
}

TEST(TriangleDistance, PiercingTrianglesAreAtZeroWithACommonPoint) {
  std::mt19937 rng(205);
  for (int i = 0; i < 100; ++i) {
    // B's edge passes through an interior point x of A; no vertex or edge of A touches B.
    const Triangle a = random_triangle(rng, Vec3::Zero(), 2.0);
    const double u = uniform(rng, 0.1, 0.8), w = uniform(rng, 0.1, 0.9 - u);
    const Vec3 x = a.v[0] + u * (a.v[1] - a.v[0]) + w * (a.v[2] - a.v[0]);
    const Vec3 n = (a.v[1] - a.v[0]).cross(a.v[2] - a.v[0]).normalized();
    const Vec3 along = (n + 0.3 * random_unit_vector(rng)).normalized();
    const Triangle b{{x - 0.05 * along, x + 1.5 * along, x + 1.5 * along + random_vector(rng, 1.0)}};
    if (std::abs(along.dot(n)) < 0.2) continue;  // keep the crossing transversal
    const ClosestPoints c = ccd::triangle_distance(a, b);
    EXPECT_EQ(c.distance, 0.0);
    EXPECT_LE(point_triangle_distance(c.point_a, a), 1e-9);
    EXPECT_LE(point_triangle_distance(c.point_a, b), 1e-9) << "the point of an intersection must be common";
    EXPECT_LE((c.point_a - c.point_b).norm(), 1e-9);
  }
}

TEST(TriangleDistance, ZeroAreaTrianglesMatchSampling) {
  std::mt19937 rng(206);
  for (int i = 0; i < 60; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const Triangle a = random_triangle(rng, Vec3::Zero(), 2.0);
    const Vec3 p = random_vector(rng, 3.0), q = random_vector(rng, 3.0);
    // A segment as a triangle (collinear; and with a repeated vertex), and a point.
    const Triangle collinear{{p, 0.3 * p + 0.7 * q, q}};
    const Triangle repeated{{p, q, q}};
    const Triangle point{{p, p, p}};
    for (const Triangle& b : {collinear, repeated, point}) {
      expect_triangle_distance_matches_sampling(a, b);
      expect_triangle_distance_matches_sampling(b, a);
    }
    // A point against a triangle: the independent closest-point routine is exact.
    EXPECT_NEAR(ccd::triangle_distance(point, a).distance, point_triangle_distance(p, a), kEps);
    EXPECT_NEAR(ccd::triangle_distance(a, point).distance, point_triangle_distance(p, a), kEps);
    // Two degenerate triangles: segment against point and segment.
    expect_triangle_distance_matches_sampling(collinear, Triangle{{q + Vec3(0.1, 0.2, 0.3), q, q}});
    expect_triangle_distance_matches_sampling(point, repeated);
  }
}

TEST(TriangleDistance, ZeroAreaTrianglesTouchingOrPiercing) {
  std::mt19937 rng(207);
  for (int i = 0; i < 60; ++i) {
    const Triangle a = random_triangle(rng, Vec3::Zero(), 2.0);
    const Vec3 n = (a.v[1] - a.v[0]).cross(a.v[2] - a.v[0]).normalized();
    const Vec3 x = (a.v[0] + a.v[1] + a.v[2]) / 3.0;  // interior
    // A needle (zero-area triangle) through A's interior, and a point on A.
    const Triangle needle{{x - n, x + 2.0 * n, x + 2.0 * n}};
    const Triangle point{{x, x, x}};
    for (const Triangle& b : {needle, point}) {
      const ClosestPoints c = ccd::triangle_distance(a, b);
      EXPECT_NEAR(c.distance, 0.0, 1e-9);
      EXPECT_NEAR(ccd::triangle_distance(b, a).distance, 0.0, 1e-9);
      EXPECT_LE(point_triangle_distance(c.point_a, a), 1e-9);
      EXPECT_LE(point_triangle_distance(c.point_b, b), 1e-9);
    }
  }
}

// ---------------------------------------------------------------- rectangles and RSS

TEST(RectangleDistance, RandomRectanglesMatchSampling) {
  std::mt19937 rng(301);
  int crossing = 0;
  for (int i = 0; i < 120; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const Rss a = random_rss(rng, Vec3::Zero(), 3.0, 0.0);
    const Rss b = random_rss(rng, random_vector(rng, uniform(rng, 0.0, 4.0)), 3.0, 0.0);
    if (ccd::rectangle_distance(a, b).distance == 0.0) ++crossing;
    expect_rectangle_distance_matches_sampling(a, b);
  }
  EXPECT_GT(crossing, 3) << "the random cases should include crossing rectangles";
}

TEST(RectangleDistance, ParallelCoplanarAndCrossingRectangles) {
  std::mt19937 rng(302);
  for (int i = 0; i < 40; ++i) {
    const Pose frame = random_pose(rng, 5.0);
    const double gap = uniform(rng, 1e-6, 1.0);
    const Rss a = rectangle(frame, Vec3(0, 0, 0), 3.0, 2.0);
    // Stacked: parallel planes, overlapping projections.
    const Rss stacked = rectangle(frame, Vec3(1, 0.5, gap), 3.0, 2.0);
    EXPECT_NEAR(ccd::rectangle_distance(a, stacked).distance, gap, kEps);
    expect_rectangle_distance_matches_sampling(a, stacked);
    // Coplanar and overlapping, coplanar and apart by a known gap along e0.
    const Rss overlapping = rectangle(frame, Vec3(1, 1, 0), 3.0, 2.0);
    EXPECT_NEAR(ccd::rectangle_distance(a, overlapping).distance, 0.0, kEps);
    const Rss apart = rectangle(frame, Vec3(3.0 + gap, 0.5, 0), 1.0, 1.0);
    EXPECT_NEAR(ccd::rectangle_distance(a, apart).distance, gap, kEps);
    expect_rectangle_distance_matches_sampling(a, apart);
    // Perpendicular through each other: B stands in the plane y = 1 crossing z = 0.
    Pose upright = frame;
    upright.rotation = frame.rotation * Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();
    Rss through = a;
    through.axes = upright.rotation;
    through.corner = frame.apply(Vec3(1, 1, -1));
    through.length[0] = 1.0;
    through.length[1] = 2.0;
    EXPECT_NEAR(ccd::rectangle_distance(a, through).distance, 0.0, kEps);
    expect_rectangle_distance_matches_sampling(a, through);
  }
}

TEST(RssDistance, RandomVolumesMatchSampling) {
  std::mt19937 rng(303);
  int overlapping = 0;
  for (int i = 0; i < 120; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const Rss a = random_rss(rng, Vec3::Zero(), 3.0, 1.0);
    const Rss b = random_rss(rng, random_vector(rng, uniform(rng, 0.0, 6.0)), 3.0, 1.0);
    constexpr int n = 40;
    const double core = sampled_min_distance(rectangle_samples(a, n), rectangle_samples(b, n));
    const double resolution = rectangle_sample_resolution(a, n) + rectangle_sample_resolution(b, n);
    const ClosestPoints c = ccd::rss_distance(a, b);
    // The volume distance is the core distance less both radii, floored at zero.
    EXPECT_LE(c.distance, std::max(0.0, core - a.radius - b.radius) + kEps);
    EXPECT_GE(c.distance, std::max(0.0, core - resolution - a.radius - b.radius) - kEps);
    EXPECT_NEAR((c.point_a - c.point_b).norm(), c.distance, kEps);
    if (c.distance > 0.0) {
      // Points on the volumes' surfaces.
      EXPECT_NEAR(point_rectangle_distance(c.point_a, a), a.radius, kEps);
      EXPECT_NEAR(point_rectangle_distance(c.point_b, b), b.radius, kEps);
    } else {
      ++overlapping;
      // rss.h: "a common point when they overlap", inside both volumes.
      EXPECT_LE(point_rectangle_distance(c.point_a, a), a.radius + kEps);
      EXPECT_LE(point_rectangle_distance(c.point_a, b), b.radius + kEps);
    }
  }
  EXPECT_GT(overlapping, 5);
}

TEST(RssDistance, OverlapPointIsInsideBothVolumes) {
  // A big ball (point core, radius 10) overlapping a small one 5 away (radius 0.1). The
  // header promises a common point; the core point of the big one is 5 from the small one.
  Rss big, small;
  big.corner = Vec3::Zero();
  big.radius = 10.0;
  small.corner = Vec3(5, 0, 0);
  small.radius = 0.1;
  for (const auto& [a, b] : {std::pair<Rss, Rss>{big, small}, std::pair<Rss, Rss>{small, big}}) {
    const ClosestPoints c = ccd::rss_distance(a, b);
    EXPECT_EQ(c.distance, 0.0);
    EXPECT_EQ(c.point_a, c.point_b);
    EXPECT_LE(point_rectangle_distance(c.point_a, a), a.radius + kEps) << "point not inside volume a";
    EXPECT_LE(point_rectangle_distance(c.point_a, b), b.radius + kEps) << "point not inside volume b";
  }
}

TEST(RssDistance, RectanglePointDistanceMatchesIndependentFormula) {
  std::mt19937 rng(304);
  for (int i = 0; i < 200; ++i) {
    const Rss r = random_rss(rng, random_vector(rng, 2.0), 3.0, 1.0);
    const Vec3 x = random_vector(rng, 5.0);
    EXPECT_NEAR(ccd::rectangle_point_distance(r, x), point_rectangle_distance(x, r), kEps);
  }
}

TEST(RssDistance, BoundingRadiusAndTransformHoldTheVolume) {
  std::mt19937 rng(305);
  for (int i = 0; i < 50; ++i) {
    const Rss r = random_rss(rng, random_vector(rng, 2.0), 3.0, 1.0);
    const Pose pose = random_pose(rng, 10.0);
    const Rss moved_rss = r.transformed(pose.rotation, pose.translation);
    for (const Vec3& core : rectangle_samples(r, 8)) {
      const Vec3 x = core + r.radius * random_unit_vector(rng);  // on the surface
      EXPECT_LE((x - r.center()).norm(), r.bounding_radius() + kEps);
      // The moved volume holds the moved point, at the same depth.
      EXPECT_NEAR(point_rectangle_distance(pose.apply(x), moved_rss), point_rectangle_distance(x, r), kEps);
    }
  }
}

// ---------------------------------------------------------------- RSS fit

namespace {
void expect_fit_holds_points(const std::vector<Vec3>& points) {
  const Rss r = ccd::rss_fit(points);
  ASSERT_TRUE(std::isfinite(r.radius));
  EXPECT_GE(r.radius, 0.0);
  EXPECT_GE(r.length[0], 0.0);
  EXPECT_GE(r.length[1], 0.0);
  EXPECT_TRUE((r.axes.transpose() * r.axes - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-12) << "axes not orthonormal";
  EXPECT_NEAR(r.axes.determinant(), 1.0, 1e-12);
  double scale = 1.0;
  for (const Vec3& p : points) scale = std::max(scale, p.norm());
  for (const Vec3& p : points) {
    // The promise is exact for the library's own measure ...
    EXPECT_LE(ccd::rectangle_point_distance(r, p), r.radius);
    // ... and holds up to rounding for an independent one.
    EXPECT_LE(point_rectangle_distance(p, r), r.radius + 1e-12 * scale);
  }
}
}  // namespace

TEST(RssFit, EveryPointIsInside) {
  std::mt19937 rng(401);
  for (int i = 0; i < 100; ++i) {
    SCOPED_TRACE("cloud " + std::to_string(i));
    const int count = 1 + static_cast<int>(uniform(rng, 0, 60));
    const Mat3 shape = random_rotation(rng) * Eigen::Vector3d(uniform(rng, 0.01, 5), uniform(rng, 0.01, 5),
                                                               uniform(rng, 0.0, 1)).asDiagonal();
    const Vec3 offset = random_vector(rng, 100.0);
    std::vector<Vec3> points;
    for (int k = 0; k < count; ++k) points.push_back(offset + shape * random_vector(rng, 1.0));
    expect_fit_holds_points(points);
  }
}

TEST(RssFit, DegeneratePointSets) {
  std::mt19937 rng(402);
  for (int i = 0; i < 20; ++i) {
    const Vec3 p = random_vector(rng, 50.0), u = random_unit_vector(rng), w = random_unit_vector(rng);
    expect_fit_holds_points({p});                       // a single point
    expect_fit_holds_points({p, p, p, p});              // duplicates
    expect_fit_holds_points({p, p + 3.0 * u});          // two points
    std::vector<Vec3> line, plane, triangle{p, p + u, p + w};
    for (int k = 0; k < 20; ++k) line.push_back(p + uniform(rng, -5, 5) * u);
    for (int k = 0; k < 30; ++k) plane.push_back(p + uniform(rng, -5, 5) * u + uniform(rng, -1, 1) * w);
    expect_fit_holds_points(line);
    expect_fit_holds_points(plane);
    expect_fit_holds_points(triangle);
    // Points on a sphere: every direction equally spread.
    std::vector<Vec3> ball;
    for (int k = 0; k < 40; ++k) ball.push_back(p + 2.0 * random_unit_vector(rng));
    expect_fit_holds_points(ball);
  }
}
