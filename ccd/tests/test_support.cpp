#include "test_support.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>
#include <utility>

namespace ccd_test {

// ---------------------------------------------------------------- random geometry

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vec3 random_vector(std::mt19937& rng, double half_extent) {
  return Vec3(uniform(rng, -half_extent, half_extent), uniform(rng, -half_extent, half_extent),
              uniform(rng, -half_extent, half_extent));
}

Vec3 random_unit_vector(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  for (;;) {
    const Vec3 v(normal(rng), normal(rng), normal(rng));
    const double n = v.norm();
    if (n > 1e-6) return v / n;
  }
}

Vec3 random_point_in_ball(std::mt19937& rng, double radius) {
  // Uniform in volume: radius scales with the cube root.
  return random_unit_vector(rng) * radius * std::cbrt(uniform(rng, 0.0, 1.0));
}

Mat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  ccd::Quat q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  return q.toRotationMatrix();
}

Pose random_pose(std::mt19937& rng, double translation_half_extent) {
  Pose p;
  p.rotation = random_rotation(rng);
  p.translation = random_vector(rng, translation_half_extent);
  return p;
}

Triangle random_triangle(std::mt19937& rng, const Vec3& center, double size) {
  Triangle t;
  for (Vec3& v : t.v) v = center + random_point_in_ball(rng, size);
  return t;
}

// ---------------------------------------------------------------- meshes made in code

Mesh random_triangle_soup(int count, double extent, double max_size, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Mesh mesh;
  mesh.name = "soup-" + std::to_string(seed);
  for (int i = 0; i < count; ++i) {
    const Vec3 center = random_vector(rng, extent);
    const Triangle t = random_triangle(rng, center, uniform(rng, 0.05, 1.0) * max_size);
    const auto base = static_cast<std::int32_t>(mesh.vertices.size());
    for (const Vec3& v : t.v) mesh.vertices.push_back(v);
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  return mesh;
}

Mesh sphere_mesh(double radius, int stacks, int slices, double bumps) {
  const double pi = std::acos(-1.0);
  Mesh mesh;
  mesh.name = bumps == 0.0 ? "sphere" : "bumpy-sphere";
  mesh.vertices.push_back(Vec3(0, 0, radius));  // the bumps vanish at the poles
  for (int i = 1; i < stacks; ++i) {
    const double polar = pi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double azimuth = 2.0 * pi * j / slices;
      const double r = radius * (1.0 + bumps * std::sin(3.0 * azimuth) * std::sin(2.0 * polar));
      mesh.vertices.push_back(r * Vec3(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                                       std::cos(polar)));
    }
  }
  mesh.vertices.push_back(Vec3(0, 0, -radius));
  const auto south = static_cast<std::int32_t>(mesh.vertices.size() - 1);
  auto ring = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) mesh.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < slices; ++j) mesh.triangles.push_back({ring(stacks - 1, j), south, ring(stacks - 1, j + 1)});
  return mesh;
}

Mesh icosphere_mesh(double radius, int subdivisions) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  Mesh mesh;
  mesh.name = "icosphere";
  mesh.vertices = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                   {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    // Shared edges get one midpoint, so the mesh stays closed.
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> midpoints;
    auto midpoint = [&](std::int32_t a, std::int32_t b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      mesh.vertices.push_back((mesh.vertices[static_cast<std::size_t>(a)] + mesh.vertices[static_cast<std::size_t>(b)]) / 2.0);
      return midpoints[key] = static_cast<std::int32_t>(mesh.vertices.size()) - 1;
    };
    std::vector<std::array<std::int32_t, 3>> finer;
    for (const auto& t : mesh.triangles) {
      const std::int32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(finer);
  }
  for (Vec3& v : mesh.vertices) v = v.normalized() * radius;
  return mesh;
}

Mesh torus_mesh(double major_radius, double minor_radius, int major_segments, int minor_segments) {
  const double pi = std::acos(-1.0);
  Mesh mesh;
  mesh.name = "torus";
  for (int i = 0; i < major_segments; ++i) {
    const double u = 2.0 * pi * i / major_segments;
    for (int j = 0; j < minor_segments; ++j) {
      const double v = 2.0 * pi * j / minor_segments;
      const double r = major_radius + minor_radius * std::cos(v);
      mesh.vertices.push_back(Vec3(r * std::cos(u), r * std::sin(u), minor_radius * std::sin(v)));
    }
  }
  auto index = [&](int i, int j) { return (i % major_segments) * minor_segments + (j % minor_segments); };
  for (int i = 0; i < major_segments; ++i)
    for (int j = 0; j < minor_segments; ++j) {
      mesh.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      mesh.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  return mesh;
}

Mesh sliver_cylinder(double radius, double length, int slices) {
  Mesh m;
  m.name = "sliver_cylinder";
  for (int end = 0; end < 2; ++end)
    for (int i = 0; i < slices; ++i) {
      const double angle = 2.0 * M_PI * i / slices;
      m.vertices.emplace_back(radius * std::cos(angle), radius * std::sin(angle), end * length);
    }
  for (int i = 0; i < slices; ++i) {
    const int j = (i + 1) % slices;
    m.triangles.push_back({i, j, slices + j});
    m.triangles.push_back({i, slices + j, slices + i});
  }
  return m;
}

Mesh box_mesh(const Vec3& half_size, int subdivisions) {
  Mesh mesh;
  mesh.name = "box";
  // Vertices are shared across faces (found by exact position), so the box is closed.
  std::map<std::tuple<double, double, double>, std::int32_t> index_of;
  auto vertex = [&](const Vec3& x) {
    const auto key = std::make_tuple(x.x(), x.y(), x.z());
    const auto it = index_of.find(key);
    if (it != index_of.end()) return it->second;
    const auto i = static_cast<std::int32_t>(mesh.vertices.size());
    mesh.vertices.push_back(x);
    index_of.emplace(key, i);
    return i;
  };
  const int n = subdivisions;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = -1; side <= 1; side += 2) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      auto point = [&](int i, int j) {
        Vec3 x;
        x[axis] = side * half_size[axis];
        x[u] = half_size[u] * (-1.0 + 2.0 * i / n);
        x[v] = half_size[v] * (-1.0 + 2.0 * j / n);
        return vertex(x);
      };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const std::int32_t a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1), d = point(i, j + 1);
          if (side > 0) {
            mesh.triangles.push_back({a, b, c});
            mesh.triangles.push_back({a, c, d});
          } else {
            mesh.triangles.push_back({a, c, b});
            mesh.triangles.push_back({a, d, c});
          }
        }
    }
  return mesh;
}

Mesh unwelded_mesh(const Mesh& mesh) {
  Mesh out;
  out.name = mesh.name + "-unwelded";
  for (const auto& t : mesh.triangles) {
    const auto base = static_cast<std::int32_t>(out.vertices.size());
    for (std::int32_t v : t) out.vertices.push_back(mesh.vertices[static_cast<std::size_t>(v)]);
    out.triangles.push_back({base, base + 1, base + 2});
  }
  return out;
}

Mesh with_fin(const Mesh& mesh, std::size_t triangle, const Vec3& apex) {
  Mesh out = mesh;
  out.name = mesh.name + "-fin";
  const auto t = mesh.triangles[triangle];
  out.vertices.push_back(apex);
  out.triangles.push_back({t[0], t[1], static_cast<std::int32_t>(out.vertices.size() - 1)});
  return out;
}

void append_mesh(Mesh& into, const Mesh& part, const Vec3& offset) {
  const auto base = static_cast<std::int32_t>(into.vertices.size());
  for (const Vec3& v : part.vertices) into.vertices.push_back(v + offset);
  for (const auto& t : part.triangles) into.triangles.push_back({base + t[0], base + t[1], base + t[2]});
}

double max_vertex_norm(const Mesh& mesh) {
  double r = 0.0;
  for (const auto& t : mesh.triangles)
    for (std::int32_t v : t) r = std::max(r, mesh.vertices[static_cast<std::size_t>(v)].norm());
  return r;
}

// ---------------------------------------------------------------- motions

ccd::LinearMotion random_shoot_motion(std::mt19937& rng, double distance, double jitter, double spin_angle) {
  const Vec3 direction = random_unit_vector(rng);
  ccd::LinearMotion m;
  m.start.rotation = random_rotation(rng);
  m.start.translation = -distance * direction + random_vector(rng, jitter);
  m.end_translation = distance * direction + random_vector(rng, jitter);
  m.spin_axis = random_unit_vector(rng);
  m.spin_angle = spin_angle;
  return m;
}

ccd::LinearMotion motion_in_frame(const ccd::LinearMotion& local, const Pose& frame) {
  // frame * (Rot(a, t s) R0 x + p(t)) = Rot(F a, t s) (F R0) x + (F p(t) + f), still linear.
  ccd::LinearMotion m;
  m.start = frame * local.start;
  m.end_translation = frame.apply(local.end_translation);
  m.spin_axis = frame.rotation * local.spin_axis;
  m.spin_angle = local.spin_angle;
  return m;
}

namespace {
std::string vec(const Vec3& x) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, "(%.17g, %.17g, %.17g)", x.x(), x.y(), x.z());
  return buffer;
}
std::string quat(const Mat3& r) {
  const ccd::Quat q(r);
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "q(w,x,y,z)=(%.17g, %.17g, %.17g, %.17g)", q.w(), q.x(), q.y(), q.z());
  return buffer;
}
}  // namespace

std::string describe(const Pose& pose) { return quat(pose.rotation) + " p=" + vec(pose.translation); }

std::string describe(const ccd::LinearMotion& m) {
  char angle[64];
  std::snprintf(angle, sizeof angle, "%.17g", m.spin_angle);
  return "start " + describe(m.start) + " end p=" + vec(m.end_translation) + " spin_axis=" + vec(m.spin_axis) +
         " spin_angle=" + angle;
}

std::string describe(const ccd::CcdQuery& q) {
  char threshold[64];
  std::snprintf(threshold, sizeof threshold, "%.17g", q.threshold);
  return "moving: " + describe(q.moving) + "; fixed: " + describe(q.fixed) + "; threshold " + threshold;
}

// ---------------------------------------------------------------- point-shape distances

Vec3 closest_point_on_segment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double length2 = d.squaredNorm();
  if (length2 == 0.0) return a;
  return a + std::clamp((x - a).dot(d) / length2, 0.0, 1.0) * d;
}

Vec3 closest_point_on_triangle(const Vec3& x, const Triangle& t) {
  const Vec3& a = t.v[0];
  const Vec3& b = t.v[1];
  const Vec3& c = t.v[2];
  const Vec3 n = (b - a).cross(c - a);
  const double scale2 = std::max({(b - a).squaredNorm(), (c - a).squaredNorm(), (c - b).squaredNorm()});
  if (n.squaredNorm() > 1e-24 * scale2 * scale2) {
    // The foot on the plane, if it is inside all three edges.
    const Vec3 foot = x - n * (n.dot(x - a) / n.squaredNorm());
    if (n.dot((b - a).cross(foot - a)) >= 0.0 && n.dot((c - b).cross(foot - b)) >= 0.0 &&
        n.dot((a - c).cross(foot - c)) >= 0.0)
      return foot;
  }
  // Outside (or a zero-area triangle, which is the union of its edges): the nearest edge.
  Vec3 best = closest_point_on_segment(x, a, b);
  for (const Vec3& p : {closest_point_on_segment(x, b, c), closest_point_on_segment(x, c, a)})
    if ((p - x).squaredNorm() < (best - x).squaredNorm()) best = p;
  return best;
}

double point_triangle_distance(const Vec3& x, const Triangle& t) { return (closest_point_on_triangle(x, t) - x).norm(); }

double point_rectangle_distance(const Vec3& x, const ccd::Rss& rss) {
  const Vec3 e0 = rss.axes.col(0), e1 = rss.axes.col(1);
  const double s = std::clamp((x - rss.corner).dot(e0), 0.0, rss.length[0]);
  const double t = std::clamp((x - rss.corner).dot(e1), 0.0, rss.length[1]);
  return (x - (rss.corner + s * e0 + t * e1)).norm();
}

std::vector<Vec3> triangle_samples(const Triangle& t, int n) {
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>((n + 1) * (n + 2) / 2));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j)
      out.push_back(t.v[0] + (double(i) / n) * (t.v[1] - t.v[0]) + (double(j) / n) * (t.v[2] - t.v[0]));
  return out;
}

double triangle_sample_resolution(const Triangle& t, int n) {
  // A point of a grid cell is within the cell's diameter (its longest edge) of a corner.
  const double longest =
      std::max({(t.v[1] - t.v[0]).norm(), (t.v[2] - t.v[1]).norm(), (t.v[0] - t.v[2]).norm()});
  return longest / n;
}

std::vector<Vec3> segment_samples(const Vec3& a, const Vec3& b, int n) {
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) out.push_back(a + (double(i) / (n - 1)) * (b - a));
  return out;
}

std::vector<Vec3> rectangle_samples(const ccd::Rss& rss, int n) {
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>(n * n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      out.push_back(rss.corner + (rss.length[0] * i / (n - 1)) * rss.axes.col(0) +
                    (rss.length[1] * j / (n - 1)) * rss.axes.col(1));
  return out;
}

double rectangle_sample_resolution(const ccd::Rss& rss, int n) {
  return 0.5 * std::hypot(rss.length[0], rss.length[1]) / (n - 1);
}

double sampled_min_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& p : a)
    for (const Vec3& q : b) best = std::min(best, (p - q).squaredNorm());
  return std::sqrt(best);
}

// ---------------------------------------------------------------- brute-force references

Triangle triangle_at(const Mesh& mesh, std::size_t triangle, const Pose& pose) {
  const auto& t = mesh.triangles[triangle];
  return Triangle{{pose.apply(mesh.vertices[static_cast<std::size_t>(t[0])]),
                   pose.apply(mesh.vertices[static_cast<std::size_t>(t[1])]),
                   pose.apply(mesh.vertices[static_cast<std::size_t>(t[2])])}};
}

PairDistance exhaustive_distance(const Mesh& a, const Pose& pose_a, const Mesh& b, const Pose& pose_b) {
  std::vector<Triangle> world_b;
  world_b.reserve(b.triangles.size());
  for (std::size_t j = 0; j < b.triangles.size(); ++j) world_b.push_back(triangle_at(b, j, pose_b));
  PairDistance best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.triangles.size(); ++i) {
    const Triangle ta = triangle_at(a, i, pose_a);
    for (std::size_t j = 0; j < world_b.size(); ++j) {
      const ccd::ClosestPoints c = ccd::triangle_distance(ta, world_b[j]);
      if (c.distance < best.distance) {
        best = {c.distance, static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), c.point_a, c.point_b};
      }
    }
  }
  return best;
}

namespace {
// Bounding sphere of each triangle about its centroid, grown by a hair so that rounding
// in the pose transform can never put a vertex outside it.
void triangle_spheres(const Mesh& mesh, std::vector<Vec3>* centers, std::vector<double>* radii) {
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Triangle t = triangle_at(mesh, i, Pose());
    const Vec3 c = (t.v[0] + t.v[1] + t.v[2]) / 3.0;
    double r = 0.0;
    for (const Vec3& v : t.v) r = std::max(r, (v - c).norm());
    centers->push_back(c);
    radii->push_back(r * (1.0 + 1e-9) + 1e-9 * (1.0 + c.norm()));
  }
}
}  // namespace

std::vector<CulledDistance::Cluster> CulledDistance::make_clusters(const Mesh& mesh, const std::vector<Vec3>& centers,
                                                                   const std::vector<double>& radii) {
  // Median splits along the widest axis of the centroids, down to a few triangles each.
  std::vector<std::int32_t> order(mesh.triangles.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<Cluster> clusters;
  std::vector<std::pair<std::size_t, std::size_t>> todo{{0, order.size()}};
  while (!todo.empty()) {
    const auto [begin, end] = todo.back();
    todo.pop_back();
    if (end - begin <= 8) {
      Cluster c;
      c.center = Vec3::Zero();
      for (std::size_t k = begin; k < end; ++k) c.center += centers[order[k]];
      c.center /= static_cast<double>(end - begin);
      c.radius = 0.0;
      for (std::size_t k = begin; k < end; ++k) {
        c.radius = std::max(c.radius, (centers[order[k]] - c.center).norm() + radii[order[k]]);
        c.triangles.push_back(order[k]);
      }
      c.radius = c.radius * (1.0 + 1e-9) + 1e-9 * (1.0 + c.center.norm());
      clusters.push_back(std::move(c));
      continue;
    }
    Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
    for (std::size_t k = begin; k < end; ++k) {
      lo = lo.cwiseMin(centers[order[k]]);
      hi = hi.cwiseMax(centers[order[k]]);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const std::size_t middle = (begin + end) / 2;
    std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                     [&](std::int32_t p, std::int32_t q) { return centers[p][axis] < centers[q][axis]; });
    todo.push_back({begin, middle});
    todo.push_back({middle, end});
  }
  return clusters;
}

CulledDistance::CulledDistance(const Mesh& a, const Mesh& b) : a_(a), b_(b) {
  triangle_spheres(a, &center_a_, &radius_a_);
  triangle_spheres(b, &center_b_, &radius_b_);
  clusters_a_ = make_clusters(a, center_a_, radius_a_);
  clusters_b_ = make_clusters(b, center_b_, radius_b_);
}

PairDistance CulledDistance::operator()(const Pose& pose_a, const Pose& pose_b) const {
  // Scratch kept between calls: allocating per call costs more than the search here.
  Scratch& w = scratch_;
  w.world_a.resize(a_.triangles.size());
  w.world_b.resize(b_.triangles.size());
  w.center_a.resize(a_.triangles.size());
  w.center_b.resize(b_.triangles.size());
  w.done_a.assign(a_.triangles.size(), 0);
  w.done_b.assign(b_.triangles.size(), 0);
  // Triangles are moved to the world lazily, the first time a pair needs them.
  auto get_a = [&](std::int32_t i) {
    if (!w.done_a[i]) {
      w.world_a[i] = triangle_at(a_, static_cast<std::size_t>(i), pose_a);
      w.center_a[i] = pose_a.apply(center_a_[i]);
      w.done_a[i] = 1;
    }
  };
  auto get_b = [&](std::int32_t j) {
    if (!w.done_b[j]) {
      w.world_b[j] = triangle_at(b_, static_cast<std::size_t>(j), pose_b);
      w.center_b[j] = pose_b.apply(center_b_[j]);
      w.done_b[j] = 1;
    }
  };
  PairDistance best;
  best.distance = std::numeric_limits<double>::infinity();
  // Triangle pairs of the given cluster pairs whose sphere bound is below `cutoff`,
  // closest first; evaluated until the bound reaches the best distance.
  auto evaluate = [&](const std::vector<ClusterBound>& clusters, double cutoff) {
    w.pairs.clear();
    for (const ClusterBound& c : clusters) {
      if (c.bound >= cutoff) continue;
      for (std::int32_t i : clusters_a_[c.a].triangles) {
        get_a(i);
        for (std::int32_t j : clusters_b_[c.b].triangles) {
          get_b(j);
          const double bound = std::max(0.0, (w.center_a[i] - w.center_b[j]).norm() - radius_a_[i] - radius_b_[j]);
          if (bound < cutoff) w.pairs.push_back({bound, static_cast<std::size_t>(i), static_cast<std::size_t>(j)});
        }
      }
    }
    std::sort(w.pairs.begin(), w.pairs.end(), [](const ClusterBound& p, const ClusterBound& q) { return p.bound < q.bound; });
    for (const ClusterBound& p : w.pairs) {
      if (p.bound >= best.distance) break;  // no later pair can beat the best
      const ccd::ClosestPoints c = ccd::triangle_distance(w.world_a[p.a], w.world_b[p.b]);
      if (c.distance < best.distance)
        best = {c.distance, static_cast<std::int32_t>(p.a), static_cast<std::int32_t>(p.b), c.point_a, c.point_b};
    }
  };
  w.cluster_b.resize(clusters_b_.size());
  for (std::size_t j = 0; j < clusters_b_.size(); ++j) w.cluster_b[j] = pose_b.apply(clusters_b_[j].center);
  w.bounds.clear();
  std::size_t nearest = 0;
  for (std::size_t i = 0; i < clusters_a_.size(); ++i) {
    const Vec3 center = pose_a.apply(clusters_a_[i].center);
    for (std::size_t j = 0; j < clusters_b_.size(); ++j) {
      w.bounds.push_back(
          {std::max(0.0, (center - w.cluster_b[j]).norm() - clusters_a_[i].radius - clusters_b_[j].radius), i, j});
      if (w.bounds.back().bound < w.bounds[nearest].bound) nearest = w.bounds.size() - 1;
    }
  }
  // The nearest cluster pair first, for a first best; then every pair that could beat it.
  evaluate({w.bounds[nearest]}, std::numeric_limits<double>::infinity());
  evaluate(w.bounds, best.distance);
  return best;
}

double CulledDistance::lower_bound(const Pose& pose_a, const Pose& pose_b) const {
  std::vector<Vec3>& cluster_b = scratch_.cluster_b;
  cluster_b.resize(clusters_b_.size());
  for (std::size_t j = 0; j < clusters_b_.size(); ++j) cluster_b[j] = pose_b.apply(clusters_b_[j].center);
  double bound = std::numeric_limits<double>::infinity();
  for (const Cluster& ca : clusters_a_) {
    const Vec3 center = pose_a.apply(ca.center);
    for (std::size_t j = 0; j < clusters_b_.size(); ++j)
      bound = std::min(bound, (center - cluster_b[j]).norm() - ca.radius - clusters_b_[j].radius);
  }
  return std::max(0.0, bound);
}

MotionReference::MotionReference(const CulledDistance& distance, const Mesh& moving, const ccd::CcdQuery& query,
                                 double resolution, double far)
    : distance_(distance), query_(query), resolution_(resolution), far_(far) {
  // |d/dt (R(t) x + p(t))| = |w x (R(t) x) + v| <= |v| + |w| |x|; the fixed model is still.
  speed_bound_ = query.moving.linear_velocity().norm() + query.moving.angular_velocity().norm() * max_vertex_norm(moving);
}

PairDistance MotionReference::at(double t) const {
  ++evaluations_;
  return distance_(query_.moving.at(t), query_.fixed);
}

double MotionReference::distance_or_lower_bound(double t, double enough) const {
  const double bound = distance_.lower_bound(query_.moving.at(t), query_.fixed);
  return bound > std::max(far_, enough) ? bound : at(t).distance;
}

bool MotionReference::search(double level, double t0, double d0, double t1, double d1, Crossing* out) const {
  if (0.5 * (d0 + d1 - speed_bound_ * (t1 - t0)) > level) return false;  // certified above level
  if (t1 - t0 < resolution_) {
    if (d1 <= level) {  // the crossing is localised at t1
      *out = {Kind::found, t1};
      return true;
    }
    // Not certified, no sample within the level: remember the first such spot, go on.
    if (out->kind == Kind::none) *out = {Kind::unresolved, t0};
    return false;
  }
  const double tm = 0.5 * (t0 + t1);
  // A bound this large certifies both halves by itself (with d0, d1 >= 0).
  const double dm = distance_or_lower_bound(tm, 2.0 * level + speed_bound_ * (t1 - t0));
  if (search(level, t0, d0, tm, dm, out)) return true;
  if (dm <= level) {
    *out = {Kind::found, tm};
    return true;
  }
  return search(level, tm, dm, t1, d1, out);
}

MotionReference::Crossing MotionReference::first_time_at_most(double level, double t0, double t1) const {
  const double enough = 2.0 * level + speed_bound_ * (t1 - t0);
  const double d0 = distance_or_lower_bound(t0, enough);
  if (d0 <= level) return {Kind::found, t0};
  const double d1 = distance_or_lower_bound(t1, enough);
  Crossing out{Kind::none, t1};
  if (search(level, t0, d0, t1, d1, &out)) return out;
  if (out.kind == Kind::unresolved) return out;
  if (d1 <= level) return {Kind::found, t1};
  return {Kind::none, t1};
}

ReferenceContact reference_contact(const MotionReference& reference, double threshold) {
  return {reference.first_time_at_most(threshold), reference.first_time_at_most(0.0)};
}

ReferenceContact reference_contact(const Mesh& moving, const Mesh& fixed, const ccd::CcdQuery& query,
                                   double resolution) {
  const CulledDistance distance(moving, fixed);
  return reference_contact(MotionReference(distance, moving, query, resolution), query.threshold);
}

}  // namespace ccd_test
