#include <algorithm>
#include <cmath>
#include <limits>

#include "ccd/motion_bound.h"

namespace ccd {

double motion_bound_directional(const RelativeVelocity& velocity, const Vec3& normal, double radius_bound) {
  // n.(v + w x r) = v.n + r.(n x w) <= v.n + |n x w| |r|, and |r| <= radius_bound at all
  // times since the rotation is about the model origin (thesis eq. 3.4, kept signed).
  return velocity.linear.dot(normal) + normal.cross(velocity.angular).norm() * radius_bound;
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

double step_directional(const RelativeVelocity& velocity, const Vec3& normal, double radius_bound, double room) {
  const double rate = motion_bound_directional(velocity, normal, radius_bound);
  return rate > 0.0 ? room / rate : std::numeric_limits<double>::infinity();
}

double step_about_center(const RelativeVelocity& velocity, const Vec3& normal, const Vec3& center_offset,
                         double radius, double room) {
  // A point x = c + u, |u| <= radius, moves at v + w x c(s) + w x u(s); along n that is at
  // most n.(v + w x c(s)) + |n x w| radius, and n.(w x c(s)) changes at the rate
  // n.(w x (w x c(s))), at most |w|^2 |c| in size (c turns about the origin at |w|).
  const double alpha = normal.dot(velocity.linear + velocity.angular.cross(center_offset)) +
                       normal.cross(velocity.angular).norm() * radius;
  const double beta = 0.5 * velocity.angular.squaredNorm() * center_offset.norm();
  if (beta == 0.0) return alpha > 0.0 ? room / alpha : std::numeric_limits<double>::infinity();
  // alpha s + beta s^2 = room, the positive root in the form that does not cancel.
  return 2.0 * room / (alpha + std::sqrt(alpha * alpha + 4.0 * beta * room));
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

double advancement_directional(const FrontList& front, const RelativeVelocity& velocity, double clearance) {
  const StepRule rule{true, velocity, clearance};
  double step = std::numeric_limits<double>::infinity();
  for (const FrontNode& n : front) step = std::min(step, front_entry_step(n, rule));
  return step;
}

double advancement_effective_radius(const FrontList& front, const RelativeVelocity& velocity, double clearance,
                                    double* effective_radius) {
  const StepRule rule{false, velocity, clearance};
  double step = std::numeric_limits<double>::infinity();
  double least = std::numeric_limits<double>::infinity();
  for (const FrontNode& n : front) {
    least = std::min(least, n.distance);
    step = std::min(step, front_entry_step(n, rule));
  }
  if (step == 0.0) return 0.0;
  if (effective_radius != nullptr) {
    const double w = velocity.angular.norm();
    *effective_radius = (w > 0.0 && std::isfinite(step))
                            ? std::max(0.0, ((least - clearance) / step - velocity.linear.norm()) / w)
                            : 0.0;
  }
  return step;
}

}  // namespace ccd
