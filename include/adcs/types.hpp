// types.hpp — the small fixed-size Eigen types used throughout sunsim.
//
// Conventions: vectors are `Vec3` in SI; a quaternion in a state vector, JSON or CSV is scalar-first
// (w, x, y, z). Eigen's `Quat` stores x, y, z, w internally: never index its storage, use .w() .x() ...
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace adcs {
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;  // a scalar-first quaternion (w, x, y, z) when it holds one
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
}  // namespace adcs
