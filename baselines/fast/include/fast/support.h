// The support function of a convex vertex set (its farthest vertex along a direction):
// hill climbing over the hull's vertex adjacency for large hulls, as FAST's GJK does
// (Zhang, Lee and Kim 2006, sec. 4, after Ehmann and Lin 2001), else a linear scan.
#pragma once

#include <cstdint>

#include "ccd/types.h"

namespace fast {

// The convex hull of count points. With adjacency, the neighbours of vertex i are
// adjacency[adjacency_start[i] .. adjacency_start[i + 1]) (indices into points): the
// edges of the hull's triangulated boundary.
struct ConvexVertices {
  const ccd::Vec3* points;
  std::int32_t count;
  const std::int32_t* adjacency_start = nullptr;  // null: no adjacency, scan
  const std::int32_t* adjacency = nullptr;
};

// Index of a vertex maximising v.direction. Hill climbing from `start` moves to a better
// neighbour until none is: on the edge graph of a convex polytope a local maximum is the
// global one.
std::int32_t support(const ConvexVertices& set, const ccd::Vec3& direction, std::int32_t start = 0);

}  // namespace fast
