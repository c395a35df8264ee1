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
  Vec3 e0, e1, normal;
  double l0, l1;
  Vec3 corner;

  explicit Rectangle(const Rss& r)
      : e0(r.axes.col(0)), e1(r.axes.col(1)), normal(r.axes.col(2)), l0(r.length[0]), l1(r.length[1]), corner(r.corner) {
    vertex[0] = corner;
    vertex[1] = corner + l0 * e0;
    vertex[2] = vertex[1] + l1 * e1;
    vertex[3] = corner + l1 * e1;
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
  ClosestPoints best{INFINITY, Vec3::Zero(), Vec3::Zero()};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const ClosestPoints c = segment_distance(a.vertex[i], a.vertex[(i + 1) % 4], b.vertex[j], b.vertex[(j + 1) % 4]);
      if (c.distance < best.distance) best = c;
    }
  if (best.distance == 0.0) return best;
  Vec3 foot;
  for (const Vec3& x : a.vertex)
    if (b.project_inside(x, &foot)) {
      const double d = (x - foot).norm();
      if (d < best.distance) best = {d, x, foot};
    }
  for (const Vec3& x : b.vertex)
    if (a.project_inside(x, &foot)) {
      const double d = (x - foot).norm();
      if (d < best.distance) best = {d, foot, x};
    }
  if (best.distance == 0.0) return best;
  for (int i = 0; i < 4; ++i) {
    if (b.pierced_by(a.vertex[i], a.vertex[(i + 1) % 4], &foot)) return {0.0, foot, foot};
    if (a.pierced_by(b.vertex[i], b.vertex[(i + 1) % 4], &foot)) return {0.0, foot, foot};
  }
  return best;
}

ClosestPoints rss_distance(const Rss& a, const Rss& b) {
  ClosestPoints c = rectangle_distance(a, b);
  const double gap = c.distance - a.radius - b.radius;
  if (gap <= 0.0) {
    c.distance = 0.0;
    c.point_b = c.point_a;
    return c;
  }
  const Vec3 n = (c.point_b - c.point_a) / c.distance;
  c.point_a += a.radius * n;
  c.point_b -= b.radius * n;
  c.distance = gap;
  return c;
}

}  // namespace ccd
