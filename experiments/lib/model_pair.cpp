#include "model_pair.h"

#include <iostream>

namespace experiments {

ccd::Mesh load_model(const std::string& path, bool normalize) {
  ccd::Mesh mesh = ccd::load_mesh(path);
  // Kept, as the file gives them (the car has three): every method and the reference treat
  // such a triangle as the segment or point it spans. Said once, so a user knows.
  if (const std::size_t degenerate = mesh.degenerate_triangle_count(); degenerate > 0)
    std::cerr << path << ": " << degenerate << " of " << mesh.triangle_count()
              << " triangles have no area (collinear or coincident vertices); kept, each as the segment "
                 "or point it spans\n";
  if (normalize) ccd::normalize_mesh(mesh);
  return mesh;
}

ModelPair::ModelPair(const std::string& moving_path, const std::string& fixed_path, bool normalize)
    : moving_(load_model(moving_path, normalize)),
      same_(fixed_path.empty() || fixed_path == moving_path),
      fixed_(same_ ? ccd::Mesh() : load_model(fixed_path, normalize)) {}

}  // namespace experiments
