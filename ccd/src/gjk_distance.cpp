#include "ccd/gjk_distance.h"

#include <cmath>

namespace ccd {
namespace {

constexpr int kMaxIterations = 64;

// Points of the Minkowski difference A - B with the vertex indices they come from.
struct Simplex {
  Vec3 w[4];
  std::int32_t a[4];
  std::int32_t b[4];
  int size = 0;

  // Keeps the listed points, given in increasing order, so copying forward is safe.
  void keep(std::initializer_list<int> which) {
    int n = 0;
    for (int k : which) {
      w[n] = w[k];
      a[n] = a[k];
      b[n] = b[k];
      ++n;
    }
    size = n;
  }
};

// The closest to the origin of the points offered, with the sub-simplex each came from.
struct ClosestOf {
  Vec3 point = Vec3::Zero();
  Simplex simplex;
  double squared_distance = INFINITY;

  void offer(const Simplex& from, const Vec3& v) {
    if (!(v.squaredNorm() < squared_distance)) return;
    squared_distance = v.squaredNorm();
    point = v;
    simplex = from;
  }
};

// Closest point to the origin of segment (w0, w1); reduces the simplex to the feature.
Vec3 closest_segment(Simplex& s) {
  const Vec3 ab = s.w[1] - s.w[0];
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? -s.w[0].dot(ab) / len2 : 0.0;
  if (t <= 0.0) {
    s.keep({0});
    return s.w[0];
  }
  if (t >= 1.0) {
    s.keep({1});
    return s.w[0];
  }
  return s.w[0] + t * ab;
}

// Closest point to the origin of triangle (w0, w1, w2) by its Voronoi regions (Ericson,
// Real-Time Collision Detection 5.1.5), reducing the simplex to the closest feature.
Vec3 closest_triangle(Simplex& s) {
  const Vec3 &a = s.w[0], &b = s.w[1], &c = s.w[2];
  const Vec3 ab = b - a, ac = c - a;
  const double d1 = -ab.dot(a), d2 = -ac.dot(a);
  if (d1 <= 0.0 && d2 <= 0.0) {
    s.keep({0});
    return s.w[0];
  }
  const double d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= 0.0 && d4 <= d3) {
    s.keep({1});
    return s.w[0];
  }
  const double d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= 0.0 && d5 <= d6) {
    s.keep({2});
    return s.w[0];
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0) {
    const Vec3 v = a + (d1 / (d1 - d3)) * ab;
    s.keep({0, 1});
    return v;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0) {
    const Vec3 v = a + (d2 / (d2 - d6)) * ac;
    s.keep({0, 2});
    return v;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 && (d4 - d3) + (d5 - d6) > 0.0) {
    const Vec3 v = b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    s.keep({1, 2});
    return v;
  }
  const double denom = va + vb + vc;
  if (denom > 1e-12 * ab.cross(ac).norm() * (ab.norm() + ac.norm()) && denom > 0.0)
    return a + (vb / denom) * ab + (vc / denom) * ac;
  // Collinear points: the closest of the three edges.
  ClosestOf best;
  for (const auto& [i, j] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
    Simplex e = s;
    e.keep({i, j});
    best.offer(e, closest_segment(e));
  }
  s = best.simplex;
  return best.point;
}

// Closest point to the origin of the tetrahedron: zero when it holds the origin, else the
// closest point of the faces the origin is outside of (all faces when it is flat).
Vec3 closest_tetrahedron(Simplex& s) {
  static constexpr int kFaces[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
  const double volume = (s.w[1] - s.w[0]).cross(s.w[2] - s.w[0]).dot(s.w[3] - s.w[0]);
  const double scale = (s.w[1] - s.w[0]).norm() + (s.w[2] - s.w[0]).norm() + (s.w[3] - s.w[0]).norm();
  const bool flat = std::abs(volume) <= 1e-12 * scale * scale * scale;
  ClosestOf best;
  best.simplex = s;
  for (const auto& f : kFaces) {
    const Vec3 n = (s.w[f[1]] - s.w[f[0]]).cross(s.w[f[2]] - s.w[f[0]]);
    const double origin_side = -n.dot(s.w[f[0]]);
    const double opposite_side = n.dot(s.w[f[3]] - s.w[f[0]]);
    if (!flat && origin_side * opposite_side >= 0.0) continue;  // origin on the inner side
    Simplex t = s;
    t.keep({f[0], f[1], f[2]});
    best.offer(t, closest_triangle(t));
  }
  s = best.simplex;
  return best.point;  // zero with the full tetrahedron kept when no face faces the origin
}

Vec3 closest_to_origin(Simplex& s) {
  switch (s.size) {
    case 1: return s.w[0];
    case 2: return closest_segment(s);
    case 3: return closest_triangle(s);
    default: return closest_tetrahedron(s);
  }
}

}  // namespace

GjkResult gjk_distance(const ConvexVertices& a, const Mat3& rotation, const Vec3& translation,
                       const ConvexVertices& b, GjkSimplex& warm, const Vec3& guess, double tolerance,
                       double decided_at) {
  const Mat3 to_a = rotation.transpose();
  auto point = [&](std::int32_t ia, std::int32_t ib) {
    return Vec3(rotation * a.at(ia) + translation - b.at(ib));
  };
  // Hill climbing starts from the last support vertices.
  std::int32_t start_a = warm.size > 0 ? warm.a[0] : 0, start_b = warm.size > 0 ? warm.b[0] : 0;
  // The support point of A - B in direction -v: A's farthest along -v, B's along v.
  auto add_support = [&](Simplex& s, const Vec3& v) {
    s.a[s.size] = start_a = support(a, to_a * (-v), start_a);
    s.b[s.size] = start_b = support(b, v, start_b);
    s.w[s.size] = point(s.a[s.size], s.b[s.size]);
    ++s.size;
  };

  Simplex s;
  for (int k = 0; k < warm.size; ++k) {
    s.a[k] = warm.a[k];
    s.b[k] = warm.b[k];
    s.w[k] = point(warm.a[k], warm.b[k]);
  }
  s.size = warm.size;
  GjkResult r{0.0, guess.normalized(), 0};
  bool have_normal = false;
  bool decided = false;
  if (s.size == 0) {
    add_support(s, -guess);
    // The first support pairs A's farthest point along the guess with B's nearest, so the
    // hulls are -n.w0 apart along n = guess / |guess|: a slab before any iteration.
    const double lower = -r.normal.dot(s.w[0]);
    if (lower > 0.0) {
      r.lower_bound = lower;
      have_normal = true;
      decided = decided_at >= 0.0 && lower > decided_at;
    }
  }
  while (!decided) {
    const Vec3 v = closest_to_origin(s);
    const double vv = v.squaredNorm();
    if (s.size == 4 || !(vv > 0.0)) break;  // the hulls overlap (or touch): bound 0
    const double vnorm = std::sqrt(vv);
    add_support(s, v);
    ++r.iterations;
    // Every point x of A - B has v.x >= v.w: the hulls are v.w / |v| apart along v.
    const double lower = v.dot(s.w[s.size - 1]) / vnorm;
    if (lower > r.lower_bound || !have_normal) {
      r.lower_bound = std::max(0.0, lower);
      r.normal = -v / vnorm;
      have_normal = true;
    }
    bool repeated = false;
    for (int k = 0; k + 1 < s.size; ++k) repeated |= s.a[k] == s.a[s.size - 1] && s.b[k] == s.b[s.size - 1];
    decided = decided_at >= 0.0 && (r.lower_bound > decided_at || vnorm <= decided_at);
    if (repeated || decided || vnorm - r.lower_bound <= tolerance + 1e-3 * vnorm || r.iterations >= kMaxIterations) {
      --s.size;  // the new point adds nothing to keep
      break;
    }
  }
  warm.size = std::min(s.size, 3);
  for (int k = 0; k < warm.size; ++k) {
    warm.a[k] = s.a[k];
    warm.b[k] = s.b[k];
  }
  return r;
}

}  // namespace ccd
