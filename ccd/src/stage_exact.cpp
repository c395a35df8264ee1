// Stage 3: conservative advancement with the exact distance (Algorithms 3.2 and 3.3).
#include <algorithm>
#include <cmath>

#include "stages.h"

namespace ccd {

void stage_exact(QueryState& state, const FrontList& upper_front, FrontList& front, FrontList& scratch) {
  const RssCaOptions& options = state.options;
  QueryStats& stats = state.result.stats;
  const double clearance = options.contact_margin * state.threshold;
  const double undirected_bound = motion_bound_undirected(state.velocity, state.moving.origin_sphere_radius());
  bool tracking = false;  // start from the last exact front instead of the stage-2 front
  bool at_end = false;
  front.clear();
  for (;;) {
    if (state.out_of_iterations()) {
      state.result.status = QueryStatus::iteration_limit;
      return;
    }
    const FrontList& start = tracking ? front : upper_front;
    const FrontAging aging{state.velocity, state.t};
    const StepRule rule{options.exact_bound == ExactStepBound::directional, state.velocity, clearance};
    const bool per_entry = options.exact_bound != ExactStepBound::model_radius;
    const DistanceResult d =
        distance_query(state.moving, state.fixed, state.motion.at(state.t), start, kFullDepth, scratch,
                       options.front_aging ? &aging : nullptr, INFINITY,
                       {per_entry ? &rule : nullptr, state.max_front_entries});
    ++stats.iterations[2];
    stats.bv_tests += d.bv_tests;
    stats.tri_tests += d.tri_tests;
    if (d.distance <= state.threshold) {
      CcdResult& r = state.result;
      r.collide = true;
      r.toc = state.t;
      r.distance = d.distance;
      r.tri_moving = d.tri_a;
      r.tri_fixed = d.tri_b;
      r.point_moving = d.point_a;  // fixed model frame; the caller maps them to world
      r.point_fixed = d.point_b;
      return;
    }
    if (at_end) return;  // no contact in [0, 1]

    // Each entry's own radius (effective, thesis 3.5.2) or slab (directional), or eq. 3.5
    // with the model's radius.
    double step = d.step;
    if (!per_entry && undirected_bound > 0.0) step = (d.distance - clearance) / undirected_bound;
    if (options.front_tracking) {
      // Thesis 3.5.1: keep tracking while the front changes little between iterations; a
      // front too large to keep (FrontKeeping) cannot be tracked.
      const double change = tracking ? 1.0 - static_cast<double>(d.kept_front_nodes) / scratch.size()
                                     : front_change(front, scratch);
      tracking = d.front_complete && change < options.tracking_change;
    }
    front.swap(scratch);
    // The step keeps every pair `clearance` apart up to t + step; the end of the interval
    // is checked like any other time, so a contact at t = 1 is found too.
    if (state.t + step >= 1.0) {
      state.t = 1.0;
      at_end = true;
    } else {
      state.t += step;
    }
  }
}

}  // namespace ccd
