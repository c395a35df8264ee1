// FCL's discrete distance and collision tests of two meshes at given poses, for the
// suite's reference answers (experiments/lib/reference.h). No FCL header here, so users need
// no FCL build flags.
#pragma once

#include <memory>

#include "ccd/mesh.h"
#include "ccd/motion.h"

namespace baselines {

class FclDistanceOracle {
 public:
  // The two models may be the same mesh object: then one FCL model serves both.
  FclDistanceOracle(const ccd::Mesh& moving, const ccd::Mesh& fixed);
  ~FclDistanceOracle();

  // Distance of the models at the poses (0 when they touch); the closest points in world
  // coordinates when asked for.
  double distance(const ccd::Pose& moving, const ccd::Pose& fixed, ccd::Vec3* point_moving = nullptr,
                  ccd::Vec3* point_fixed = nullptr) const;
  // FCL's collision test: do the models touch or overlap?
  bool touching(const ccd::Pose& moving, const ccd::Pose& fixed) const;

 private:
  class Models;
  std::unique_ptr<Models> models_;
};

}  // namespace baselines
