// The support function of a convex vertex set (its farthest vertex along a direction):
// hill climbing over the hull's vertex adjacency for large hulls, as FAST's GJK does
// (Zhang, Lee and Kim 2006, sec. 4, after Ehmann and Lin 2001), else a linear scan.
#pragma once

#include <cstdint>

#include "ccd/types.h"

namespace ccd {

// The convex hull of count points: points[0 .. count), or, with an index, points[index[0]],
// ..., points[index[count - 1]] (a node's vertices picked from its model's, repeats
// allowed). With adjacency, the neighbours of vertex i are adjacency[adjacency_start[i] ..
// adjacency_start[i + 1]) (indices into the set): the edges of the hull's triangulated
// boundary.
struct ConvexVertices {
  const Vec3* points;
  std::int32_t count;
  const std::int32_t* adjacency_start = nullptr;  // null: no adjacency, scan
  const std::int32_t* adjacency = nullptr;
  const std::int32_t* index = nullptr;  // null: the points in order

  const Vec3& at(std::int32_t i) const { return points[index != nullptr ? index[i] : i]; }
};

// Index of a vertex maximising v.direction. Hill climbing from `start` moves to a better
// neighbour until none is: on the edge graph of a convex polytope a local maximum is the
// global one.
std::int32_t support(const ConvexVertices& set, const Vec3& direction, std::int32_t start = 0);

}  // namespace ccd
