#include "fcl_motion.h"

namespace baselines {

fcl::InterpMotion<double> to_fcl_motion(const ccd::LinearMotion& motion) {
  const ccd::Pose end = motion.at(1.0);
  return fcl::InterpMotion<double>(motion.start.rotation, motion.start.translation, end.rotation,
                                   motion.end_translation, fcl::Vector3d::Zero());
}

fcl::InterpMotion<double> to_fcl_motion(const ccd::Pose& pose) {
  return fcl::InterpMotion<double>(pose.rotation, pose.translation, pose.rotation, pose.translation,
                                   fcl::Vector3d::Zero());
}

}  // namespace baselines
