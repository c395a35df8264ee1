#include "fast/convex_decomposition.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <set>
#include <stdexcept>

#include "fast/virtual_faces.h"

namespace fast {
namespace {

using ccd::Vec3;

struct Plane {
  Vec3 normal;  // unit, outward; zero for a zero-area face
  double offset;
  double height(const Vec3& x) const { return normal.dot(x) - offset; }
  bool admits(const Vec3& x, const DecompositionOptions& o) const {
    const double h = height(x);
    return h <= o.tolerance && (o.bound != PatchBound::depth || h >= -o.max_depth);
  }
};

double signed_volume(const WeldedMesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles)
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return v / 6.0;
}

Plane face_plane(const WeldedMesh& mesh, std::int32_t f, double orientation) {
  const auto& t = mesh.triangles[f];
  const Vec3& a = mesh.vertices[t[0]];
  const Vec3 n = orientation * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
  const double len = n.norm();
  if (!(len > 0.0)) return {Vec3::Zero(), 0.0};
  return {n / len, n.dot(a) / len};
}

double mesh_orientation(const WeldedMesh& mesh) { return signed_volume(mesh) < 0.0 ? -1.0 : 1.0; }

// The virtual-face test of one patch as it grows: the hull faces of an accepted growth are
// kept as clear, since the triangles they are tested against only become fewer as the
// patch grows. (Faces of a refused growth were tested without its candidate's triangle,
// so they are not kept.)
class VirtualFaceTest {
 public:
  VirtualFaceTest(const WeldedMesh& mesh, double tolerance) : mesh_(mesh), crossing_(mesh, tolerance) {}

  void start_patch() { clear_.clear(); }

  // Whether the hull of `vertices` (the patch's and the candidate's) has no face crossing
  // the surface outside the patch and the candidate.
  bool admits(const std::vector<std::int32_t>& vertices, const std::vector<std::int32_t>& patch_of_triangle,
              std::int32_t patch, std::int32_t candidate) {
    tested_.clear();
    for (VertexTriple face : hull_faces(mesh_, vertices)) {
      std::sort(face.begin(), face.end());
      if (clear_.count(face)) continue;
      if (crossing_.crosses(face, patch_of_triangle, patch, candidate)) return false;
      tested_.push_back(face);
    }
    clear_.insert(tested_.begin(), tested_.end());
    return true;
  }

 private:
  const WeldedMesh& mesh_;
  SurfaceCrossing crossing_;
  std::set<VertexTriple> clear_;
  std::vector<VertexTriple> tested_;
};

}  // namespace

PatchBound patch_bound_from_name(const std::string& name) {
  if (name == "virtual_faces") return PatchBound::virtual_faces;
  if (name == "depth") return PatchBound::depth;
  throw std::invalid_argument("unknown decomposition '" + name + "' (virtual_faces or depth)");
}

const char* patch_bound_name(PatchBound bound) {
  return bound == PatchBound::virtual_faces ? "virtual_faces" : "depth";
}

DecompositionOptions default_decomposition_options(const WeldedMesh& mesh, PatchBound bound) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const Vec3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double diagonal = mesh.vertices.empty() ? 0.0 : (hi - lo).norm();
  return {1e-7 * diagonal, bound, bound == PatchBound::depth ? 2e-3 * diagonal : INFINITY};
}

bool patch_is_convex(const WeldedMesh& mesh, const std::int32_t* faces, std::size_t count,
                     const DecompositionOptions& options) {
  const double orientation = mesh_orientation(mesh);
  for (std::size_t i = 0; i < count; ++i) {
    const Plane p = face_plane(mesh, faces[i], orientation);
    if (p.normal.isZero() && count > 1) return false;  // a zero-area face is a patch of its own
    for (std::size_t j = 0; j < count; ++j)
      for (std::int32_t v : mesh.triangles[faces[j]])
        if (!p.admits(mesh.vertices[v], options)) return false;
  }
  return true;
}

ConvexDecomposition decompose_convex(const WeldedMesh& mesh, const DecompositionOptions& options) {
  const std::size_t n = mesh.triangles.size();
  const double orientation = mesh_orientation(mesh);
  std::vector<Plane> planes(n);
  for (std::size_t f = 0; f < n; ++f) planes[f] = face_plane(mesh, static_cast<std::int32_t>(f), orientation);

  ConvexDecomposition d;
  d.patch_of_triangle.assign(n, -1);
  d.patch_triangles.reserve(n);
  // tried[f] == patch id: f was rejected by this patch and is not tried again (greedy
  // growth, each face offered once to each patch; the convexity constraints only grow).
  std::vector<std::int32_t> tried(n, -1);
  std::vector<std::int32_t> patch_vertices, grown_vertices;
  std::deque<std::int32_t> queue;
  std::unique_ptr<VirtualFaceTest> virtual_faces;
  if (options.bound == PatchBound::virtual_faces) virtual_faces = std::make_unique<VirtualFaceTest>(mesh, options.tolerance);
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (d.patch_of_triangle[seed] >= 0) continue;
    const std::int32_t patch = static_cast<std::int32_t>(d.patch_count());
    const std::size_t first = d.patch_triangles.size();
    patch_vertices.assign(mesh.triangles[seed].begin(), mesh.triangles[seed].end());
    if (virtual_faces) virtual_faces->start_patch();
    auto add = [&](std::int32_t f) {
      d.patch_of_triangle[f] = patch;
      d.patch_triangles.push_back(f);
      for (int i = 0; i < 3; ++i) {
        const std::int32_t g = mesh.neighbours[3 * f + i];
        if (g >= 0 && d.patch_of_triangle[g] < 0) queue.push_back(g);
      }
    };
    queue.clear();
    add(static_cast<std::int32_t>(seed));
    // Greedy growth over edge-adjacent faces while the patch stays convex; a zero-area
    // face has no plane and stays alone.
    const bool seed_flat = planes[seed].normal.isZero();
    while (!seed_flat && !queue.empty()) {
      const std::int32_t f = queue.front();
      queue.pop_front();
      if (d.patch_of_triangle[f] >= 0 || tried[f] == patch) continue;
      bool convex = !planes[f].normal.isZero();
      for (std::size_t k = 0; convex && k < patch_vertices.size(); ++k)
        convex = planes[f].admits(mesh.vertices[patch_vertices[k]], options);
      for (std::size_t k = first; convex && k < d.patch_triangles.size(); ++k)
        for (std::int32_t v : mesh.triangles[f])
          if (!planes[d.patch_triangles[k]].admits(mesh.vertices[v], options)) convex = false;
      grown_vertices = patch_vertices;
      for (std::int32_t v : mesh.triangles[f])
        if (std::find(grown_vertices.begin(), grown_vertices.end(), v) == grown_vertices.end())
          grown_vertices.push_back(v);
      // Only a convex patch has a hull to test (the cheap test first).
      if (convex && virtual_faces) convex = virtual_faces->admits(grown_vertices, d.patch_of_triangle, patch, f);
      if (!convex) {
        tried[f] = patch;
        continue;
      }
      patch_vertices.swap(grown_vertices);
      add(f);
    }
    d.patch_start.push_back(static_cast<std::int32_t>(d.patch_triangles.size()));
  }
  return d;
}

}  // namespace fast
