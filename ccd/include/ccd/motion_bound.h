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

// The first t >= 0 at which a sphere whose centre starts `start_offset` from a fixed
// centre and moves with `velocity` comes within `reach` of it (thesis eq. 3.2): 0 when it
// starts within reach, infinity when it never comes.
double sphere_reach_time(const Vec3& start_offset, const Vec3& velocity, double reach);

// How long a pair separated by a slab of width `room` + clearance, normal `normal`, keeps
// the clearance, from eq. 3.4 with the moving side within `radius_bound` of the model
// origin: room / (v.n + |n x w| radius_bound); infinity when that rate is <= 0.
double step_directional(const RelativeVelocity& velocity, const Vec3& normal, double radius_bound, double room);

// The same from the moving side's own centre: the side lies within `radius` of a point
// `center_offset` from the model origin (fixed frame, at the step's start). Along n a
// point gains at most alpha s + beta s^2 over a time s, alpha = n.(v + w x c) + |n x w|
// radius, beta = |w|^2 |c| / 2 (ccd/README.md, "The bound about a centre"); the step is
// the first s where that reaches `room`. Never larger than eq. 3.4's rate at s = 0,
// but free of the model radius: a small side far from the origin that slides along n
// gets a long step.
double step_about_center(const RelativeVelocity& velocity, const Vec3& normal, const Vec3& center_offset,
                         double radius, double room);

// How a front entry bounds its CA step: eq. 3.4 with its slab normal (stage 2, and stage 3
// with the directional bound) or eq. 3.5 with its own radius (the maximum effective
// radius, thesis 3.5.2); each keeps `clearance`.
struct StepRule {
  bool directional;
  RelativeVelocity velocity;
  double clearance;
};

// One entry's step by `rule`: 0 when it is within the clearance already, infinity when it
// cannot close in.
double front_entry_step(const FrontNode& entry, const StepRule& rule);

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
