// Conservative advancement steps from motion bounds (thesis eqs. 3.1, 3.4, 3.5). The proof
// that each bound is conservative is in ccd/README.md ("Why the steps are safe").
#pragma once

#include "ccd/bvh.h"
#include "ccd/front_list.h"
#include "ccd/types.h"

namespace ccd {

// The moving model's motion in the fixed model's frame, per unit of time.
struct RelativeVelocity {
  Vec3 linear;   // of the model origin
  Vec3 angular;  // about the model origin
};

// Thesis eq. 3.4: an upper bound on how fast any point within `radius_bound` of the
// origin approaches along `normal`: v.n + |n x w| r. May be <= 0 (never approaches).
double motion_bound_directional(const RelativeVelocity& velocity, const Vec3& normal, double radius_bound);

// Thesis eq. 3.5: an upper bound on the speed of any point within `radius_bound` of the
// origin: |v| + r |w|.
double motion_bound_undirected(const RelativeVelocity& velocity, double radius_bound);

// Largest time step after which every front pair is still at least `clearance` apart,
// each pair bounded by eq. 3.4 with its own normal and node radius (stage 2). Infinity
// when no pair can close in.
double advancement_directional(const FrontList& front, const RssBvh& moving,
                               const RelativeVelocity& velocity, double clearance);

// The same with the undirected bound of each pair's own moving node (stage 3 with the
// maximum effective radius, thesis 3.5.2). `effective_radius` receives the radius r for
// which (d_min - clearance) / (|v| + r |w|) equals the step.
double advancement_effective_radius(const FrontList& front, const RssBvh& moving,
                                    const RelativeVelocity& velocity, double clearance,
                                    double distance, double* effective_radius);

}  // namespace ccd
