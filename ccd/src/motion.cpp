#include "ccd/motion.h"

#include <cmath>

namespace ccd {

Pose Pose::inverse() const {
  Pose p;
  p.rotation = rotation.transpose();
  p.translation = -(p.rotation * translation);
  return p;
}

Pose Pose::operator*(const Pose& other) const {
  Pose p;
  p.rotation = rotation * other.rotation;
  p.translation = rotation * other.translation + translation;
  return p;
}

Pose LinearMotion::at(double t) const {
  Pose p;
  p.rotation = Eigen::AngleAxisd(t * spin_angle, spin_axis).toRotationMatrix() * start.rotation;
  p.translation = (1.0 - t) * start.translation + t * end_translation;
  return p;
}

MotionSampler::MotionSampler(const LinearMotion& motion)
    : start_(motion.start.rotation), from_(motion.start.translation), to_(motion.end_translation),
      angle_(motion.spin_angle) {
  const Vec3& a = motion.spin_axis;
  Mat3 k;
  k << 0.0, -a.z(), a.y(),
       a.z(), 0.0, -a.x(),
       -a.y(), a.x(), 0.0;
  turn_ = k * start_;
  bend_ = k * turn_;
}

Pose MotionSampler::at(double t) const {
  const double angle = t * angle_;
  Pose p;
  p.rotation = start_ + std::sin(angle) * turn_ + (1.0 - std::cos(angle)) * bend_;
  p.translation = (1.0 - t) * from_ + t * to_;
  return p;
}

LinearMotion LinearMotion::relative_to(const Pose& frame) const {
  // frame^-1 * (Rot(a, t s) R0 x + p(t)) = Rot(F^T a, t s) (F^T R0) x + F^T (p(t) - f).
  const Pose inverse_frame = frame.inverse();
  LinearMotion m;
  m.start = inverse_frame * start;
  m.end_translation = inverse_frame.apply(end_translation);
  m.spin_axis = inverse_frame.rotation * spin_axis;
  m.spin_angle = spin_angle;
  return m;
}

}  // namespace ccd
