// Brute-force reference for the FCL tests: exhaustive triangle-pair distance at a pose,
// and first contact times by dense time sampling and bisection.
#pragma once

#include <cstdint>

#include "ccd/mesh.h"
#include "ccd/method.h"
#include "ccd/triangle_distance.h"

namespace baselines::test {

struct MeshDistance {
  double distance;
  std::int32_t tri_a, tri_b;
  ccd::Vec3 point_a, point_b;  // world
};

ccd::Triangle world_triangle(const ccd::Mesh& mesh, std::int32_t tri, const ccd::Pose& pose);

// Every triangle pair of `a` at `pose_a` against `b` at `pose_b`.
MeshDistance brute_distance(const ccd::Mesh& a, const ccd::Pose& pose_a, const ccd::Mesh& b, const ccd::Pose& pose_b);

// Distance from `point` to the triangle `tri` of `mesh` at `pose`.
double point_triangle_distance(const ccd::Vec3& point, const ccd::Mesh& mesh, std::int32_t tri, const ccd::Pose& pose);

struct ReferenceContact {
  double min_sampled_distance;  // over the samples
  // No point of the moving model moves farther than this between two samples, so the
  // distance over [0, 1] is at least min_sampled_distance - sample_motion.
  double sample_motion;
  bool reaches_threshold;
  double t_thr;  // first time the distance is at most the threshold (when reached)
  bool touches;
  double t_touch;  // first time the distance is 0 (when touching)
};

// `samples` + 1 evenly spaced times, then bisection inside the first interval that crosses.
ReferenceContact reference_contact(const ccd::Mesh& moving, const ccd::Mesh& fixed, const ccd::CcdQuery& query,
                                   int samples);

}  // namespace baselines::test
