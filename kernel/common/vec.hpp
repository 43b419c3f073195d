#pragma once
// Small vector aliases used across the kernel. SI units everywhere: metres, seconds, kilograms.
#include <Eigen/Core>

namespace demcal {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
}  // namespace demcal
