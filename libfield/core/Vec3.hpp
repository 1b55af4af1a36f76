#pragma once
// Small dense vectors and matrices come from Eigen.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace fieldkit {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
} // namespace fieldkit
