// The three stages of an RSS-CA query (thesis Figure 3.1), sharing one query state.
// Internal to the library.
#pragma once

#include "ccd/distance_query.h"
#include "ccd/motion_bound.h"
#include "ccd/rssca.h"

namespace ccd {

struct QueryState {
  const RssBvh& moving;
  const RssBvh& fixed;
  const RssCaOptions& options;
  LinearMotion motion;         // the moving model in the fixed model's frame
  RelativeVelocity velocity;   // of that motion
  double threshold;
  std::size_t max_front_entries;  // per front (RssCaOptions::front_budget)
  double t = 0.0;              // how far the query has safely advanced
  CcdResult& result;

  bool out_of_iterations() const { return result.stats.total_iterations() >= options.max_iterations; }
};

// Stage 1 (thesis 3.3): advances t to the first time the bounding spheres come within
// the threshold. Returns false when they never do in [0, 1]: no contact.
bool stage_sphere(QueryState& state);

// Stage 2 (Algorithm 3.1): CA on the levels upper_start * h to upper_stop * h with the
// directional bound. Returns false when t reaches 1 (no contact) or the iteration limit
// is hit; else `front` holds the front to start stage 3 from. `scratch` is workspace.
bool stage_upper(QueryState& state, FrontList& front, FrontList& scratch);

// Stage 3 (Algorithms 3.2 and 3.3): CA with the exact distance from `upper_front`,
// tracking its own front. Fills the result: a contact, or none in [0, 1].
void stage_exact(QueryState& state, const FrontList& upper_front, FrontList& front, FrontList& scratch);

}  // namespace ccd
