// The scenario's motion (ccd::LinearMotion) as FCL's InterpMotion. Include only from files
// built with FCL_EIGEN_ABI_DEFINITIONS (CMakeLists.txt).
#pragma once

#include <fcl/math/motion/interp_motion.h>

#include "ccd/motion.h"

namespace baselines {

// InterpMotion turns at a constant rate about the axis of R1 R0^T by its angle in [0, pi]
// and moves the reference point O on a straight line. With O = 0, the model origin, that
// is scenario.md's motion for every spin angle in [0, pi] (FCL takes the short way round
// for larger ones). Built with the (R0, T0, R1, T1, O) constructor: the others leave O
// uninitialised (tf1, tf2) or skip computing the velocities (tf1, tf2, O).
fcl::InterpMotion<double> to_fcl_motion(const ccd::LinearMotion& motion);

// A model that stays at `pose`.
fcl::InterpMotion<double> to_fcl_motion(const ccd::Pose& pose);

}  // namespace baselines
