// Distance between two RSS hierarchies by depth-first traversal with the running minimum
// (as PQP), started from any front and returning the front it stops at.
#pragma once

#include <cstdint>
#include <limits>

#include "ccd/bvh.h"
#include "ccd/front_list.h"
#include "ccd/motion.h"
#include "ccd/motion_bound.h"

namespace ccd {

struct DistanceResult {
  double distance = std::numeric_limits<double>::infinity();
  std::int32_t tri_a = -1;  // mesh triangle indices; -1 when no triangle pair was reached
  std::int32_t tri_b = -1;
  Vec3 point_a = Vec3::Zero();  // closest points, in the fixed model's frame
  Vec3 point_b = Vec3::Zero();
  std::int64_t bv_tests = 0;
  std::int64_t tri_tests = 0;
  // Nodes of the returned front that were already in the start front unchanged.
  std::int64_t kept_front_nodes = 0;
  // With FrontKeeping::step: the least CA step over the whole front (kept or not).
  double step = std::numeric_limits<double>::infinity();
  // False when the front outgrew FrontKeeping::max_entries: the returned front is then a
  // part of it, no cover, and must not start another query.
  bool front_complete = true;
};

// What the query keeps of the front it stops at. RSS-CA's steps are the least over the
// front of each entry's own step, so the query can compute them as entries are made, and a
// front too large to keep is dropped rather than held (issue: fronts of near misses grew to
// hundreds of thousands of entries).
struct FrontKeeping {
  const StepRule* step = nullptr;  // compute DistanceResult::step with this rule
  std::size_t max_entries = std::numeric_limits<std::size_t>::max();
};

// Stop depth that means "go down to the triangles".
constexpr int kFullDepth = std::numeric_limits<std::int16_t>::max();

// Lets a query skip re-testing a start pair whose stored bound, lowered by how far the
// moving model can have moved since it held, still prunes the pair: over a time s the
// geometry below node a moves at most s (|v| + |w| R_a) (thesis eq. 3.5 with the node's
// radius), so the pair's distance, and the slab behind its normal, shrink by no more.
struct FrontAging {
  RelativeVelocity velocity;
  double time;  // the time of `a_to_b` on the motion
};

// `a_to_b` maps the moving model's coordinates into the fixed model's frame. Nodes at
// depth `stop_depth` are treated as leaves: the pair's RSS distance stands for its
// geometry and no triangle is tested. With kFullDepth the result is the exact distance.
// `start` must be a front of these two trees (root_front() for a fresh query); the
// pair with the smallest stored distance is traversed first, for an early tight bound.
// The stopping front is written to `front` (cleared first; may not alias `start`).
// Without `aging` every start pair is tested again. With a finite `cutoff` only pairs
// closer than it are looked for (a known contact's distance): when none is, the result
// keeps distance = cutoff and no triangle pair (tri_a = -1). With `long_axes`, a pair the
// six rectangle axes leave below the minimum is tried along the cross product of the two
// long axes too (node_pair_bound.h): the same distance, fewer pairs where slivers cross.
DistanceResult distance_query(const RssBvh& a, const RssBvh& b, const Pose& a_to_b,
                              const FrontList& start, int stop_depth, FrontList& front,
                              const FrontAging* aging = nullptr,
                              double cutoff = std::numeric_limits<double>::infinity(),
                              const FrontKeeping& keeping = {}, bool long_axes = false);

// The front of a fresh query: the root pair.
FrontList root_front(const RssBvh& moving);

}  // namespace ccd
