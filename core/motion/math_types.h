#pragma once
// The vector and rotation types of the motion core (double precision, Eigen).

#include <Eigen/Geometry>

namespace ks {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;

}  // namespace ks
