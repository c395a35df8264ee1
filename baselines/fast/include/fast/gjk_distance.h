// GJK distance between two convex vertex sets (Gilbert, Johnson and Keerthi 1988), warm
// started from the simplex of the last call on the same pair, as FAST's convex-convex
// distance is between conservative advancement iterations.
#pragma once

#include <cstdint>

#include "ccd/types.h"
#include "fast/support.h"

namespace fast {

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
  ccd::Vec3 normal;
  int iterations;
};

// A is placed by x -> rotation x + translation, B as given. `simplex` is the warm start on
// entry (size 0: none, then `guess` is a first direction from A to B) and the last simplex
// on return; the support function starts hill climbing from the warm start's vertices
// (FAST's coherence between iterations). Iterates until the gap between the upper and lower bounds is at most
// `tolerance` + 1e-3 of the distance.
GjkResult gjk_distance(const ConvexVertices& a, const ccd::Mat3& rotation, const ccd::Vec3& translation,
                       const ConvexVertices& b, GjkSimplex& simplex, const ccd::Vec3& guess, double tolerance);

}  // namespace fast
