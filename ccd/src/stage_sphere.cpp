// Stage 1: closed-form first contact of two bounding spheres (thesis eq. 3.2).
#include <cmath>

#include "stages.h"

namespace ccd {

bool stage_sphere(QueryState& state) {
  state.result.stats.iterations[0] = 1;
  // The moving sphere is centred on the model origin, so the rotation leaves it fixed and
  // only the origin's straight path matters: |c0 + t v - c| = r_moving + r_fixed + threshold.
  const Vec3 c0 = state.motion.start.translation - state.fixed.sphere_center();
  const Vec3 v = state.velocity.linear;
  const double reach = state.moving.origin_sphere_radius() + state.fixed.sphere_radius() + state.threshold;
  const double c = c0.squaredNorm() - reach * reach;
  if (c <= 0.0) {  // within reach at t = 0
    state.t = 0.0;
    return true;
  }
  const double a = v.squaredNorm();
  const double b = 2.0 * v.dot(c0);
  const double discriminant = b * b - 4.0 * a * c;
  if (a == 0.0 || b >= 0.0 || discriminant < 0.0) return false;  // still, receding or passing wide
  // The smaller root, in the form that does not cancel: 2c / (-b + sqrt(disc)).
  const double t = 2.0 * c / (-b + std::sqrt(discriminant));
  if (t > 1.0) return false;
  state.t = t;
  return true;
}

}  // namespace ccd
