// Basic geometric types shared by every part of the suite.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ccd {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

}  // namespace ccd
