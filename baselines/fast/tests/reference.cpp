#include "reference.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ccd/triangle_distance.h"

namespace fast_test {
namespace {

struct Posed {
  std::vector<ccd::Triangle> triangles;
  std::vector<ccd::Vec3> centres;
  std::vector<double> radii;  // of a sphere about each centre holding the triangle
};

Posed posed(const ccd::Mesh& m, const ccd::Pose& pose) {
  Posed p;
  for (const auto& t : m.triangles) {
    ccd::Triangle tri{{pose.apply(m.vertices[t[0]]), pose.apply(m.vertices[t[1]]), pose.apply(m.vertices[t[2]])}};
    const ccd::Vec3 c = (tri.v[0] + tri.v[1] + tri.v[2]) / 3.0;
    double r = 0.0;
    for (const ccd::Vec3& v : tri.v) r = std::max(r, (v - c).norm());
    p.triangles.push_back(tri);
    p.centres.push_back(c);
    p.radii.push_back(r);
  }
  return p;
}

}  // namespace

double mesh_distance(const ccd::Mesh& a, const ccd::Pose& pose_a, const ccd::Mesh& b, const ccd::Pose& pose_b) {
  const Posed pa = posed(a, pose_a), pb = posed(b, pose_b);
  double best = INFINITY;
  for (std::size_t i = 0; i < pa.triangles.size(); ++i)
    for (std::size_t j = 0; j < pb.triangles.size(); ++j) {
      // Skipping a pair whose spheres are farther apart than the best keeps it exhaustive.
      if ((pa.centres[i] - pb.centres[j]).norm() - pa.radii[i] - pb.radii[j] >= best) continue;
      best = std::min(best, ccd::triangle_distance(pa.triangles[i], pb.triangles[j]).distance);
    }
  return best;
}

bool certified_above(const ccd::Mesh& moving, const ccd::LinearMotion& motion, const ccd::Mesh& fixed,
                     const ccd::Pose& fixed_pose, double t0, double t1, double level) {
  double r_max = 0.0;
  for (const ccd::Vec3& v : moving.vertices) r_max = std::max(r_max, v.norm());
  const double speed = motion.linear_velocity().norm() + motion.angular_velocity().norm() * r_max;
  auto distance = [&](double t) { return mesh_distance(moving, motion.at(t), fixed, fixed_pose); };
  struct Interval {
    double t0, t1, d0, d1;
  };
  std::vector<Interval> todo{{t0, t1, distance(t0), distance(t1)}};
  while (!todo.empty()) {
    const Interval i = todo.back();
    todo.pop_back();
    if (i.d0 <= level || i.d1 <= level) return false;
    if ((i.d0 + i.d1 - speed * (i.t1 - i.t0)) / 2.0 > level) continue;
    if (i.t1 - i.t0 < 1e-10) return false;
    const double tm = 0.5 * (i.t0 + i.t1), dm = distance(tm);
    todo.push_back({i.t0, tm, i.d0, dm});
    todo.push_back({tm, i.t1, dm, i.d1});
  }
  return true;
}

}  // namespace fast_test
