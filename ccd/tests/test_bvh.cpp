// The RSS hierarchy (every volume holds its triangles, every triangle in one leaf) and
// the distance query over two hierarchies (exact against all triangle pairs, fronts that
// cover every pair once and can be restarted from without losing exactness).
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <tuple>

#include "ccd/bvh.h"
#include "ccd/distance_query.h"
#include "ccd/node_hulls.h"
#include "ccd/triangle_distance.h"
#include "test_support.h"
#include "../src/node_pair_bound.h"  // internal: the slab bounds of the searches
#include "../src/origin_support.h"   // internal: the exact supports along the origin line
#include "../src/round_up.h"         // internal: rounding to the stored single precision

using namespace ccd_test;
using ccd::FrontList;
using ccd::RssBvh;

namespace {

// Triangle slots below a node, and the depth of every node, by walking the tree.
struct TreeWalk {
  std::vector<std::vector<std::int32_t>> slots;  // per node
  std::vector<int> depth;                         // per node; -1 if unreachable
  std::vector<int> visits;                        // per node
  int max_depth = 0;
};

TreeWalk walk(const RssBvh& bvh) {
  TreeWalk w;
  const auto n = bvh.nodes().size();
  w.slots.resize(n);
  w.depth.assign(n, -1);
  w.visits.assign(n, 0);
  // Post-order by explicit recursion; trees here are at most a few thousand nodes deep.
  std::function<void(std::int32_t, int)> visit = [&](std::int32_t i, int d) {
    ASSERT_GE(i, 0);
    ASSERT_LT(static_cast<std::size_t>(i), n);
    ++w.visits[i];
    w.depth[i] = d;
    w.max_depth = std::max(w.max_depth, d);
    const ccd::RssNode& node = bvh.node(i);
    if (node.is_leaf()) {
      for (std::int32_t s = node.first(); s < node.first() + node.count(); ++s) w.slots[i].push_back(s);
      return;
    }
    ASSERT_EQ(node.count(), 0);
    visit(node.first(), d + 1);
    visit(node.first() + 1, d + 1);
    for (int c = 0; c < 2; ++c)
      w.slots[i].insert(w.slots[i].end(), w.slots[node.first() + c].begin(), w.slots[node.first() + c].end());
  };
  visit(0, 0);
  return w;
}

void expect_valid_hierarchy(const Mesh& mesh, const ccd::BvhOptions& options) {
  const RssBvh bvh(mesh, options);
  const TreeWalk w = walk(bvh);
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_EQ(w.max_depth, bvh.depth());
  const auto n = static_cast<std::int32_t>(mesh.triangles.size());

  // Every node reached once; every slot in exactly one leaf; slots map onto the mesh.
  std::vector<int> in_leaf(static_cast<std::size_t>(n), 0);
  for (std::size_t i = 0; i < bvh.nodes().size(); ++i) {
    EXPECT_EQ(w.visits[i], 1) << "node " << i;
    const ccd::RssNode& node = bvh.node(static_cast<std::int32_t>(i));
    if (!node.is_leaf()) continue;
    EXPECT_LE(node.count(), options.max_leaf_triangles) << "leaf " << i;
    for (std::int32_t s = node.first(); s < node.first() + node.count(); ++s) {
      ASSERT_GE(s, 0);
      ASSERT_LT(s, n);
      ++in_leaf[static_cast<std::size_t>(s)];
    }
  }
  std::vector<int> id_seen(static_cast<std::size_t>(n), 0);
  for (std::int32_t s = 0; s < n; ++s) {
    EXPECT_EQ(in_leaf[static_cast<std::size_t>(s)], 1) << "slot " << s;
    const std::int32_t id = bvh.slot_triangle_id(s);
    ASSERT_GE(id, 0);
    ASSERT_LT(id, n);
    ++id_seen[static_cast<std::size_t>(id)];
    EXPECT_EQ(bvh.slot_triangle(s), mesh.triangles[static_cast<std::size_t>(id)]);
  }
  for (std::int32_t t = 0; t < n; ++t) EXPECT_EQ(id_seen[static_cast<std::size_t>(t)], 1) << "triangle " << t;

  // Every node's slot range is its subtree's slots, each once (the hull bound's corners).
  for (std::size_t i = 0; i < bvh.nodes().size(); ++i) {
    std::vector<std::int32_t> below = w.slots[i];
    std::sort(below.begin(), below.end());
    const auto [first, end] = bvh.slot_range(static_cast<std::int32_t>(i));
    std::vector<std::int32_t> range;
    for (std::int32_t s = first; s < end; ++s) range.push_back(s);
    EXPECT_EQ(range, below) << "node " << i;
  }

  // Every node's volume holds the vertices of its triangles; radius_bound bounds |x|.
  for (std::size_t i = 0; i < bvh.nodes().size(); ++i) {
    const ccd::RssNode& node = bvh.node(static_cast<std::int32_t>(i));
    const ccd::Rss rss = node.rss();
    int outside = 0;
    for (std::int32_t s : w.slots[i])
      for (std::int32_t v : bvh.slot_triangle(s)) {
        const Vec3& x = mesh.vertices[static_cast<std::size_t>(v)];
        EXPECT_EQ(bvh.vertex(v), x);
        // rssca.h's promise: exact for the volume the queries use.
        if (ccd::rectangle_point_distance(rss, x) > rss.radius) ++outside;
        EXPECT_LE(point_rectangle_distance(x, rss), rss.radius + 1e-12 * (1.0 + x.norm()));
        EXPECT_GE(static_cast<double>(node.radius_bound), x.norm()) << "node " << i;
      }
    EXPECT_EQ(outside, 0) << "node " << i << ": vertices outside its RSS";
  }
  // The two whole-model spheres.
  const double reach = max_vertex_norm(mesh);
  EXPECT_GE(bvh.origin_sphere_radius(), reach);
  for (const auto& t : mesh.triangles)
    for (std::int32_t v : t)
      EXPECT_LE((mesh.vertices[static_cast<std::size_t>(v)] - bvh.sphere_center()).norm(), bvh.sphere_radius() * (1 + 1e-12));
  EXPECT_GT(bvh.memory_bytes(), 0u);
}

// A soup with the awkward cases: duplicates, shared edges by three, zero-area triangles.
Mesh awkward_soup(std::uint32_t seed) {
  Mesh mesh = random_triangle_soup(300, 20.0, 6.0, seed);
  const std::size_t originals = mesh.triangles.size();
  for (std::size_t i = 0; i < 40; ++i) mesh.triangles.push_back(mesh.triangles[i * 7 % originals]);  // duplicates
  const auto base = static_cast<std::int32_t>(mesh.vertices.size());
  mesh.vertices.push_back(Vec3(0, 0, 0));
  mesh.vertices.push_back(Vec3(5, 0, 0));
  mesh.vertices.push_back(Vec3(2, 3, 0));
  mesh.vertices.push_back(Vec3(2, -3, 1));
  mesh.vertices.push_back(Vec3(2, 0, 4));
  mesh.vertices.push_back(Vec3(2.5, 0, 0));  // on the edge 0-1: a collinear triangle
  for (std::int32_t k = 2; k <= 4; ++k) mesh.triangles.push_back({base, base + 1, base + k});  // a fin of three
  mesh.triangles.push_back({base, base + 5, base + 1});  // zero area, collinear
  mesh.triangles.push_back({base + 2, base + 2, base + 2});  // a point
  mesh.triangles.push_back({base + 3, base + 4, base + 4});  // a segment
  return mesh;
}

// The minimum over all triangle pairs, a's triangles moved by a_to_b.
PairDistance all_pairs(const Mesh& a, const Mesh& b, const Pose& a_to_b) { return exhaustive_distance(a, a_to_b, b, Pose()); }

// `brute` is the minimum over all pairs (exhaustive, or culled by exact sphere bounds).
void expect_exact_distance(const Mesh& a, const Mesh& b, const Pose& a_to_b, const ccd::DistanceResult& r,
                           const PairDistance& brute) {
  EXPECT_NEAR(r.distance, brute.distance, 1e-9 * std::max(1.0, brute.distance));
  ASSERT_GE(r.tri_a, 0);
  ASSERT_GE(r.tri_b, 0);
  ASSERT_LT(static_cast<std::size_t>(r.tri_a), a.triangles.size());
  ASSERT_LT(static_cast<std::size_t>(r.tri_b), b.triangles.size());
  // The reported pair and points realise the distance (points in the fixed model's frame).
  const Triangle ta = triangle_at(a, static_cast<std::size_t>(r.tri_a), a_to_b);
  const Triangle tb = triangle_at(b, static_cast<std::size_t>(r.tri_b), Pose());
  EXPECT_NEAR(ccd::triangle_distance(ta, tb).distance, r.distance, 1e-9 * std::max(1.0, r.distance));
  EXPECT_LE(point_triangle_distance(r.point_a, ta), 1e-9);
  EXPECT_LE(point_triangle_distance(r.point_b, tb), 1e-9);
  EXPECT_NEAR((r.point_a - r.point_b).norm(), r.distance, 1e-9);
}

// The triangle slots below one side of a front entry: a node's, or the entry's own slot
// when the entry is a single triangle pair.
const std::vector<std::int32_t>& entry_slots(const TreeWalk& w, bool triangle_pair, std::int32_t index,
                                             std::vector<std::int32_t>* single) {
  if (!triangle_pair) return w.slots[static_cast<std::size_t>(index)];
  single->assign(1, index);
  return *single;
}

// Every pair of triangle slots lies below exactly one front entry.
void expect_front_covers_every_pair_once(const RssBvh& a, const RssBvh& b, const FrontList& front) {
  const TreeWalk wa = walk(a), wb = walk(b);
  const std::size_t na = wa.slots[0].size(), nb = wb.slots[0].size();
  std::vector<int> count(na * nb, 0);
  std::vector<std::int32_t> single_a, single_b;
  for (const ccd::FrontNode& f : front) {
    ASSERT_GE(f.a, 0);
    ASSERT_GE(f.b, 0);
    if (f.triangle_pair()) {
      ASSERT_LT(static_cast<std::size_t>(f.a), na);
      ASSERT_LT(static_cast<std::size_t>(f.b), nb);
    } else {
      ASSERT_LT(static_cast<std::size_t>(f.a), a.nodes().size());
      ASSERT_LT(static_cast<std::size_t>(f.b), b.nodes().size());
      EXPECT_EQ(f.depth_a, wa.depth[f.a]) << "front node's depth of a";
      EXPECT_EQ(f.depth_b, wb.depth[f.b]) << "front node's depth of b";
    }
    for (std::int32_t sa : entry_slots(wa, f.triangle_pair(), f.a, &single_a))
      for (std::int32_t sb : entry_slots(wb, f.triangle_pair(), f.b, &single_b))
        ++count[static_cast<std::size_t>(sa) * nb + static_cast<std::size_t>(sb)];
  }
  int missing = 0, repeated = 0;
  for (int c : count) {
    missing += c == 0;
    repeated += c > 1;
  }
  EXPECT_EQ(missing, 0) << "triangle pairs below no front entry";
  EXPECT_EQ(repeated, 0) << "triangle pairs below several front entries";
}

// Each front entry's distance is a lower bound on its triangle pairs (what CA steps rely
// on), its normal a unit vector when the sides are apart, and its radius_a bounds |x| over
// the moving side's vertices.
void expect_front_bounds_its_pairs(const Mesh& ma, const RssBvh& a, const Mesh& mb, const RssBvh& b,
                                   const Pose& a_to_b, const FrontList& front) {
  const TreeWalk wa = walk(a), wb = walk(b);
  std::vector<std::int32_t> single_a, single_b;
  for (const ccd::FrontNode& f : front) {
    double below = INFINITY, reach = 0.0;
    for (std::int32_t sa : entry_slots(wa, f.triangle_pair(), f.a, &single_a)) {
      for (std::int32_t v : a.slot_triangle(sa)) reach = std::max(reach, a.vertex(v).norm());
      for (std::int32_t sb : entry_slots(wb, f.triangle_pair(), f.b, &single_b))
        below = std::min(below, ccd::triangle_distance(triangle_at(ma, a.slot_triangle_id(sa), a_to_b),
                                                       triangle_at(mb, b.slot_triangle_id(sb), Pose()))
                                    .distance);
    }
    EXPECT_LE(f.distance, below + 1e-9) << "front entry (" << f.a << ", " << f.b << ")";
    EXPECT_GE(f.radius_a, reach) << "front entry (" << f.a << ", " << f.b << ")";
    const double n = f.normal.norm();
    if (f.distance > 0.0) {
      EXPECT_NEAR(n, 1.0, 1e-9);
    } else {
      EXPECT_TRUE(n == 0.0 || std::abs(n - 1.0) < 1e-9);
    }
  }
}

}  // namespace

// ---------------------------------------------------------------- hierarchy

constexpr ccd::BvhOptions::Split kSplitRules[] = {ccd::BvhOptions::Split::longest_axis,
                                                  ccd::BvhOptions::Split::area_heuristic};

// Both split rules, each leaf size.
std::vector<ccd::BvhOptions> hierarchy_variants() {
  std::vector<ccd::BvhOptions> v;
  for (const auto split : kSplitRules)
    for (int leaf : {1, 2, 4}) v.push_back({leaf, split});
  return v;
}

std::string describe(const ccd::BvhOptions& o) {
  return std::string(o.split == ccd::BvhOptions::Split::longest_axis ? "longest axis" : "area heuristic") +
         ", leaves of " + std::to_string(o.max_leaf_triangles);
}

TEST(RssBvh, VolumesHoldTheirTrianglesOnRandomSoups) {
  std::uint32_t seed = 1;
  for (int count : {300, 1000, 3000})
    for (const ccd::BvhOptions& options : hierarchy_variants()) {
      SCOPED_TRACE("soup of " + std::to_string(count) + ", " + describe(options));
      expect_valid_hierarchy(random_triangle_soup(count, 50.0, 10.0, seed++), options);
    }
}

TEST(RssBvh, VolumesHoldTheirTrianglesOnClosedMeshes) {
  for (const ccd::BvhOptions& options : hierarchy_variants()) {
    SCOPED_TRACE(describe(options));
    expect_valid_hierarchy(sphere_mesh(30.0, 12, 20), options);
    expect_valid_hierarchy(torus_mesh(30.0, 8.0, 24, 12), options);
    expect_valid_hierarchy(box_mesh(Vec3(10, 20, 30), 5), options);
  }
}

TEST(RssBvh, VolumesHoldTheirTrianglesOnNonManifoldSoups) {
  for (const ccd::BvhOptions& options : hierarchy_variants()) {
    SCOPED_TRACE(describe(options));
    expect_valid_hierarchy(awkward_soup(7), options);
  }
  // Far from the origin, where single-precision rounding of the nodes is largest.
  Mesh far = random_triangle_soup(500, 5.0, 2.0, 8);
  for (Vec3& v : far.vertices) v += Vec3(1000.0, -2000.0, 500.0);
  for (const auto split : kSplitRules)
    expect_valid_hierarchy(far, {2, split});
}

TEST(RssBvh, TinyMeshes) {
  for (const auto split : kSplitRules) {
    Mesh one;
    one.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    one.triangles = {{0, 1, 2}};
    expect_valid_hierarchy(one, {2, split});
    Mesh point;
    point.vertices = {Vec3(3, 3, 3)};
    point.triangles = {{0, 0, 0}};
    expect_valid_hierarchy(point, {2, split});
    // Triangles all on one spot: every candidate split falls back to the median.
    Mesh stack;
    stack.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    stack.triangles.assign(9, {0, 1, 2});
    expect_valid_hierarchy(stack, {2, split});
  }
}

// The vertices of the triangles below node `i`, three a triangle.
void collect_points_below(const RssBvh& bvh, std::int32_t i, std::vector<Vec3>& points) {
  const ccd::RssNode& node = bvh.node(i);
  if (!node.is_leaf()) {
    collect_points_below(bvh, node.first(), points);
    collect_points_below(bvh, node.first() + 1, points);
    return;
  }
  for (std::int32_t s = node.first(); s < node.first() + node.count(); ++s)
    for (std::int32_t v : bvh.slot_triangle(s)) points.push_back(bvh.vertex(v));
}

TEST(RssBvh, AreaHeuristicSplitsNoWorseThanTheLongestAxisOnTheArea) {
  // PQP's split is among the heuristic's candidates, so at the root the heuristic's
  // children have at most the area-times-triangles sum of PQP's. Random soups: their
  // spreads have distinct principal axes, so refitting the children in another point
  // order gives the same volumes up to rounding.
  for (std::uint32_t seed : {5u, 6u, 7u}) {
    const Mesh mesh = random_triangle_soup(1000, 50.0, 10.0, seed);
    auto root_children_cost = [&](ccd::BvhOptions::Split split) {
      const RssBvh bvh(mesh, {2, split});
      double cost = 0.0;
      for (std::int32_t c = bvh.node(0).first(); c < bvh.node(0).first() + 2; ++c) {
        std::vector<Vec3> points;
        collect_points_below(bvh, c, points);
        const ccd::Rss r = ccd::rss_fit(points);
        cost += (r.length[0] + 2.0 * r.radius) * (r.length[1] + 2.0 * r.radius) * static_cast<double>(points.size() / 3);
      }
      return cost;
    };
    const double heuristic = root_children_cost(ccd::BvhOptions::Split::area_heuristic);
    const double longest_axis = root_children_cost(ccd::BvhOptions::Split::longest_axis);
    EXPECT_LE(heuristic, longest_axis * (1.0 + 1e-9)) << "seed " << seed;
  }
}

// The stored volumes and the heap's bounds round to single precision in one direction:
// the least float at or above x (round_up), the greatest at or below (round_down), by
// stepping the bit pattern. Against std::nextafter, and by definition, over magnitudes
// from the subnormal to beyond the largest float, both signs, zeros and infinities.
TEST(Rounding, ToTheNearestFloatOnTheSafeSide) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-160, 140);
  std::vector<double> xs = {0.0, -0.0, 1e-46, -1e-46, 1e-300, -1e-300, 1.0, -1.0, 0.1, -0.1,
                            double(FLT_MAX), -double(FLT_MAX), 1e39, -1e39, INFINITY, -INFINITY};
  for (int i = 0; i < 20000; ++i) xs.push_back((i % 2 ? -1.0 : 1.0) * std::ldexp(mantissa(rng), exponent(rng)));
  for (const double x : xs) {
    const float up = ccd::round_up(x), down = ccd::round_down(x);
    const float f = static_cast<float>(x);
    EXPECT_EQ(up, double(f) >= x ? f : std::nextafter(f, INFINITY)) << x;
    EXPECT_EQ(down, double(f) <= x ? f : std::nextafter(f, -INFINITY)) << x;
    EXPECT_GE(double(up), x);
    EXPECT_LE(double(down), x);
    if (std::isfinite(up)) {  // the least such float
      EXPECT_LT(double(std::nextafter(up, -INFINITY)), x) << x;
    }
    if (std::isfinite(down)) {
      EXPECT_GT(double(std::nextafter(down, INFINITY)), x) << x;
    }
  }
}

// Every slot's three vertices are its mesh triangle's positions, as the mesh gives them.
static void expect_slots_are_the_mesh_triangles(const RssBvh& bvh, const Mesh& mesh) {
  for (std::int32_t s = 0; s < static_cast<std::int32_t>(mesh.triangles.size()); ++s) {
    const auto& t = mesh.triangles[static_cast<std::size_t>(bvh.slot_triangle_id(s))];
    const auto slot = bvh.slot_triangle(s);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(bvh.vertex(slot[k]), mesh.vertices[t[k]]) << "slot " << s;
  }
}

TEST(RssBvh, HoldsEachDistinctVertexOnce) {
  // The same triangles written with each triangle's own three corners (as STL and some OBJ
  // and PLY exporters write them) give the same hierarchy, holding the same vertices and
  // memory; unused vertices are not held. In 16-bit indices: 6 bytes a slot, 4 of its id.
  const Mesh shared = sphere_mesh(10.0, 24, 32, 0.05);
  Mesh soup = unwelded_mesh(shared);
  soup.vertices.push_back(Vec3(1e3, 0.0, 0.0));  // used by no triangle
  const RssBvh a(shared), b(soup);
  expect_slots_are_the_mesh_triangles(a, shared);
  expect_slots_are_the_mesh_triangles(b, soup);
  ASSERT_EQ(a.nodes().size(), b.nodes().size());
  EXPECT_EQ(a.memory_bytes(), b.memory_bytes());
  std::size_t distinct_positions = 0;  // of the shared mesh, whose triangles use every vertex
  for (std::size_t i = 0; i < shared.vertices.size(); ++i)
    distinct_positions += std::none_of(shared.vertices.begin(), shared.vertices.begin() + static_cast<std::ptrdiff_t>(i),
                                       [&](const Vec3& v) { return v == shared.vertices[i]; });
  EXPECT_EQ(b.memory_bytes(), a.nodes().size() * sizeof(ccd::RssNode) + distinct_positions * sizeof(Vec3) +
                                  shared.triangles.size() * (3 * sizeof(std::uint16_t) + sizeof(std::int32_t)));
}

TEST(RssBvh, WideIndicesBeyondSixteenBitsOfVertices) {
  // 75,000 distinct vertices: 32-bit indices, 12 bytes a slot; the same triangles either way.
  const Mesh soup = random_triangle_soup(25000, 60.0, 2.0, 77);
  const RssBvh bvh(soup);
  expect_slots_are_the_mesh_triangles(bvh, soup);
  EXPECT_EQ(bvh.memory_bytes(), bvh.nodes().size() * sizeof(ccd::RssNode) + soup.vertices.size() * sizeof(Vec3) +
                                    soup.triangles.size() * (3 * sizeof(std::int32_t) + sizeof(std::int32_t)));
}

TEST(RssBvh, RejectsBadInput) {
  EXPECT_THROW(RssBvh{Mesh()}, ccd::InputError);
  ccd::BvhOptions options;
  options.max_leaf_triangles = 0;
  EXPECT_THROW(RssBvh(sphere_mesh(1.0, 4, 6), options), std::invalid_argument);
}

// ---------------------------------------------------------------- distance query

TEST(DistanceQuery, ExactAgainstAllTrianglePairs) {
  std::mt19937 rng(31);
  const Mesh a = random_triangle_soup(250, 15.0, 6.0, 32);
  const Mesh b = awkward_soup(33);
  int overlapping = 0;
  for (int leaf : {1, 2, 4}) {
    ccd::BvhOptions options;
    options.max_leaf_triangles = leaf;
    const RssBvh bvh_a(a, options), bvh_b(b, options);
    for (int i = 0; i < 12; ++i) {
      // From deep overlap to well apart.
      const Pose a_to_b{random_rotation(rng), random_unit_vector(rng) * uniform(rng, 0.0, 70.0)};
      SCOPED_TRACE("leaf " + std::to_string(leaf) + " pose " + describe(a_to_b));
      FrontList front;
      const ccd::DistanceResult r = ccd::distance_query(bvh_a, bvh_b, a_to_b, ccd::root_front(bvh_a), ccd::kFullDepth, front);
      overlapping += r.distance == 0.0;
      expect_exact_distance(a, b, a_to_b, r, all_pairs(a, b, a_to_b));
      EXPECT_GT(r.tri_tests, 0);
      EXPECT_GT(r.bv_tests, 0);
    }
  }
  EXPECT_GT(overlapping, 0);
}

TEST(DistanceQuery, ClosedMeshesNearContact) {
  // Two spheres just apart: many triangle pairs are nearly as close as the closest.
  const Mesh a = sphere_mesh(10.0, 12, 16), b = torus_mesh(20.0, 5.0, 20, 10);
  const RssBvh bvh_a(a), bvh_b(b);
  std::mt19937 rng(34);
  for (int i = 0; i < 12; ++i) {
    const Vec3 direction = random_unit_vector(rng);
    // About touching the torus's outer rim, in a random direction.
    const Pose a_to_b{random_rotation(rng), direction * (25.0 + 10.0 + uniform(rng, -1.0, 1e-2))};
    FrontList front;
    const ccd::DistanceResult r = ccd::distance_query(bvh_a, bvh_b, a_to_b, ccd::root_front(bvh_a), ccd::kFullDepth, front);
    expect_exact_distance(a, b, a_to_b, r, all_pairs(a, b, a_to_b));
  }
}

TEST(DistanceQuery, LongAxesKeepTheDistanceExactAndSpareSlivers) {
  // Two sliver cylinders (each triangle as long as the cylinder) crossing at random just
  // apart or just touching: with the long axes the query still finds the exact distance,
  // and where the six axes alone leave crossing slivers to their triangles it tests fewer.
  const Mesh m = sliver_cylinder(5.0, 100.0, 60);
  const RssBvh bvh(m);
  std::mt19937 rng(36);
  std::int64_t tri_six = 0, tri_long = 0;
  for (int i = 0; i < 12; ++i) {
    Pose a_to_b = random_pose(rng, 1.0);
    a_to_b.translation = Vec3(10.0 + uniform(rng, -0.05, 0.05), 0.0, 50.0) + random_vector(rng, 1.0) -
                         a_to_b.rotation * Vec3(0.0, 0.0, 50.0);
    SCOPED_TRACE("pose " + describe(a_to_b));
    FrontList front;
    const ccd::DistanceResult six = ccd::distance_query(bvh, bvh, a_to_b, ccd::root_front(bvh), ccd::kFullDepth, front);
    const ccd::DistanceResult with_long = ccd::distance_query(bvh, bvh, a_to_b, ccd::root_front(bvh), ccd::kFullDepth,
                                                              front, nullptr, INFINITY, {}, true);
    expect_exact_distance(m, m, a_to_b, with_long, all_pairs(m, m, a_to_b));
    tri_six += six.tri_tests;
    tri_long += with_long.tri_tests;
  }
  EXPECT_LT(tri_long, tri_six) << "the long axes never spared a triangle pair";
}

TEST(DistanceQuery, RestartingFromAFrontIsExact) {
  std::mt19937 rng(41);
  const Mesh a = random_triangle_soup(300, 15.0, 6.0, 42);
  const Mesh b = torus_mesh(20.0, 6.0, 20, 10);
  const RssBvh bvh_a(a), bvh_b(b);
  const CulledDistance culled(a, b);
  for (int i = 0; i < 15; ++i) {
    const ccd::LinearMotion m = random_shoot_motion(rng, 40.0, 10.0);
    FrontList front, next;
    double t = 0.0;
    ccd::distance_query(bvh_a, bvh_b, m.at(t), ccd::root_front(bvh_a), ccd::kFullDepth, front);
    // Follow the motion with small and large jumps, each restart from the last front.
    for (int k = 0; k < 8; ++k) {
      t += uniform(rng, 0.0, k % 2 ? 0.01 : 0.3);
      const Pose pose = m.at(std::min(t, 1.0));
      SCOPED_TRACE(describe(m) + " t=" + std::to_string(t));
      FrontList fresh_front;
      const ccd::DistanceResult fresh =
          ccd::distance_query(bvh_a, bvh_b, pose, ccd::root_front(bvh_a), ccd::kFullDepth, fresh_front);
      const ccd::DistanceResult reused = ccd::distance_query(bvh_a, bvh_b, pose, front, ccd::kFullDepth, next);
      EXPECT_DOUBLE_EQ(reused.distance, fresh.distance);
      expect_exact_distance(a, b, pose, reused, culled(pose, Pose()));
      front.swap(next);
    }
  }
}

TEST(DistanceQuery, RestartingWithFrontAgingIsExact) {
  // Aging keeps a start entry untested when its bound, lowered by how far the model can
  // have moved since, still prunes: the distance must stay exactly the fresh one.
  std::mt19937 rng(43);
  const Mesh a = random_triangle_soup(300, 15.0, 6.0, 44);
  const Mesh b = torus_mesh(20.0, 6.0, 20, 10);
  const RssBvh bvh_a(a), bvh_b(b);
  const CulledDistance culled(a, b);
  int kept = 0;
  for (int i = 0; i < 15; ++i) {
    const ccd::LinearMotion m = random_shoot_motion(rng, 40.0, 10.0, uniform(rng, -M_PI, M_PI));
    const ccd::RelativeVelocity velocity{m.linear_velocity(), m.angular_velocity()};
    for (int level : {3, ccd::kFullDepth}) {
      double t = uniform(rng, 0.0, 0.3);
      ccd::FrontAging aging{velocity, t};
      FrontList front, next;
      ccd::distance_query(bvh_a, bvh_b, m.at(t), ccd::root_front(bvh_a), level, front, &aging);
      for (int k = 0; k < 8; ++k) {
        t = std::min(1.0, t + uniform(rng, 0.0, k % 2 ? 0.002 : 0.1));
        aging.time = t;
        const Pose pose = m.at(t);
        SCOPED_TRACE(describe(m) + " t=" + std::to_string(t) + " level " + std::to_string(level));
        FrontList fresh_front;
        const ccd::DistanceResult fresh =
            ccd::distance_query(bvh_a, bvh_b, pose, ccd::root_front(bvh_a), level, fresh_front);
        const ccd::DistanceResult aged = ccd::distance_query(bvh_a, bvh_b, pose, front, level, next, &aging);
        kept += static_cast<int>(aged.kept_front_nodes);
        if (level == ccd::kFullDepth) {
          EXPECT_DOUBLE_EQ(aged.distance, fresh.distance);
          expect_exact_distance(a, b, pose, aged, culled(pose, Pose()));
        } else {
          // Above the leaves both are lower bounds on the exact distance.
          EXPECT_LE(aged.distance, culled(pose, Pose()).distance + 1e-9);
        }
        front.swap(next);
      }
    }
  }
  EXPECT_GT(kept, 0) << "aging should have kept some entries";
}

TEST(DistanceQuery, AgedFrontsStillCoverAndBound) {
  std::mt19937 rng(45);
  const Mesh a = random_triangle_soup(40, 8.0, 4.0, 46);
  const Mesh b = torus_mesh(10.0, 3.0, 8, 4);
  const RssBvh bvh_a(a), bvh_b(b);
  for (int i = 0; i < 10; ++i) {
    const ccd::LinearMotion m = random_shoot_motion(rng, 25.0, 5.0, uniform(rng, -M_PI, M_PI));
    ccd::FrontAging aging{{m.linear_velocity(), m.angular_velocity()}, 0.2};
    FrontList front, next;
    ccd::distance_query(bvh_a, bvh_b, m.at(aging.time), ccd::root_front(bvh_a), ccd::kFullDepth, front, &aging);
    for (int k = 0; k < 4; ++k) {
      aging.time += uniform(rng, 0.0, 0.05);
      const Pose pose = m.at(aging.time);
      SCOPED_TRACE(describe(m) + " t=" + std::to_string(aging.time));
      ccd::distance_query(bvh_a, bvh_b, pose, front, ccd::kFullDepth, next, &aging);
      expect_front_covers_every_pair_once(bvh_a, bvh_b, next);
      expect_front_bounds_its_pairs(a, bvh_a, b, bvh_b, pose, next);
      for (const ccd::FrontNode& f : next) EXPECT_EQ(f.time, aging.time) << "entries carry the time they hold at";
      front.swap(next);
    }
  }
}

TEST(DistanceQuery, StopDepthFrontsAreLowerBoundsAndRestartExactly) {
  std::mt19937 rng(51);
  const Mesh a = random_triangle_soup(300, 15.0, 6.0, 52);
  const Mesh b = sphere_mesh(15.0, 10, 16);
  const RssBvh bvh_a(a), bvh_b(b);
  const int h = std::max(bvh_a.depth(), bvh_b.depth());
  for (int i = 0; i < 10; ++i) {
    const Pose pose{random_rotation(rng), random_unit_vector(rng) * uniform(rng, 0.0, 50.0)};
    const double exact = all_pairs(a, b, pose).distance;
    FrontList previous = ccd::root_front(bvh_a);
    for (int level = 0; level <= h; ++level) {
      FrontList front;
      // Deepening from the shallower front, as stage 2 does.
      const ccd::DistanceResult r = ccd::distance_query(bvh_a, bvh_b, pose, previous, level, front);
      EXPECT_LE(r.distance, exact + 1e-9) << "level " << level;
      for (const ccd::FrontNode& f : front) {
        if (f.triangle_pair()) continue;
        EXPECT_LE(f.depth_a, level);
        EXPECT_LE(f.depth_b, level);
      }
      FrontList exact_front;
      const ccd::DistanceResult full = ccd::distance_query(bvh_a, bvh_b, pose, front, ccd::kFullDepth, exact_front);
      EXPECT_NEAR(full.distance, exact, 1e-9 * std::max(1.0, exact)) << "level " << level;
      previous.swap(front);
    }
  }
}

TEST(DistanceQuery, FrontsCoverEveryTrianglePairOnce) {
  std::mt19937 rng(61);
  const Mesh a = random_triangle_soup(40, 8.0, 4.0, 62);
  const Mesh b = awkward_soup(63);
  Mesh small_b;  // keep the pair count small: 40 x ~50
  small_b.vertices = b.vertices;
  small_b.triangles.assign(b.triangles.end() - 50, b.triangles.end());
  for (int leaf : {1, 2, 4}) {
    ccd::BvhOptions options;
    options.max_leaf_triangles = leaf;
    const RssBvh bvh_a(a, options), bvh_b(small_b, options);
    const int h = std::max(bvh_a.depth(), bvh_b.depth());
    for (int i = 0; i < 8; ++i) {
      const Pose pose{random_rotation(rng), random_unit_vector(rng) * uniform(rng, 0.0, 30.0)};
      SCOPED_TRACE("leaf " + std::to_string(leaf) + " " + describe(pose));
      FrontList front;
      ccd::distance_query(bvh_a, bvh_b, pose, ccd::root_front(bvh_a), ccd::kFullDepth, front);
      expect_front_covers_every_pair_once(bvh_a, bvh_b, front);
      expect_front_bounds_its_pairs(a, bvh_a, small_b, bvh_b, pose, front);
      // A front restarted at another pose, and fronts at each stop depth.
      const Pose other{random_rotation(rng), random_unit_vector(rng) * uniform(rng, 0.0, 30.0)};
      FrontList moved;
      ccd::distance_query(bvh_a, bvh_b, other, front, ccd::kFullDepth, moved);
      expect_front_covers_every_pair_once(bvh_a, bvh_b, moved);
      expect_front_bounds_its_pairs(a, bvh_a, small_b, bvh_b, other, moved);
      for (int level = 0; level <= h; level += 2) {
        FrontList shallow;
        ccd::distance_query(bvh_a, bvh_b, pose, ccd::root_front(bvh_a), level, shallow);
        expect_front_covers_every_pair_once(bvh_a, bvh_b, shallow);
        expect_front_bounds_its_pairs(a, bvh_a, small_b, bvh_b, pose, shallow);
      }
    }
  }
}

TEST(DistanceQuery, EmptyStartFrontAndSameTreeBothSides) {
  const Mesh a = sphere_mesh(5.0, 8, 10);
  const RssBvh bvh(a);
  FrontList front;
  const ccd::DistanceResult none = ccd::distance_query(bvh, bvh, Pose(), FrontList(), ccd::kFullDepth, front);
  EXPECT_TRUE(std::isinf(none.distance));
  EXPECT_TRUE(front.empty());
  // One hierarchy on both sides (RssCa shares it when both models are the same mesh).
  const Pose apart{Mat3::Identity(), Vec3(10.5, 0.3, 0.0)};
  const ccd::DistanceResult r = ccd::distance_query(bvh, bvh, apart, ccd::root_front(bvh), ccd::kFullDepth, front);
  expect_exact_distance(a, a, apart, r, all_pairs(a, a, apart));
}

// Checks that `bound` is a slab between the triangles below node ia of `a` (placed by
// `pose`) and below node ib of `b`: every vertex of a's side on its near side, every vertex
// of b's beyond it, never wider than their exact distance (distance <= 0: no normal). True
// when it separates them.
bool expect_slab_below_exact(const ccd::SlabBound& bound, const RssBvh& a, const TreeWalk& wa, std::int32_t ia,
                             const Pose& pose, const RssBvh& b, const TreeWalk& wb, std::int32_t ib) {
  double exact = INFINITY, max_a = -INFINITY, min_b = INFINITY;
  for (std::int32_t sa : wa.slots[ia]) {
    const Triangle ta = ccd::slot_triangle_at(a, sa, pose);
    for (const Vec3& v : ta.v) max_a = std::max(max_a, bound.normal.dot(v));
    for (std::int32_t sb : wb.slots[ib])
      exact = std::min(exact, ccd::triangle_distance(ta, ccd::slot_triangle_of(b, sb)).distance);
  }
  for (std::int32_t sb : wb.slots[ib])
    for (const Vec3& v : ccd::slot_triangle_of(b, sb).v) min_b = std::min(min_b, bound.normal.dot(v));
  EXPECT_LE(bound.distance, exact + 1e-9);
  if (bound.distance <= 0.0) {
    EXPECT_EQ(bound.normal.norm(), 0.0);
    return false;
  }
  EXPECT_NEAR(bound.normal.norm(), 1.0, 1e-9);
  EXPECT_GE(min_b - max_a, bound.distance - 1e-9);
  return true;
}

// A bound with one more axis against the same pair's bound without it: never narrower, and
// a true slab below the exact distance (expect_slab_below_exact); counts the pairs it
// separates and those it separates by more than the bound without it.
void expect_added_axis_holds(const ccd::SlabBound& without, const ccd::SlabBound& with, const RssBvh& a,
                             const TreeWalk& wa, std::int32_t ia, const Pose& pose, const RssBvh& b,
                             const TreeWalk& wb, std::int32_t ib, int* separated, int* wider) {
  ASSERT_GE(with.distance, without.distance);
  if (!expect_slab_below_exact(with, a, wa, ia, pose, b, wb, ib)) return;
  ++*separated;
  *wider += with.distance > without.distance + 1e-9;
}

TEST(NodePairBound, LongAxesAreASlabBelowTheExactDistance) {
  // The cross product of two volumes' long axes as a seventh separating axis: never above
  // the exact distance of the two nodes' triangles, a true slab (every vertex of the moving
  // node on its near side, every vertex of the fixed node beyond it), and, between the
  // slivers of two crossing cylinders, often wider than the six rectangle axes.
  const Mesh m = sliver_cylinder(5.0, 100.0, 60);
  const RssBvh a(m), b(m);
  const TreeWalk wa = walk(a), wb = walk(b);
  std::mt19937 rng(505);
  auto any_node = [&](const RssBvh& bvh) {
    return std::uniform_int_distribution<std::int32_t>(0, static_cast<std::int32_t>(bvh.nodes().size()) - 1)(rng);
  };
  int separated = 0, wider = 0;
  for (int i = 0; i < 3000; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    // The moving cylinder turned at random about its middle, which lies just over two radii
    // beside the fixed one's.
    Pose pose = random_pose(rng, 1.0);
    pose.translation = Vec3(10.5, 0.0, 50.0) + random_vector(rng, 1.0) - pose.rotation * Vec3(0.0, 0.0, 50.0);
    const std::int32_t ia = any_node(a), ib = any_node(b);
    ccd::PlacedNode pa(a.node(ia), &pose), pb(b.node(ib), nullptr);
    const ccd::SlabBound six = ccd::node_pair_bound(pa, pb, pose, INFINITY, false, false).slab;
    const ccd::SlabBound bound = ccd::node_pair_bound(pa, pb, pose, INFINITY, false, true).slab;
    expect_added_axis_holds(six, bound, a, wa, ia, pose, b, wb, ib, &separated, &wider);
  }
  EXPECT_GT(separated, 1000);
  EXPECT_GT(wider, 1000) << "the seventh axis never separated more than the six";
}

// A node of `bvh` (placed by `place`) with a bounding sphere of radius below `max_radius`
// that comes within a unit of `near`, drawn at random; after 200 draws, the last drawn.
std::int32_t node_near(const RssBvh& bvh, const Pose& place, const Vec3& near, double max_radius, std::mt19937& rng) {
  std::uniform_int_distribution<std::int32_t> any(0, static_cast<std::int32_t>(bvh.nodes().size()) - 1);
  std::int32_t i = any(rng);
  for (int tries = 0; tries < 200; ++tries, i = any(rng)) {
    const ccd::RssNode& n = bvh.node(i);
    if (n.sphere_radius() < max_radius &&
        (place.apply(n.center_point()) - near).norm() < n.sphere_radius() + 1.0)
      break;
  }
  return i;
}

TEST(NodePairBound, OriginLineIsASlabBelowTheExactDistance) {
  // The line through the two models' origins, each node cut by its ball about its origin:
  // never above the exact distance of the two nodes' triangles, a true slab, and, between
  // patches of two bumpy spheres that nearly touch (as two golf balls at the bounding
  // spheres' first contact, or a little past it), often wider than the six rectangle axes
  // and the long axes.
  const Mesh m = sphere_mesh(10.0, 16, 24, 0.02);
  const RssBvh a(m), b(m);
  const TreeWalk wa = walk(a), wb = walk(b);
  int hugging = 0;
  for (const ccd::RssNode& n : a.nodes()) hugging += n.hugs_origin_ball();
  EXPECT_GT(hugging, static_cast<int>(a.nodes().size()) / 4) << "a round model's nodes should hug their origin ball";
  std::mt19937 rng(606);
  std::uniform_real_distribution<double> gap(-0.3, 0.2);
  int separated = 0, wider = 0;
  for (int i = 0; i < 3000; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    Pose pose = random_pose(rng, 1.0);
    pose.translation = random_vector(rng, 1.0).normalized() * (2.0 * b.origin_sphere_radius() + gap(rng));
    const ccd::OriginLine line{-pose.translation.normalized(), pose.translation.norm()};
    const Vec3 contact = 0.5 * pose.translation;
    // Nodes of at most a few units, where the models come close.
    const std::int32_t ia = node_near(a, pose, contact, 4.0, rng), ib = node_near(b, Pose(), contact, 4.0, rng);
    ccd::PlacedNode pa(a.node(ia), &pose), pb(b.node(ib), nullptr);
    const ccd::SlabBound without = ccd::node_pair_bound(pa, pb, pose, INFINITY, false, true).slab;
    const ccd::SlabBound bound = ccd::node_pair_bound(pa, pb, pose, INFINITY, false, true, &line).slab;
    expect_added_axis_holds(without, bound, a, wa, ia, pose, b, wb, ib, &separated, &wider);
  }
  EXPECT_GT(separated, 300);
  EXPECT_GT(wider, 100) << "the origin line never separated more than the other axes";
}

// The greatest u.x over the vertices below node i: what OriginSupport must find.
double brute_support(const RssBvh& bvh, const TreeWalk& w, std::int32_t i, const Vec3& u) {
  double best = -INFINITY;
  for (const std::int32_t s : w.slots[i])
    for (const std::int32_t v : bvh.slot_triangle(s)) best = std::max(best, u.dot(bvh.vertex(v)));
  return best;
}

TEST(OriginSupport, IsTheGreatestReachOfANodesVertices) {
  // Every node asked, in any order, for many directions: exactly the greatest u.x over its
  // vertices (the search skips only children that cannot reach farther), never a value
  // left from an earlier direction, on a bumpy sphere (nodes that hug their ball, the
  // search's case) and on a soup (nodes that do not).
  for (const Mesh& m : {sphere_mesh(10.0, 24, 32, 0.05), random_triangle_soup(400, 5.0, 1.0, 11)}) {
    const RssBvh bvh(m);
    const TreeWalk w = walk(bvh);
    const auto nodes = static_cast<std::int32_t>(bvh.nodes().size());
    std::mt19937 rng(707);
    ccd::OriginSupport support;
    for (int d = 0; d < 200; ++d) {
      const Vec3 u = random_unit_vector(rng);
      support.reset(bvh, u);
      // Some directions ask every node from the root down (each answer remembered before
      // its parent asks), others a few nodes at random, deepest first.
      const int asked = d % 4 == 0 ? nodes : 8;
      for (int k = 0; k < asked; ++k) {
        const std::int32_t i = d % 4 == 0 ? k : std::uniform_int_distribution<std::int32_t>(0, nodes - 1)(rng);
        ASSERT_EQ(support.of(bvh.node(i)), brute_support(bvh, w, i, u)) << "direction " << d << ", node " << i;
      }
    }
  }
}

TEST(OriginBallReach, StopsEarlyOnlyAtOrBelowEnough) {
  // The support search asks only whether a node's cut ball reaches past the support found
  // (`enough`): the reach may then stop at the first cut that brings it there, still above
  // the node's vertices, and is the whole cut ball's wherever that lies beyond `enough`.
  const Mesh m = sphere_mesh(10.0, 24, 32, 0.05);
  const RssBvh bvh(m);
  const TreeWalk w = walk(bvh);
  std::mt19937 rng(708);
  std::uniform_int_distribution<std::int32_t> any(0, static_cast<std::int32_t>(bvh.nodes().size()) - 1);
  int stopped = 0;
  for (int k = 0; k < 2000; ++k) {
    const std::int32_t i = any(rng);
    const ccd::RssNode& n = bvh.node(i);
    const Vec3 u = random_unit_vector(rng);
    const double whole = ccd::origin_ball_reach(n, n.axes(), n.center_point(), u);
    const double vertices = brute_support(bvh, w, i, u);
    ASSERT_GE(whole, vertices);
    for (const double enough : {whole - 0.5, whole, whole + 0.5, vertices, 0.5 * (whole + vertices)}) {
      const double reach = ccd::origin_ball_reach(n, n.axes(), n.center_point(), u, enough);
      ASSERT_GE(reach, whole) << "a part of the cuts reaches no less than all of them";
      if (whole > enough) ASSERT_EQ(reach, whole);
      else ASSERT_LE(reach, enough);
      stopped += reach > whole;
    }
  }
  EXPECT_GT(stopped, 0) << "no reach stopped before its last cut";
}

TEST(NodeHulls, EveryHullKeptReachesAsFarAsItsNodesVertices) {
  // In every direction a kept hull reaches exactly as far as the vertices below its node (its
  // vertices are some of theirs, qhull's extreme points among them), so it holds the node's
  // triangles; nodes of at most max_vertices / 2 triangles, and hulls of more than
  // max_vertices vertices, are not kept. On a bumpy sphere, a soup, and a box whose flat
  // faces give few-vertex hulls to large nodes.
  for (const Mesh& m : {sphere_mesh(10.0, 24, 32, 0.05), random_triangle_soup(400, 5.0, 1.0, 11),
                        box_mesh(Vec3(3.0, 2.0, 1.0), 12)}) {
    const RssBvh bvh(m);
    const TreeWalk w = walk(bvh);
    int kept = 0;
    for (int max_vertices : {8, 128}) {
      const ccd::NodeHulls hulls(bvh, max_vertices);
      std::mt19937 rng(808);
      for (std::int32_t i = 0; i < static_cast<std::int32_t>(bvh.nodes().size()); ++i) {
        if (!hulls.has_hull(i)) continue;
        ++kept;
        const ccd::ConvexVertices h = hulls.hull(i);
        ASSERT_GT(static_cast<int>(w.slots[i].size()), max_vertices / 2);
        ASSERT_LE(h.count, max_vertices);
        for (int d = 0; d < 50; ++d) {
          const Vec3 u = random_unit_vector(rng);
          ASSERT_EQ(u.dot(h.at(ccd::support(h, u))), brute_support(bvh, w, i, u)) << "node " << i << ", direction " << d;
        }
      }
    }
    EXPECT_GT(kept, 0) << "no hull kept on a mesh of " << m.triangle_count() << " triangles";
  }
  EXPECT_THROW(ccd::NodeHulls(RssBvh(box_mesh(Vec3(1.0, 1.0, 1.0), 1)), 3), std::invalid_argument);
}

// Two bumpy spheres (nodes that hug their origin balls: the origin line's case) and their
// trees' walks.
struct BumpySpherePair {
  RssBvh a{sphere_mesh(10.0, 24, 32, 0.05)}, b{sphere_mesh(10.0, 24, 32, 0.05)};
  TreeWalk wa = walk(a), wb = walk(b);
};

// A pose of model `a` turned at random, its origin where the two models' origin spheres are
// `gap` apart (negative: overlapping), in a random direction from `b`'s.
Pose pose_at_sphere_gap(const RssBvh& a, const RssBvh& b, double gap, std::mt19937& rng) {
  Pose pose = random_pose(rng, 1.0);
  pose.translation = random_unit_vector(rng) * (a.origin_sphere_radius() + b.origin_sphere_radius() + gap);
  return pose;
}

// One node pair's bound with the origin line's cut balls alone and with `line`'s supports,
// each from nodes placed afresh (a placed node keeps its reach for the line it was asked
// along), at a split distance of a hundredth of the spheres' radii, as the search's.
struct OriginLineBounds {
  ccd::SlabBound cut, with_supports;
};
OriginLineBounds origin_line_bounds(const RssBvh& a, std::int32_t ia, const RssBvh& b, std::int32_t ib,
                                    const Pose& pose, const ccd::OriginLine& line) {
  const double split_distance = 0.01 * (a.node(ia).sphere_radius() + b.node(ib).sphere_radius());
  const ccd::OriginLine cut{line.direction, line.length};
  ccd::PlacedNode pa(a.node(ia), &pose), pb(b.node(ib), nullptr);
  ccd::PlacedNode qa(a.node(ia), &pose), qb(b.node(ib), nullptr);
  return {ccd::node_pair_bound(pa, pb, pose, split_distance, false, true, &cut).slab,
          ccd::node_pair_bound(qa, qb, pose, split_distance, false, true, &line).slab};
}

TEST(OriginSupport, BoundAlongAnotherDirectionHoldsTheNodesVertices) {
  // A support found along u bounds the node's vertices along any other unit w (its value
  // itself along u), and nothing is carried from an earlier direction or for a node not
  // found: on a bumpy sphere, directions a little or far away from u.
  const Mesh m = sphere_mesh(10.0, 24, 32, 0.05);
  const RssBvh bvh(m);
  const TreeWalk w = walk(bvh);
  const auto nodes = static_cast<std::int32_t>(bvh.nodes().size());
  std::mt19937 rng(717);
  std::uniform_int_distribution<std::int32_t> any(0, nodes - 1);
  ccd::OriginSupport support;
  int carried = 0;
  for (int d = 0; d < 100; ++d) {
    const Vec3 u = random_unit_vector(rng);
    support.reset(bvh, u);
    double bound = 0.0;
    ASSERT_TRUE(support.empty());
    ASSERT_FALSE(support.bound_along(bvh.node(any(rng)), u, &bound)) << "a support carried from another direction";
    const std::int32_t i = any(rng);
    const double found = support.of(bvh.node(i));
    ASSERT_TRUE(support.bound_along(bvh.node(i), u, &bound));
    EXPECT_EQ(bound, found);
    for (const double tilt : {1e-4, 1e-2, 0.3, 2.0}) {
      const Vec3 other = (u + tilt * random_unit_vector(rng)).normalized();
      ASSERT_TRUE(support.bound_along(bvh.node(i), other, &bound));
      EXPECT_GE(bound, brute_support(bvh, w, i, other) - 1e-12) << "direction " << d << ", node " << i;
      ++carried;
    }
  }
  EXPECT_EQ(carried, 400);
}

TEST(NodePairBound, SupportsCarriedToALaterTimeKeepTheOriginLineASlab) {
  // Supports searched at one pose, used without a search at a pose a little later (turned
  // and moved, as the search's later times are): the origin line is still a true slab
  // below the exact distance, and it often separates pairs the cut balls alone do not.
  const BumpySpherePair spheres;
  const auto& [a, b, wa, wb] = spheres;
  std::mt19937 rng(818);
  std::uniform_real_distribution<double> gap(-0.1, 0.1);
  ccd::OriginSupport support_a, support_b;
  int separated = 0, wider = 0;
  for (int i = 0; i < 2000; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const Pose searched = pose_at_sphere_gap(a, b, gap(rng), rng);
    const Vec3 u0 = -searched.translation.normalized();
    support_a.reset(a, searched.rotation.transpose() * u0);
    support_b.reset(b, -u0);
    const Vec3 contact = 0.5 * searched.translation;
    // Supports found as the search finds them: for nodes about the line, and below them.
    for (int k = 0; k < 8; ++k) {
      support_a.of(a.node(node_near(a, searched, contact, INFINITY, rng)));
      support_b.of(b.node(node_near(b, Pose(), contact, INFINITY, rng)));
    }
    Pose later = searched;
    later.rotation = Eigen::AngleAxisd(uniform(rng, 0.0, 0.05), random_unit_vector(rng)) * searched.rotation;
    later.translation += random_vector(rng, 0.05);
    const ccd::OriginLine carried{-later.translation.normalized(), later.translation.norm(), &support_a, &support_b, false};
    const std::int32_t ia = node_near(a, later, contact, INFINITY, rng), ib = node_near(b, Pose(), contact, INFINITY, rng);
    const OriginLineBounds bounds = origin_line_bounds(a, ia, b, ib, later, carried);
    if (!expect_slab_below_exact(bounds.with_supports, a, wa, ia, later, b, wb, ib)) continue;
    ++separated;
    wider += bounds.with_supports.distance > bounds.cut.distance + 1e-9;
  }
  EXPECT_GT(separated, 300);
  EXPECT_GT(wider, 100) << "the carried supports never widened the origin line";
}

TEST(NodePairBound, OriginSupportKeepsTheOriginLineASlabAndWidensIt) {
  // The origin line with each node's exact support along it, where the cut ball reaches
  // within the pair's split distance of the ball: never narrower than with the cut balls
  // alone, still a true slab below the exact distance, and, between two bumpy spheres
  // about where their bounding spheres touch (or a little past it), often wider.
  const BumpySpherePair spheres;
  const auto& [a, b, wa, wb] = spheres;
  std::mt19937 rng(808);
  std::uniform_real_distribution<double> gap(-0.2, 0.1);
  auto any_node = [&](const RssBvh& bvh) {
    return std::uniform_int_distribution<std::int32_t>(0, static_cast<std::int32_t>(bvh.nodes().size()) - 1)(rng);
  };
  ccd::OriginSupport support_a, support_b;
  int separated = 0, wider = 0;
  for (int i = 0; i < 3000; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const Pose pose = pose_at_sphere_gap(a, b, gap(rng), rng);
    const Vec3 u = -pose.translation.normalized();
    support_a.reset(a, pose.rotation.transpose() * u);
    support_b.reset(b, -u);
    const ccd::OriginLine exact{u, pose.translation.norm(), &support_a, &support_b};
    // Half the pairs about the line, where the two come close, the others anywhere: the
    // bound must hold for them too.
    const Vec3 contact = 0.5 * pose.translation;
    const std::int32_t ia = i % 2 == 0 ? node_near(a, pose, contact, INFINITY, rng) : any_node(a);
    const std::int32_t ib = i % 2 == 0 ? node_near(b, Pose(), contact, INFINITY, rng) : any_node(b);
    const OriginLineBounds bounds = origin_line_bounds(a, ia, b, ib, pose, exact);
    expect_added_axis_holds(bounds.cut, bounds.with_supports, a, wa, ia, pose, b, wb, ib, &separated, &wider);
  }
  EXPECT_GT(separated, 1000);
  EXPECT_GT(wider, 100) << "the exact supports never widened the origin line";
}

// ---------------------------------------------------------------- RSS-CA-ToC's leaf bound

TEST(LeafVertexBound, IsASlabBelowTheExactDistance) {
  // A close pair with a leaf, bounded by the leaf's own vertices along the other node's
  // normal: never above the exact distance of the pair's triangles, and a true slab (every
  // vertex of the moving side on its near side, every vertex of the fixed side beyond it),
  // a leaf of either model against nodes of every size.
  const Mesh ma = sphere_mesh(1.0, 12, 16, 0.15), mb = random_triangle_soup(300, 3.0, 0.8, 7);
  const RssBvh a(ma), b(mb);
  const TreeWalk wa = walk(a), wb = walk(b);
  std::vector<std::int32_t> leaves_a, leaves_b;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(a.nodes().size()); ++i)
    if (a.node(i).is_leaf()) leaves_a.push_back(i);
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(b.nodes().size()); ++i)
    if (b.node(i).is_leaf()) leaves_b.push_back(i);
  std::mt19937 rng(404);
  auto pick = [&](const std::vector<std::int32_t>& from) {
    return from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(rng)];
  };
  auto any_node = [&](const RssBvh& bvh) {
    return std::uniform_int_distribution<std::int32_t>(0, static_cast<std::int32_t>(bvh.nodes().size()) - 1)(rng);
  };
  int separated = 0;
  for (int i = 0; i < 3000; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const Pose pose = random_pose(rng, 3.0);
    const bool leaf_moves = i % 2 == 0;
    const std::int32_t ia = leaf_moves ? pick(leaves_a) : any_node(a);
    const std::int32_t ib = leaf_moves ? any_node(b) : pick(leaves_b);
    ccd::PlacedNode pa(a.node(ia), &pose), pb(b.node(ib), nullptr);
    const ccd::SlabBound bound = leaf_moves ? ccd::leaf_vertex_bound(a, a.node(ia), &pose, pb)
                                            : ccd::leaf_vertex_bound(b, b.node(ib), nullptr, pa);
    separated += expect_slab_below_exact(bound, a, wa, ia, pose, b, wb, ib);
  }
  EXPECT_GT(separated, 300);
}
