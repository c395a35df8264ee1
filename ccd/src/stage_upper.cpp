// Stage 2: conservative advancement on the upper levels of the hierarchies (Algorithm 3.1).
#include <algorithm>
#include <cmath>
#include <limits>

#include "stages.h"

namespace ccd {

bool stage_upper(QueryState& state, FrontList& front, FrontList& scratch) {
  const int h = std::max(state.moving.depth(), state.fixed.depth());
  int level = static_cast<int>(state.options.upper_start * h);
  const int last_level = std::max(level, static_cast<int>(state.options.upper_stop * h));
  QueryStats& stats = state.result.stats;
  front = root_front(state.moving);
  double previous = std::numeric_limits<double>::infinity();
  for (;;) {
    if (state.out_of_iterations()) {
      state.result.status = QueryStatus::iteration_limit;
      return false;
    }
    const FrontAging aging{state.velocity, state.t};
    // Clearance = threshold: no time where the models come within it is stepped over.
    const StepRule rule{true, state.velocity, state.threshold};
    const DistanceResult d =
        distance_query(state.moving, state.fixed, state.motion.at(state.t), front, level, scratch,
                       state.options.front_aging ? &aging : nullptr, INFINITY, {&rule, state.max_front_entries});
    front.swap(scratch);
    if (!d.front_complete) front = root_front(state.moving);  // too large to keep: start over
    ++stats.iterations[1];
    stats.bv_tests += d.bv_tests;
    // Below the threshold the volumes no longer separate anything: the exact stage decides.
    if (d.distance <= state.threshold) return true;
    const double step = d.step;
    if (state.t + step >= 1.0) return false;
    state.t += step;
    if (level >= last_level) return true;
    if (d.distance <= previous) ++level;  // closing in: a finer level pays
    previous = d.distance;
  }
}

}  // namespace ccd
