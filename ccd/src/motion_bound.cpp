#include <algorithm>
#include <cmath>
#include <limits>

#include "ccd/motion_bound.h"

namespace ccd {
namespace {

// |n x w|, as scalars (every step of the searches takes it; Eigen's cross product went
// through memory).
double cross_norm(const Vec3& n, const Vec3& w) {
  const double x = n.y() * w.z() - n.z() * w.y(), y = n.z() * w.x() - n.x() * w.z(), z = n.x() * w.y() - n.y() * w.x();
  return std::sqrt(x * x + y * y + z * z);
}

}  // namespace

double motion_bound_directional(const RelativeVelocity& velocity, const Vec3& normal, double radius_bound) {
  // n.(v + w x r) = v.n + r.(n x w) <= v.n + |n x w| |r|, and |r| <= radius_bound at all
  // times since the rotation is about the model origin (thesis eq. 3.4, kept signed).
  return velocity.linear.dot(normal) + cross_norm(normal, velocity.angular) * radius_bound;
}

double motion_bound_undirected(const RelativeVelocity& velocity, double radius_bound) {
  // |v + w x r| <= |v| + |w| |r| (thesis eq. 3.5).
  return velocity.linear.norm() + velocity.angular.norm() * radius_bound;
}

double sphere_reach_time(const Vec3& start_offset, const Vec3& velocity, double reach) {
  // |c0 + t v| = reach: the smaller root of a quadratic.
  const double c = start_offset.squaredNorm() - reach * reach;
  if (c <= 0.0) return 0.0;  // within reach at t = 0
  const double a = velocity.squaredNorm();
  const double b = 2.0 * velocity.dot(start_offset);
  const double discriminant = b * b - 4.0 * a * c;
  if (a == 0.0 || b >= 0.0 || discriminant < 0.0) return std::numeric_limits<double>::infinity();  // still, receding or passing wide
  // In the form that does not cancel: 2c / (-b + sqrt(disc)).
  return 2.0 * c / (-b + std::sqrt(discriminant));
}

ApproachBound ApproachBound::undirected(const RelativeVelocity& velocity, double radius_bound) {
  return ApproachBound(motion_bound_undirected(velocity, radius_bound));
}

ApproachBound::ApproachBound(const RelativeVelocity& velocity, const Vec3& normal, double radius_bound)
    : rate_(motion_bound_directional(velocity, normal, radius_bound)) {}

ApproachBound::ApproachBound(const RelativeVelocity& velocity, const Vec3& normal, double radius_bound,
                             const Vec3& center_offset, double radius)
    : about_center_(true) {
  const Vec3& n = normal;
  const Vec3& w = velocity.angular;
  const Vec3& c = center_offset;
  const double turn = cross_norm(n, w);
  rate_ = velocity.linear.dot(normal) + turn * radius_bound;  // eq. 3.4, as motion_bound_directional
  // A point x = c + u, |u| <= radius, moves at v + w x c(s) + w x u(s); along n that is at
  // most n.(v + w x c(s)) + |n x w| radius, and n.(w x c(s)) changes at the rate
  // n.(w x (w x c(s))), at most |w|^2 |c| in size (c turns about the origin at |w|).
  // w x c as scalars, as cross_norm.
  const double wc_x = w.y() * c.z() - w.z() * c.y(), wc_y = w.z() * c.x() - w.x() * c.z(),
               wc_z = w.x() * c.y() - w.y() * c.x();
  const Vec3& v = velocity.linear;
  alpha_ = n.x() * (v.x() + wc_x) + n.y() * (v.y() + wc_y) + n.z() * (v.z() + wc_z) + turn * radius;
  beta_ = 0.5 * w.squaredNorm() * std::sqrt(c.x() * c.x() + c.y() * c.y() + c.z() * c.z());
}

double ApproachBound::step(double room) const {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const double directional = rate_ > 0.0 ? room / rate_ : kNever;
  // alpha s + beta s^2 >= alpha s: with alpha >= rate the centre's step is never the longer.
  if (!about_center_ || alpha_ >= rate_) return directional;
  // alpha s + beta s^2 = room: the positive root, in the form that does not cancel.
  const double centered = beta_ == 0.0 ? (alpha_ > 0.0 ? room / alpha_ : kNever)
                                       : 2.0 * room / (alpha_ + std::sqrt(alpha_ * alpha_ + 4.0 * beta_ * room));
  return std::max(directional, centered);
}

double front_entry_step(const FrontNode& n, const StepRule& rule) {
  const double room = n.distance - rule.clearance;
  if (room <= 0.0) return 0.0;
  // A positive distance always comes with a slab normal; without one, undirected is safe.
  const double bound = rule.directional && n.normal.squaredNorm() > 0.0
                           ? motion_bound_directional(rule.velocity, n.normal, n.radius_a)
                           : motion_bound_undirected(rule.velocity, n.radius_a);
  return bound > 0.0 ? room / bound : std::numeric_limits<double>::infinity();
}

}  // namespace ccd
