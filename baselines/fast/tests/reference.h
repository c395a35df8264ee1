// Brute-force references for the FAST-like baseline's tests.
#pragma once

#include "ccd/mesh.h"
#include "ccd/motion.h"

namespace fast_test {

// Exhaustive triangle-pair distance of the two posed meshes.
double mesh_distance(const ccd::Mesh& a, const ccd::Pose& pose_a, const ccd::Mesh& b, const ccd::Pose& pose_b);

// True when the distance of `moving` along `motion` to `fixed` at `fixed_pose` provably
// exceeds `level` on all of [t0, t1]: on an interval with end distances d0, d1 and speed
// bound L = |v| + |w| r_max, the distance is at least (d0 + d1 - L (t1 - t0)) / 2;
// intervals are halved until that bound certifies them (false if they get too short).
bool certified_above(const ccd::Mesh& moving, const ccd::LinearMotion& motion, const ccd::Mesh& fixed,
                     const ccd::Pose& fixed_pose, double t0, double t1, double level);

}  // namespace fast_test
