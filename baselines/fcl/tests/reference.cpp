#include "reference.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace baselines::test {

ccd::Triangle world_triangle(const ccd::Mesh& mesh, std::int32_t tri, const ccd::Pose& pose) {
  const auto& t = mesh.triangles[tri];
  return {{pose.apply(mesh.vertices[t[0]]), pose.apply(mesh.vertices[t[1]]), pose.apply(mesh.vertices[t[2]])}};
}

MeshDistance brute_distance(const ccd::Mesh& a, const ccd::Pose& pose_a, const ccd::Mesh& b, const ccd::Pose& pose_b) {
  std::vector<ccd::Triangle> world_b;
  for (std::size_t j = 0; j < b.triangles.size(); ++j) world_b.push_back(world_triangle(b, static_cast<std::int32_t>(j), pose_b));
  MeshDistance best{std::numeric_limits<double>::infinity(), -1, -1, {}, {}};
  for (std::size_t i = 0; i < a.triangles.size(); ++i) {
    const ccd::Triangle ta = world_triangle(a, static_cast<std::int32_t>(i), pose_a);
    for (std::size_t j = 0; j < world_b.size(); ++j) {
      const ccd::ClosestPoints c = ccd::triangle_distance(ta, world_b[j]);
      if (c.distance < best.distance)
        best = {c.distance, static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), c.point_a, c.point_b};
    }
  }
  return best;
}

double point_triangle_distance(const ccd::Vec3& point, const ccd::Mesh& mesh, std::int32_t tri, const ccd::Pose& pose) {
  return ccd::triangle_distance({{point, point, point}}, world_triangle(mesh, tri, pose)).distance;
}

namespace {

// First time in (lo, hi] where `reached` holds, given it fails at lo and holds at hi.
double bisect(double lo, double hi, const std::function<bool(double)>& reached) {
  for (int i = 0; i < 45 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    (reached(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

ReferenceContact reference_contact(const ccd::Mesh& moving, const ccd::Mesh& fixed, const ccd::CcdQuery& query,
                                   int samples) {
  auto distance_at = [&](double t) { return brute_distance(moving, query.moving.at(t), fixed, query.fixed).distance; };
  double radius = 0.0;
  for (const ccd::Vec3& v : moving.vertices) radius = std::max(radius, v.norm());
  const double dt = 1.0 / samples;

  ReferenceContact r{std::numeric_limits<double>::infinity(),
                     (query.moving.linear_velocity().norm() + std::abs(query.moving.spin_angle) * radius) * dt,
                     false, 1.0, false, 1.0};
  double previous = 0.0;
  for (int k = 0; k <= samples; ++k) {
    const double t = k * dt, d = distance_at(t);
    r.min_sampled_distance = std::min(r.min_sampled_distance, d);
    if (!r.reaches_threshold && d <= query.threshold) {
      r.reaches_threshold = true;
      r.t_thr = k == 0 ? 0.0 : bisect(previous, t, [&](double s) { return distance_at(s) <= query.threshold; });
    }
    if (d == 0.0) {
      r.touches = true;
      r.t_touch = k == 0 ? 0.0 : bisect(previous, t, [&](double s) { return distance_at(s) == 0.0; });
      break;
    }
    previous = t;
  }
  return r;
}

}  // namespace baselines::test
