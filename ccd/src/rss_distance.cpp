// Distance between two rectangle swept spheres: the distance of their rectangles less
// both radii. For disjoint rectangles the closest pair is an edge-edge pair or a vertex
// against the other's face; crossing rectangles are caught by an edge piercing the other.
#include <algorithm>
#include <cmath>

#include "ccd/rss.h"

namespace ccd {
namespace {

struct Rectangle {
  Vec3 vertex[4];  // in order around the rectangle
  Vec3 edge[4];    // vertex[i] + [0, 1] edge[i] is the i-th side
  Vec3 e0, e1, normal;
  double l0, l1;
  Vec3 corner;

  explicit Rectangle(const Rss& r)
      : e0(r.axes.col(0)), e1(r.axes.col(1)), normal(r.axes.col(2)), l0(r.length[0]), l1(r.length[1]), corner(r.corner) {
    edge[0] = l0 * e0;
    edge[1] = l1 * e1;
    edge[2] = -edge[0];
    edge[3] = -edge[1];
    vertex[0] = corner;
    vertex[1] = corner + edge[0];
    vertex[2] = vertex[1] + edge[1];
    vertex[3] = corner + edge[1];
  }

  // The foot of x on the rectangle's plane, when it falls inside the rectangle.
  bool project_inside(const Vec3& x, Vec3* foot) const {
    const Vec3 d = x - corner;
    const double s = d.dot(e0), t = d.dot(e1);
    if (s < 0.0 || s > l0 || t < 0.0 || t > l1) return false;
    *foot = corner + s * e0 + t * e1;
    return true;
  }

  bool pierced_by(const Vec3& p, const Vec3& q, Vec3* hit) const {
    const double dp = normal.dot(p - corner), dq = normal.dot(q - corner);
    if ((dp > 0.0 && dq > 0.0) || (dp < 0.0 && dq < 0.0) || dp == dq) return false;
    return project_inside(p + (dp / (dp - dq)) * (q - p), hit);
  }
};

}  // namespace

ClosestPoints rectangle_distance(const Rss& rss_a, const Rss& rss_b) {
  const Rectangle a(rss_a), b(rss_b);
  double best = INFINITY;
  Vec3 best_a = Vec3::Zero(), best_b = Vec3::Zero();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s, t;
      const double d = segment_distance_squared(a.vertex[i], a.edge[i], b.vertex[j], b.edge[j], &s, &t);
      if (d < best) {
        best = d;
        best_a = a.vertex[i] + s * a.edge[i];
        best_b = b.vertex[j] + t * b.edge[j];
      }
    }
  if (best == 0.0) return {0.0, best_a, best_b};
  Vec3 foot;
  for (const Vec3& x : a.vertex)
    if (b.project_inside(x, &foot)) {
      const double d = (x - foot).squaredNorm();
      if (d < best) best = d, best_a = x, best_b = foot;
    }
  for (const Vec3& x : b.vertex)
    if (a.project_inside(x, &foot)) {
      const double d = (x - foot).squaredNorm();
      if (d < best) best = d, best_a = foot, best_b = x;
    }
  if (best == 0.0) return {0.0, best_a, best_b};
  for (int i = 0; i < 4; ++i) {
    if (b.pierced_by(a.vertex[i], a.vertex[(i + 1) % 4], &foot)) return {0.0, foot, foot};
    if (a.pierced_by(b.vertex[i], b.vertex[(i + 1) % 4], &foot)) return {0.0, foot, foot};
  }
  return {std::sqrt(best), best_a, best_b};
}

ClosestPoints rss_distance(const Rss& a, const Rss& b) {
  ClosestPoints c = rectangle_distance(a, b);
  const double gap = c.distance - a.radius - b.radius;
  if (gap <= 0.0) {  // overlapping: a common point lies on the segment between the cores
    const double reach = a.radius + b.radius;
    const Vec3 common = reach > 0.0 ? Vec3(c.point_a + (a.radius / reach) * (c.point_b - c.point_a)) : c.point_a;
    return {0.0, common, common};
  }
  const Vec3 n = (c.point_b - c.point_a) / c.distance;
  c.point_a += a.radius * n;
  c.point_b -= b.radius * n;
  c.distance = gap;
  return c;
}

}  // namespace ccd
