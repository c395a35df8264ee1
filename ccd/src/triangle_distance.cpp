// Exact triangle-triangle distance. For disjoint triangles the closest pair is either
// an edge-edge pair or a vertex against the other triangle's face; when no such pair
// is at distance 0 the triangles can still cross, and then an edge of one pierces the
// other (checked last). An edge pair whose closest points leave each triangle on its own
// side of them is the answer at once (PQP's TriDist; on the golf ball's shoot-1 this took
// the function's instructions from 2.49 to 0.95 million: ccd/README.md gives the argument,
// ccd/MEASUREMENTS.md the measurements).
#include <cmath>

#include "ccd/triangle_distance.h"

namespace ccd {
namespace {

// The point of triangle t's plane closest to x, when it falls inside t (t not degenerate).
bool project_inside(const Triangle& t, const Vec3& normal, const Vec3& x, Vec3* foot) {
  const Vec3 p = x - normal * normal.dot(x - t.v[0]);
  for (int i = 0; i < 3; ++i) {
    const Vec3& u = t.v[i];
    const Vec3& w = t.v[(i + 1) % 3];
    if (normal.dot((w - u).cross(p - u)) < 0.0) return false;
  }
  *foot = p;
  return true;
}

// Where segment [p, q] crosses triangle t (t not degenerate), if it does.
bool segment_pierces(const Triangle& t, const Vec3& normal, const Vec3& p, const Vec3& q, Vec3* hit) {
  const double dp = normal.dot(p - t.v[0]);
  const double dq = normal.dot(q - t.v[0]);
  if ((dp > 0.0 && dq > 0.0) || (dp < 0.0 && dq < 0.0) || dp == dq) return false;
  const Vec3 x = p + (dp / (dp - dq)) * (q - p);
  return project_inside(t, normal, x, hit);
}

// Unit normal, or zero for a zero-area triangle.
Vec3 unit_normal(const Triangle& t) {
  const Vec3 n = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]);
  const double length = n.norm();
  return length > 0.0 ? Vec3(n / length) : Vec3::Zero();
}

}  // namespace

ClosestPoints triangle_distance(const Triangle& a, const Triangle& b) {
  // Squared distances until the end, to take one square root.
  ClosestPoints best{std::numeric_limits<double>::infinity(), Vec3::Zero(), Vec3::Zero()};
  const Vec3 edge_a[3] = {a.v[1] - a.v[0], a.v[2] - a.v[1], a.v[0] - a.v[2]};
  const Vec3 edge_b[3] = {b.v[1] - b.v[0], b.v[2] - b.v[1], b.v[0] - b.v[2]};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s, t;
      const double d = segment_distance_squared(a.v[i], edge_a[i], b.v[j], edge_b[j], &s, &t);
      const Vec3 p = a.v[i] + s * edge_a[i], q = b.v[j] + t * edge_b[j];
      // The two edges' closest points p, q: every point x of edge i has (x - p).(q - p) <= 0
      // and every y of edge j (y - q).(q - p) >= 0 (each point is the nearest of its edge to
      // the other). When each triangle's third vertex keeps its side too, so do the
      // triangles, the convex hulls of their vertices, and no two points of them are closer
      // than |q - p| (PQP's TriDist, Larsen et al. 1999).
      const Vec3 v = q - p;
      if (v.dot(a.v[(i + 2) % 3] - p) <= 0.0 && v.dot(b.v[(j + 2) % 3] - q) >= 0.0) return {std::sqrt(d), p, q};
      if (d < best.distance) best = {d, p, q};
    }
  if (best.distance == 0.0) return best;

  const Vec3 na = unit_normal(a);
  const Vec3 nb = unit_normal(b);
  Vec3 foot;
  if (nb.squaredNorm() > 0.0)
    for (const Vec3& x : a.v)
      if (project_inside(b, nb, x, &foot)) {
        const double d = (x - foot).squaredNorm();
        if (d < best.distance) best = {d, x, foot};
      }
  if (na.squaredNorm() > 0.0)
    for (const Vec3& x : b.v)
      if (project_inside(a, na, x, &foot)) {
        const double d = (x - foot).squaredNorm();
        if (d < best.distance) best = {d, foot, x};
      }
  if (best.distance == 0.0) return best;

  Vec3 hit;
  for (int i = 0; i < 3; ++i) {
    if (nb.squaredNorm() > 0.0 && segment_pierces(b, nb, a.v[i], a.v[(i + 1) % 3], &hit)) return {0.0, hit, hit};
    if (na.squaredNorm() > 0.0 && segment_pierces(a, na, b.v[i], b.v[(i + 1) % 3], &hit)) return {0.0, hit, hit};
  }
  best.distance = std::sqrt(best.distance);
  return best;
}

}  // namespace ccd
