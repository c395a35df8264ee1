#include "ccd/mesh.h"

namespace ccd {

void normalize_mesh(Mesh& mesh, double diagonal) {
  validate_mesh(mesh);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  // The box of the vertices the triangles use: an unused vertex is not part of the model.
  for (const auto& t : mesh.triangles)
    for (std::int32_t v : t) {
      lo = lo.cwiseMin(mesh.vertices[v]);
      hi = hi.cwiseMax(mesh.vertices[v]);
    }
  const double size = (hi - lo).norm();
  if (!(size > 0.0)) throw InputError(mesh.name + ": all vertices coincide, the model cannot be normalised");
  const Vec3 centre = 0.5 * (lo + hi);
  const double scale = diagonal / size;
  for (Vec3& x : mesh.vertices) x = (x - centre) * scale;
}

}  // namespace ccd
