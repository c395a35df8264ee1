// GJK distance between two convex vertex sets (Gilbert, Johnson and Keerthi 1988), warm
// started from the simplex of the last call on the same pair, as FAST's convex-convex
// distance is between conservative advancement iterations.
#pragma once

#include <cstdint>

#include "ccd/types.h"
#include "ccd/convex_support.h"

namespace ccd {

// Support point index pairs of the last simplex (at most three: a fourth means overlap).
struct GjkSimplex {
  std::int32_t size = 0;
  std::int32_t a[3];
  std::int32_t b[3];
};

struct GjkResult {
  double lower_bound;  // <= the distance of the two hulls; 0 when they may overlap
  // Unit direction from A to B with b.n - a.n >= lower_bound for every a in A, b in B: the
  // hulls lie in half-spaces lower_bound apart along n (the direction of the motion bound).
  Vec3 normal;
  int iterations;
};

// A is placed by x -> rotation x + translation, B as given. `simplex` is the warm start on
// entry (size 0: none, then `guess` is a first direction from A to B, and the slab the
// first support finds along it is the first lower bound) and the last simplex on return;
// the support function starts hill climbing from the warm start's vertices (FAST's
// coherence between iterations). Iterates until the gap between the upper and lower bounds
// is at most `tolerance` + 1e-3 of the distance, or, with `decided_at` >= 0, until the
// bounds decide on which side of it the distance lies (the lower bound above it, or the
// upper bound, the length of the simplex's closest point, at or below it): a caller that
// only compares the distance with one value needs no more.
GjkResult gjk_distance(const ConvexVertices& a, const Mat3& rotation, const Vec3& translation,
                       const ConvexVertices& b, GjkSimplex& simplex, const Vec3& guess, double tolerance,
                       double decided_at = -1.0);

}  // namespace ccd
