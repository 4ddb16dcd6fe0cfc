// attitude.hpp — quaternion <-> DCM <-> ZYX Euler angles, and quaternion kinematics.
//
// References: [1] Markley, F. L. & Crassidis, J. L. (2014). Fundamentals of Spacecraft Attitude Determination
//   and Control. Springer. Sec. 2.9 (quaternions), Eq. 2.125 (kinematics), Sec. 2.9.3 (DCM <-> q, Shepperd).
// Conventions (STYLE.md):
//   * Hamilton quaternion q_b_i, scalar-first (w, x, y, z) outside Eigen. As an Eigen rotation, q_b_i rotates
//     body components into inertial ones: Eigen's toRotationMatrix(q_b_i) = D_i_b. Therefore
//     D_b_i = toRotationMatrix(q_b_i)^T. Only attitude.cpp calls toRotationMatrix.
//   * Kinematics: dq_b_i/dt = 1/2 q_b_i (x) (0, w_b_bi).
//   * Euler ZYX describing D_b_i: D_b_i = R1(roll) R2(pitch) R3(yaw), with R3(a) = [[c, s, 0], [-s, c, 0], [0, 0, 1]]
//     (a frame rotation). Ranges: yaw, roll in (-pi, pi], pitch in [-pi/2, pi/2].
#pragma once
#include "adcs/types.hpp"

namespace adcs {

struct EulerZYX {
  double yaw = 0;    // rad, about Z (first)
  double pitch = 0;  // rad, about the new Y (second)
  double roll = 0;   // rad, about the new X (third)
};

/// Elementary frame rotations (passive): x_new = R(a) x_old.
Mat3 rot1(double a);
Mat3 rot2(double a);
Mat3 rot3(double a);

/// D_b_i from q_b_i (q need not be normalised; it is normalised first).
Mat3 dcm_from_quat(const Quat& q_b_i);
/// q_b_i from D_b_i (Shepperd's method [1, Sec. 2.9.3]), w >= 0.
Quat quat_from_dcm(const Mat3& D_b_i);
Mat3 dcm_from_euler_zyx(const EulerZYX& e);
/// Extraction; at the singularity (|pitch| = 90 deg, gimbal lock: |cos pitch| < 1e-12) roll is set to 0 and yaw
/// takes the whole rotation about Z. atan2 forms only (no asin), so no NaN for any input, even with entries a few
/// ulps outside [-1, 1]; yaw is computed from the chosen roll, so the DCM is reproduced near gimbal lock too.
EulerZYX euler_zyx_from_dcm(const Mat3& D_b_i);
/// q_b_i = qz(yaw) (x) qy(pitch) (x) qx(roll) (Hamilton); not sign-normalised (w may be negative).
Quat quat_from_euler_zyx(const EulerZYX& e);
EulerZYX euler_zyx_from_quat(const Quat& q_b_i);

/// Scalar-first packing for state vectors, JSON and CSV.
Vec4 quat_to_wxyz(const Quat& q);
Quat quat_from_wxyz(const Vec4& wxyz);
/// dq/dt = 1/2 q (x) (0, w) in scalar-first form [1, Eq. 2.125 with Hamilton order].
Vec4 quat_derivative(const Vec4& q_wxyz, const Vec3& w_b_bi);

}  // namespace adcs
