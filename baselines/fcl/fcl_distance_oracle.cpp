#include "fcl_distance_oracle.h"

#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>

#include "fcl_model.h"

namespace baselines {
namespace {

fcl::Transform3d to_fcl(const ccd::Pose& pose) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = pose.rotation;
  tf.translation() = pose.translation;
  return tf;
}

}  // namespace

class FclDistanceOracle::Models {
 public:
  Models(const ccd::Mesh& moving, const ccd::Mesh& fixed)
      : moving(make_fcl_model<fcl::OBBRSSd>(moving)),
        fixed(&moving == &fixed ? this->moving : make_fcl_model<fcl::OBBRSSd>(fixed)) {}
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> moving;
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> fixed;
};

FclDistanceOracle::FclDistanceOracle(const ccd::Mesh& moving, const ccd::Mesh& fixed)
    : models_(std::make_unique<Models>(moving, fixed)) {}

FclDistanceOracle::~FclDistanceOracle() = default;

double FclDistanceOracle::distance(const ccd::Pose& moving, const ccd::Pose& fixed, ccd::Vec3* point_moving,
                                   ccd::Vec3* point_fixed) const {
  fcl::DistanceRequestd request(point_moving != nullptr || point_fixed != nullptr);
  fcl::DistanceResultd result;
  fcl::distance(models_->moving.get(), to_fcl(moving), models_->fixed.get(), to_fcl(fixed), request, result);
  // FCL 0.7 gives the nearest points of two meshes in world coordinates.
  if (point_moving != nullptr) *point_moving = result.nearest_points[0];
  if (point_fixed != nullptr) *point_fixed = result.nearest_points[1];
  return std::max(0.0, result.min_distance);
}

bool FclDistanceOracle::touching(const ccd::Pose& moving, const ccd::Pose& fixed) const {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(models_->moving.get(), to_fcl(moving), models_->fixed.get(), to_fcl(fixed), request, result);
  return result.isCollision();
}

}  // namespace baselines
