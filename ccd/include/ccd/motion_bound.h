// Conservative advancement steps from motion bounds (thesis eqs. 3.1, 3.4, 3.5). The proof
// that each bound is conservative is in ccd/README.md ("Why the steps are safe").
#pragma once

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

// Largest time step after which every front entry is still at least `clearance` apart,
// each entry bounded by eq. 3.4 with its own slab normal and radius (stage 2, and stage 3
// with the directional bound). Infinity when no entry can close in.
double advancement_directional(const FrontList& front, const RelativeVelocity& velocity, double clearance);

// The same with the undirected bound of each entry's own radius (stage 3 with the maximum
// effective radius, thesis 3.5.2). `effective_radius`, when given, receives the radius r
// for which eq. 3.5 with the front's least distance gives the same step.
double advancement_effective_radius(const FrontList& front, const RelativeVelocity& velocity, double clearance,
                                    double* effective_radius = nullptr);

}  // namespace ccd
