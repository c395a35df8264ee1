// The rectangle swept sphere (RSS) of PQP: a rectangle swept by a sphere of radius r.
#pragma once

#include <vector>

#include "ccd/segment_distance.h"
#include "ccd/types.h"

namespace ccd {

struct Rss {
  Vec3 corner = Vec3::Zero();     // a corner of the rectangle
  Mat3 axes = Mat3::Identity();   // columns: the rectangle's edges e0, e1 and its normal
  double length[2] = {0.0, 0.0};  // the rectangle spans corner + [0, l0] e0 + [0, l1] e1
  double radius = 0.0;

  Vec3 center() const { return corner + 0.5 * (length[0] * axes.col(0) + length[1] * axes.col(1)); }
  // Radius of a sphere about center() that holds the whole RSS.
  double bounding_radius() const;
  Rss transformed(const Mat3& rotation, const Vec3& translation) const;
};

// PCA fit of the points (as PQP): the normal is the direction of least spread, the
// rectangle is shrunk as far as every point stays within the radius. Every point is
// inside the returned RSS.
Rss rss_fit(const std::vector<Vec3>& points);
// The same, with the caller's scratch (a hierarchy's build fits many sets).
Rss rss_fit(const std::vector<Vec3>& points, std::vector<Vec3>& scratch);

// Distance from a point to the rectangle (the core, radius ignored).
double rectangle_point_distance(const Rss& rss, const Vec3& x);

// Distance between two rectangles (the RSS cores), with closest points; 0 when they cross.
ClosestPoints rectangle_distance(const Rss& a, const Rss& b);

// Distance between two RSS given in one frame: a lower bound on the distance of anything
// inside them, exact for the volumes. Points are on the volumes' surfaces (or a common
// point when they overlap).
ClosestPoints rss_distance(const Rss& a, const Rss& b);

}  // namespace ccd
