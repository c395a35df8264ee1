#include "ccd/motion.h"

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
