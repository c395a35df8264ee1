// Shared helpers of the test suites: deterministic random geometry, small meshes made in
// code, motions of the scenario's form, and brute-force references that do not use the
// library's hierarchy, RSS code or distance query (only ccd::triangle_distance, which
// test_distance checks on its own).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "ccd/mesh.h"
#include "ccd/method.h"
#include "ccd/motion.h"
#include "ccd/rss.h"
#include "ccd/triangle_distance.h"

namespace ccd_test {

using ccd::Mat3;
using ccd::Mesh;
using ccd::Pose;
using ccd::Triangle;
using ccd::Vec3;

// ---------------------------------------------------------------- random geometry
// Every generator takes the engine by reference, so a test is reproducible from its seed.
double uniform(std::mt19937& rng, double lo, double hi);
Vec3 random_vector(std::mt19937& rng, double half_extent);  // uniform in a cube
Vec3 random_unit_vector(std::mt19937& rng);
Vec3 random_point_in_ball(std::mt19937& rng, double radius);
Mat3 random_rotation(std::mt19937& rng);
Pose random_pose(std::mt19937& rng, double translation_half_extent);
// A triangle with vertices within `size` of `center`.
Triangle random_triangle(std::mt19937& rng, const Vec3& center, double size);

// ---------------------------------------------------------------- meshes made in code
// `count` triangles of size up to `max_size` with centres uniform in a cube of half side
// `extent`: no shared vertices, intersections allowed.
Mesh random_triangle_soup(int count, double extent, double max_size, std::uint32_t seed);
// Closed 2-manifolds: a UV sphere (2 * slices * (stacks - 1) triangles, outward winding;
// `bumps` > 0 scales the radius by 1 + bumps sin(3 azimuth) sin(2 polar), so the surface is
// no longer convex), a subdivided icosahedron with its vertices on the sphere
// (20 * 4^subdivisions triangles), a torus about the z axis (2 * major * minor triangles),
// and an axis-aligned box with each face a subdivisions x subdivisions grid
// (12 * subdivisions^2 triangles).
Mesh sphere_mesh(double radius, int stacks, int slices, double bumps = 0.0);
Mesh icosphere_mesh(double radius, int subdivisions);
Mesh torus_mesh(double major_radius, double minor_radius, int major_segments, int minor_segments);
Mesh box_mesh(const Vec3& half_size, int subdivisions);
// A cylinder's side along z from 0 to `length`, as CAD exporters write a shaft: one band of
// `slices` quads, each two sliver triangles as long as the cylinder (open at both ends).
Mesh sliver_cylinder(double radius, double length, int slices);
// The same triangles, each with its own three vertices (as STL files store them).
Mesh unwelded_mesh(const Mesh& mesh);
// `mesh` with a fin on the first edge of triangle `triangle`: one more triangle from that
// edge to a new vertex `apex`, so the edge has three faces and the fin's other two edges
// one each (not a 2-manifold any more).
Mesh with_fin(const Mesh& mesh, std::size_t triangle, const Vec3& apex);
// Appends `part` moved by `offset` to `into` (vertices are not shared).
void append_mesh(Mesh& into, const Mesh& part, const Vec3& offset = Vec3::Zero());
// Max |x| over the vertices the triangles use: the reach of the model from its origin.
double max_vertex_norm(const Mesh& mesh);

// ---------------------------------------------------------------- motions
// The scenario's "shoot" motion: the origin goes from about -distance * u to about
// +distance * u (u a random direction), each end jittered by up to `jitter` per axis;
// the orientation turns by `spin_angle` about a random axis from a random start.
ccd::LinearMotion random_shoot_motion(std::mt19937& rng, double distance = 150.0, double jitter = 25.0,
                                      double spin_angle = 0.78539816339744831);
// The motion `local` described in a frame that sits at `frame` in the world.
ccd::LinearMotion motion_in_frame(const ccd::LinearMotion& local, const Pose& frame);
// A readable, exactly reproducible description (17 digits) for failure messages.
std::string describe(const ccd::LinearMotion& motion);
std::string describe(const Pose& pose);
std::string describe(const ccd::CcdQuery& query);

// ---------------------------------------------------------------- point-shape distances
// Independent of the library: projection onto the plane, else the nearest edge.
Vec3 closest_point_on_segment(const Vec3& x, const Vec3& a, const Vec3& b);
Vec3 closest_point_on_triangle(const Vec3& x, const Triangle& t);
double point_triangle_distance(const Vec3& x, const Triangle& t);
// Distance from x to the rectangle core of an RSS, from its corner, axes and lengths.
double point_rectangle_distance(const Vec3& x, const ccd::Rss& rss);
// Dense samples: a barycentric grid with n + 1 points per edge; an n x n grid on a
// rectangle. The resolution is the farthest any point of the shape is from a sample.
std::vector<Vec3> triangle_samples(const Triangle& t, int n);
double triangle_sample_resolution(const Triangle& t, int n);
std::vector<Vec3> segment_samples(const Vec3& a, const Vec3& b, int n);
std::vector<Vec3> rectangle_samples(const ccd::Rss& rss, int n);
double rectangle_sample_resolution(const ccd::Rss& rss, int n);
// Minimum distance over all pairs of two sample sets.
double sampled_min_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

// ---------------------------------------------------------------- brute-force references
Triangle triangle_at(const Mesh& mesh, std::size_t triangle, const Pose& pose);

struct PairDistance {
  double distance = 0.0;
  std::int32_t tri_a = -1;
  std::int32_t tri_b = -1;
  Vec3 point_a = Vec3::Zero();  // world
  Vec3 point_b = Vec3::Zero();
};

// Min over every triangle pair with ccd::triangle_distance, nothing skipped.
PairDistance exhaustive_distance(const Mesh& a, const Pose& pose_a, const Mesh& b, const Pose& pose_b);

// The same minimum, faster: triangle pairs are skipped only when bounding spheres (of
// the triangle, and of spatial clusters of a few triangles) prove they cannot beat the
// best pair so far, so the answer is the exhaustive one.
class CulledDistance {
 public:
  CulledDistance(const Mesh& a, const Mesh& b);
  PairDistance operator()(const Pose& pose_a, const Pose& pose_b) const;
  // A cheap lower bound on that minimum (from the cluster spheres alone), >= 0.
  double lower_bound(const Pose& pose_a, const Pose& pose_b) const;

 private:
  struct Cluster {
    Vec3 center;
    double radius;
    std::vector<std::int32_t> triangles;
  };
  static std::vector<Cluster> make_clusters(const Mesh& mesh, const std::vector<Vec3>& centers,
                                            const std::vector<double>& radii);
  struct ClusterBound {
    double bound;
    std::size_t a, b;
  };
  struct Scratch {
    std::vector<Triangle> world_a, world_b;
    std::vector<Vec3> center_a, center_b, cluster_b;
    std::vector<char> done_a, done_b;
    std::vector<ClusterBound> bounds, pairs;
  };
  const Mesh& a_;
  const Mesh& b_;
  std::vector<Vec3> center_a_, center_b_;  // per triangle, model coordinates
  std::vector<double> radius_a_, radius_b_;
  std::vector<Cluster> clusters_a_, clusters_b_;
  mutable Scratch scratch_;  // not thread-safe: one CulledDistance per thread
};

// Certified reference for one query, by time subdivision. On [t0, t1] with distances d0
// and d1, every point of the moving model moves at most L (t1 - t0) with
// L = |v| + |w| r_max, so d(t) >= max(d0 - L (t - t0), d1 - L (t1 - t)) and the minimum
// over the interval is >= (d0 + d1 - L (t1 - t0)) / 2. Intervals are split until that
// bound decides the question or they are shorter than `resolution`. The bound holds as
// well with lower bounds for d0 and d1, so where the cheap cluster bound already exceeds
// `far` the exact distance is not computed.
class MotionReference {
 public:
  MotionReference(const CulledDistance& distance, const Mesh& moving, const ccd::CcdQuery& query,
                  double resolution = 1e-9, double far = 1.0);

  PairDistance at(double t) const;  // exact distance at time t, world points
  double speed_bound() const { return speed_bound_; }

  enum class Kind {
    none,        // certified: the distance stays above `level` on the whole interval
    found,       // a time `t` where the distance is <= level; before it the distance is
                 // certified above the level except, possibly, on spots shorter than the
                 // resolution where it comes within about L * resolution of it
    unresolved,  // no sample <= level, but spots (the first at `t`) shorter than the
                 // resolution could not be certified: the minimum is within about
                 // L * resolution of the level
  };
  struct Crossing {
    Kind kind = Kind::none;
    double t = 0.0;
  };
  // The first time in [t0, t1] where the distance is at most `level`.
  Crossing first_time_at_most(double level, double t0 = 0.0, double t1 = 1.0) const;
  std::int64_t evaluations() const { return evaluations_; }

 private:
  // The exact distance, or the cheap lower bound when that exceeds max(far, enough).
  double distance_or_lower_bound(double t, double enough) const;
  bool search(double level, double t0, double d0, double t1, double d1, Crossing* out) const;

  const CulledDistance& distance_;
  ccd::CcdQuery query_;
  double speed_bound_;
  double resolution_;
  double far_;
  mutable std::int64_t evaluations_ = 0;
};

// The first contact along a query by that certified subdivision: the first time the
// distance is at most the query's threshold, and the first time it is 0.
struct ReferenceContact {
  MotionReference::Crossing threshold;
  MotionReference::Crossing touch;
  bool reaches_threshold() const { return threshold.kind == MotionReference::Kind::found; }
  bool touches() const { return touch.kind == MotionReference::Kind::found; }
  // Certified: the distance stays above the threshold on all of [0, 1].
  bool misses() const { return threshold.kind == MotionReference::Kind::none; }
};
ReferenceContact reference_contact(const MotionReference& reference, double threshold);
ReferenceContact reference_contact(const Mesh& moving, const Mesh& fixed, const ccd::CcdQuery& query,
                                   double resolution = 1e-9);

}  // namespace ccd_test
