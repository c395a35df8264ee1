// Rigid poses and the linear interpolating motion of scenario.md.
#pragma once

#include "ccd/types.h"

namespace ccd {

// x_world = rotation * x_model + translation.
struct Pose {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();

  Vec3 apply(const Vec3& x) const { return rotation * x + translation; }
  Pose inverse() const;
  Pose operator*(const Pose& other) const;  // this after other
};

// scenario.md: the origin moves on a straight line, p(t) = (1 - t) p0 + t p1, and the
// orientation turns at a constant rate about a fixed axis, R(t) = Rot(axis, t angle) R0.
struct LinearMotion {
  Pose start;
  Vec3 end_translation = Vec3::Zero();
  Vec3 spin_axis = Vec3::UnitX();  // unit
  double spin_angle = 0.0;

  Pose at(double t) const;
  Vec3 linear_velocity() const { return end_translation - start.translation; }
  Vec3 angular_velocity() const { return spin_axis * spin_angle; }

  // The same motion seen from a frame that does not move (x_frame = frame^-1 x_world):
  // it keeps the form above, with the axis and the line mapped into the frame.
  LinearMotion relative_to(const Pose& frame) const;
};

// LinearMotion::at for many times of one motion, by Rodrigues' formula with the spin
// axis' cross-product matrix K applied to the start rotation once:
// R(t) = R0 + sin(t s) K R0 + (1 - cos(t s)) K^2 R0 (the same rotation, other rounding).
class MotionSampler {
 public:
  explicit MotionSampler(const LinearMotion& motion);
  Pose at(double t) const;

 private:
  Mat3 start_, turn_, bend_;  // R0, K R0, K^2 R0
  Vec3 from_, to_;
  double angle_;
};

}  // namespace ccd
