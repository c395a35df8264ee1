#include "fast/virtual_faces.h"

#include <algorithm>
#include <cmath>

#include "ccd/triangle_distance.h"
#include "ccd/convex_hull.h"

namespace fast {
namespace {

using ccd::Vec3;

// Relative slack of the wedge tests: a direction within it of a wedge's boundary is on it.
constexpr double kWedgeSlack = 1e-9;

ccd::Triangle triangle_of(const WeldedMesh& mesh, const VertexTriple& t) {
  return {{mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]}};
}

// A fan over the planar convex hull of flat points (Andrew's monotone chain in the plane of
// the widest triangle), as mesh vertex ids; empty when the points are collinear.
std::vector<VertexTriple> flat_hull_fan(const WeldedMesh& mesh, const std::vector<std::int32_t>& ids) {
  const Vec3& p0 = mesh.vertices[ids[0]];
  std::size_t i1 = 0;
  for (std::size_t k = 1; k < ids.size(); ++k)
    if ((mesh.vertices[ids[k]] - p0).squaredNorm() > (mesh.vertices[ids[i1]] - p0).squaredNorm()) i1 = k;
  const Vec3 u = mesh.vertices[ids[i1]] - p0;
  Vec3 normal = Vec3::Zero();
  for (std::int32_t id : ids) {
    const Vec3 n = u.cross(mesh.vertices[id] - p0);
    if (n.squaredNorm() > normal.squaredNorm()) normal = n;
  }
  if (!(normal.squaredNorm() > 0.0)) return {};
  const Vec3 w = normal.cross(u);
  struct Planar {
    double x, y;
    std::int32_t id;
  };
  std::vector<Planar> pts;
  for (std::int32_t id : ids) {
    const Vec3 d = mesh.vertices[id] - p0;
    pts.push_back({d.dot(u), d.dot(w), id});
  }
  std::sort(pts.begin(), pts.end(), [](const Planar& a, const Planar& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  auto turn = [](const Planar& o, const Planar& a, const Planar& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<Planar> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  std::vector<VertexTriple> fan;
  for (std::size_t i = 1; i + 2 < k; ++i) fan.push_back({hull[0].id, hull[i].id, hull[i + 1].id});
  return fan;
}

// Whether direction r lies in the wedge spanned by e1, e2 (normal n = e1 x e2): with
// `strict`, in its interior; else boundary included.
bool in_wedge(const Vec3& r, const Vec3& e1, const Vec3& e2, const Vec3& n, bool strict) {
  const double slack = (strict ? -kWedgeSlack : kWedgeSlack) * r.norm() * n.norm();
  return e1.cross(r).dot(n) > -slack * e1.norm() && r.cross(e2).dot(n) > -slack * e2.norm();
}

}  // namespace

std::vector<VertexTriple> hull_faces(const WeldedMesh& mesh, const std::vector<std::int32_t>& vertices) {
  if (vertices.size() < 3) return {};
  std::vector<Vec3> points(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) points[i] = mesh.vertices[vertices[i]];
  const ccd::ConvexHull hull = ccd::convex_hull(points);
  if (!hull.full_dimensional) return flat_hull_fan(mesh, vertices);
  std::vector<VertexTriple> faces;
  for (const auto& f : hull.facets) faces.push_back({vertices[f[0]], vertices[f[1]], vertices[f[2]]});
  return faces;
}

bool triangles_cross(const WeldedMesh& mesh, const VertexTriple& face, std::int32_t triangle, double tolerance) {
  const VertexTriple& other = mesh.triangles[triangle];
  const Vec3& p = mesh.vertices[face[0]];
  const Vec3 normal = (mesh.vertices[face[1]] - p).cross(mesh.vertices[face[2]] - p);
  const double unit = normal.norm();
  if (!(unit > 0.0)) return false;
  // A triangle in the face's plane lies on the hull's boundary: it cannot pass through it
  // (qhull triangulates a patch's flat facets its own way, overlapping the mesh's).
  bool in_plane = true, above = true, below = true;
  for (std::int32_t v : other) {
    const double height = normal.dot(mesh.vertices[v] - p);
    in_plane &= std::abs(height) <= tolerance * unit;
    above &= height > tolerance * unit;
    below &= height < -tolerance * unit;
  }
  if (in_plane) return false;
  // Shared vertices, and the face's and the triangle's other vertices.
  std::int32_t shared[3], own[3], theirs[3];
  int shared_count = 0, own_count = 0, their_count = 0;
  for (std::int32_t v : face)
    if (std::find(other.begin(), other.end(), v) != other.end()) shared[shared_count++] = v;
    else own[own_count++] = v;
  for (std::int32_t v : other)
    if (std::find(face.begin(), face.end(), v) == face.end()) theirs[their_count++] = v;
  if (shared_count == 0) {
    // Wholly on one side of the face's plane, farther than the tolerance: apart (the cheap
    // first test of Moller's triangle test), else the exact distance.
    if (above || below) return false;
    return ccd::triangle_distance(triangle_of(mesh, face), triangle_of(mesh, other)).distance <= tolerance;
  }
  // Out of their planes, triangles sharing an edge meet only on its line; a triangle
  // naming a vertex twice has no area to cross with.
  if (shared_count != 1 || own_count != 2 || their_count != 2) return false;
  // One shared vertex q: the triangles coincide with their wedges at q near q, and the
  // intersection of two convex sets holding q holds a segment out of q when it holds any
  // other point, so they meet beyond q exactly when the wedges share a direction: one of
  // the two along their planes' common line. Only the face's interior counts: a hull edge
  // lying on the surface (the other diagonal of a planar quad) touches, does not cross.
  const Vec3& q = mesh.vertices[shared[0]];
  const Vec3 e1 = mesh.vertices[own[0]] - q, e2 = mesh.vertices[own[1]] - q;
  const Vec3 f1 = mesh.vertices[theirs[0]] - q, f2 = mesh.vertices[theirs[1]] - q;
  const Vec3 n_face = e1.cross(e2), n_other = f1.cross(f2);
  if (!(n_other.squaredNorm() > 0.0)) return false;  // a zero-area triangle lies in its neighbours
  const Vec3 line = n_face.cross(n_other);
  for (const Vec3& r : {line, Vec3(-line)})
    if (in_wedge(r, e1, e2, n_face, true) && in_wedge(r, f1, f2, n_other, false)) return true;
  return false;
}

namespace {

ccd::Mesh as_mesh(const WeldedMesh& mesh) {
  ccd::Mesh m;
  m.name = "welded";
  m.vertices = mesh.vertices;
  m.triangles = mesh.triangles;
  return m;
}

}  // namespace

SurfaceCrossing::SurfaceCrossing(const WeldedMesh& mesh, double tolerance)
    : mesh_(mesh), bvh_(as_mesh(mesh)), tolerance_(tolerance) {}

bool SurfaceCrossing::crosses(const VertexTriple& face, const std::vector<std::int32_t>& patch_of_triangle,
                              std::int32_t patch, std::int32_t candidate) const {
  // The face's bounding sphere against the nodes' spheres: a node farther than the
  // tolerance holds no triangle the face could meet.
  const Vec3 centre = (mesh_.vertices[face[0]] + mesh_.vertices[face[1]] + mesh_.vertices[face[2]]) / 3.0;
  double radius = 0.0;
  for (std::int32_t v : face) radius = std::max(radius, (mesh_.vertices[v] - centre).norm());
  stack_.assign(1, 0);
  while (!stack_.empty()) {
    const ccd::RssNode& node = bvh_.node(stack_.back());
    stack_.pop_back();
    if ((node.center_point() - centre).norm() > node.sphere_radius() + radius + tolerance_) continue;
    if (!node.is_leaf()) {
      stack_.push_back(node.first());
      stack_.push_back(node.first() + 1);
      continue;
    }
    for (std::int32_t s = node.first(); s < node.first() + node.count(); ++s) {
      const std::int32_t t = bvh_.slot_triangle_id(s);
      if (t == candidate || patch_of_triangle[t] == patch) continue;
      if (triangles_cross(mesh_, face, t, tolerance_)) return true;
    }
  }
  return false;
}

}  // namespace fast
