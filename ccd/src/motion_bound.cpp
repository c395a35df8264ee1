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

double advancement_directional(const FrontList& front, const RelativeVelocity& velocity, double clearance) {
  double step = std::numeric_limits<double>::infinity();
  for (const FrontNode& n : front) {
    const double room = n.distance - clearance;
    if (room <= 0.0) return 0.0;
    // A positive distance always comes with a slab normal; without one, undirected is safe.
    const double bound = n.normal.squaredNorm() > 0.0 ? motion_bound_directional(velocity, n.normal, n.radius_a)
                                                      : motion_bound_undirected(velocity, n.radius_a);
    if (bound > 0.0) step = std::min(step, room / bound);
  }
  return step;
}

double advancement_effective_radius(const FrontList& front, const RelativeVelocity& velocity, double clearance,
                                    double* effective_radius) {
  double step = std::numeric_limits<double>::infinity();
  double least = std::numeric_limits<double>::infinity();
  for (const FrontNode& n : front) {
    const double room = n.distance - clearance;
    if (room <= 0.0) return 0.0;
    least = std::min(least, n.distance);
    const double bound = motion_bound_undirected(velocity, n.radius_a);
    if (bound > 0.0) step = std::min(step, room / bound);
  }
  if (effective_radius != nullptr) {
    const double w = velocity.angular.norm();
    *effective_radius = (w > 0.0 && std::isfinite(step))
                            ? std::max(0.0, ((least - clearance) / step - velocity.linear.norm()) / w)
                            : 0.0;
  }
  return step;
}

}  // namespace ccd
