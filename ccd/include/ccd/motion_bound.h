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

// How fast the moving side of a pair can close in along its slab normal n, for a step of
// any room (RSS-CA-ToC's steps: a pair separated by a slab of width room + clearance keeps
// the clearance for step(room)). Two bounds, each safe, the larger step taken:
// - eq. 3.4 with the moving side within `radius_bound` of the model origin: a gain of at
//   most rate s over a time s, rate = v.n + |n x w| radius_bound;
// - about the moving side's own centre (`center_offset` from the model origin, fixed
//   frame, at the step's start; the side within `radius` of it): at most alpha s + beta s^2,
//   alpha = n.(v + w x c) + |n x w| radius, beta = |w|^2 |c| / 2 (ccd/README.md, "The
//   bound about a centre"). Never larger than eq. 3.4's rate at s = 0, but free of the
//   model radius: a small side far from the origin that slides along n gets a long step.
// (With no normal to go by, eq. 3.5's speed bound: undirected().)
class ApproachBound {
 public:
  static ApproachBound undirected(const RelativeVelocity& velocity, double radius_bound);
  ApproachBound(const RelativeVelocity& velocity, const Vec3& normal, double radius_bound);
  ApproachBound(const RelativeVelocity& velocity, const Vec3& normal, double radius_bound, const Vec3& center_offset,
                double radius);
  // The time the gain takes to reach `room`; infinity when the side cannot close in.
  double step(double room) const;
  // Whether the gain over `duration` stays within `room`, by either bound: step(room) >=
  // duration, up to rounding, without the root.
  bool stays_within(double room, double duration) const {
    return rate_ * duration <= room || (about_center_ && (alpha_ + beta_ * duration) * duration <= room);
  }

 private:
  explicit ApproachBound(double rate) : rate_(rate) {}
  double rate_;
  bool about_center_ = false;
  double alpha_ = 0.0, beta_ = 0.0;
};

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

}  // namespace ccd
