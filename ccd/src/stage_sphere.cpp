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
  const double t = sphere_reach_time(c0, v, reach);
  if (t > 1.0) return false;  // never within reach in [0, 1]
  state.t = t;
  return true;
}

}  // namespace ccd
