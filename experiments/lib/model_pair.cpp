#include "model_pair.h"

namespace experiments {

ccd::Mesh load_model(const std::string& path, bool normalize) {
  ccd::Mesh mesh = ccd::load_mesh(path);
  if (normalize) ccd::normalize_mesh(mesh);
  return mesh;
}

ModelPair::ModelPair(const std::string& moving_path, const std::string& fixed_path, bool normalize)
    : moving_(load_model(moving_path, normalize)),
      same_(fixed_path.empty() || fixed_path == moving_path),
      fixed_(same_ ? ccd::Mesh() : load_model(fixed_path, normalize)) {}

}  // namespace experiments
