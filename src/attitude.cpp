// attitude.cpp — quaternion <-> DCM <-> ZYX Euler angles, quaternion kinematics.
//
// References:
//   [1] Markley, F. L. & Crassidis, J. L. (2014). Fundamentals of Spacecraft Attitude Determination and Control.
//       Springer. Ch. 2 (attitude matrix of a quaternion, 3-2-1 Euler angles), Ch. 3 (quaternion kinematics).
//       Its attitude matrix A(q) is our D_b_i, with the same four numbers as our Hamilton q_b_i.
//   [2] Shepperd, S. W. (1978). "Quaternion from rotation matrix". J. Guidance and Control 1(3), 223-224.
//   [3] Day, M. (2012). "Extracting Euler Angles from a Rotation Matrix", Insomniac Games: the extraction that
//       computes the first angle from the third, so it stays exact at and near gimbal lock.
// Conventions: those of attitude.hpp. Eigen's toRotationMatrix(q_b_i) is D_i_b (an active rotation of body
//   components into inertial ones); this file is the only caller, and always transposes it.
#include "adcs/attitude.hpp"

#include <algorithm>
#include <cmath>

#include "adcs/units.hpp"

namespace adcs {
namespace {

// Maps atan2's -pi to +pi so that the range is (-pi, pi] as the header states.
double wrap_half_open(double a) { return a <= -units::pi ? a + units::two_pi : a; }

}  // namespace

Mat3 rot1(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << 1, 0, 0,  //
      0, c, s,   //
      0, -s, c;
  return R;
}

Mat3 rot2(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << c, 0, -s,  //
      0, 1, 0,    //
      s, 0, c;
  return R;
}

Mat3 rot3(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << c, s, 0,  //
      -s, c, 0,  //
      0, 0, 1;
  return R;
}

Mat3 dcm_from_quat(const Quat& q_b_i) {
  // Eigen gives the active rotation D_i_b; D_b_i is its transpose [1, Ch. 2].
  return q_b_i.normalized().toRotationMatrix().transpose();
}

Quat quat_from_dcm(const Mat3& D_b_i) {
  // Shepperd's method [2] on R = D_i_b = D_b_i^T (Eigen's convention for the rotation of q):
  // pick the largest of 4w^2, 4x^2, 4y^2, 4z^2 so that the division is by the best-conditioned component.
  const Mat3 R = D_b_i.transpose();
  const double tr = R.trace();
  const double d[4] = {tr, R(0, 0), R(1, 1), R(2, 2)};
  const int k = static_cast<int>(std::max_element(d, d + 4) - d);
  double w = 0, x = 0, y = 0, z = 0;
  switch (k) {
    case 0: {
      const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 + tr));  // 4w
      w = 0.25 * s;
      x = (R(2, 1) - R(1, 2)) / s;
      y = (R(0, 2) - R(2, 0)) / s;
      z = (R(1, 0) - R(0, 1)) / s;
      break;
    }
    case 1: {
      const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 + 2.0 * R(0, 0) - tr));  // 4x
      x = 0.25 * s;
      w = (R(2, 1) - R(1, 2)) / s;
      y = (R(0, 1) + R(1, 0)) / s;
      z = (R(0, 2) + R(2, 0)) / s;
      break;
    }
    case 2: {
      const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 + 2.0 * R(1, 1) - tr));  // 4y
      y = 0.25 * s;
      w = (R(0, 2) - R(2, 0)) / s;
      x = (R(0, 1) + R(1, 0)) / s;
      z = (R(1, 2) + R(2, 1)) / s;
      break;
    }
    default: {
      const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 + 2.0 * R(2, 2) - tr));  // 4z
      z = 0.25 * s;
      w = (R(1, 0) - R(0, 1)) / s;
      x = (R(0, 2) + R(2, 0)) / s;
      y = (R(1, 2) + R(2, 1)) / s;
      break;
    }
  }
  Quat q(w, x, y, z);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the header's convention: w >= 0
  q.normalize();
  return q;
}

Mat3 dcm_from_euler_zyx(const EulerZYX& e) { return rot1(e.roll) * rot2(e.pitch) * rot3(e.yaw); }

EulerZYX euler_zyx_from_dcm(const Mat3& D) {
  // D = R1(roll) R2(pitch) R3(yaw) [1, Ch. 2]:
  //   D(0,0) = cp cy, D(0,1) = cp sy, D(0,2) = -sp, D(1,2) = sr cp, D(2,2) = cr cp.
  EulerZYX e;
  // atan2 forms only: no asin, so no NaN from |D(0,2)| slightly above 1, and full accuracy near +-90 deg.
  e.pitch = std::atan2(-D(0, 2), std::hypot(D(0, 0), D(0, 1)));
  const double cp = std::hypot(D(1, 2), D(2, 2));
  // Gimbal lock: roll and yaw are not separable; the header's convention puts the whole Z rotation in yaw.
  // Below this |cos(pitch)| the matrix entries that carry roll are rounding noise of an orthonormal matrix.
  constexpr double gimbal_lock_cos = 1e-12;
  e.roll = cp < gimbal_lock_cos ? 0.0 : std::atan2(D(1, 2), D(2, 2));
  // Yaw from the roll actually chosen [3]: with sr, cr of that roll,
  //   sr D(2,0) - cr D(1,0) = sy,   cr D(1,1) - sr D(2,1) = cy   (exact identities for any pitch),
  // so D is reproduced even when roll was forced to 0 at gimbal lock.
  const double sr = std::sin(e.roll), cr = std::cos(e.roll);
  e.yaw = std::atan2(sr * D(2, 0) - cr * D(1, 0), cr * D(1, 1) - sr * D(2, 1));
  e.yaw = wrap_half_open(e.yaw);
  e.roll = wrap_half_open(e.roll);
  return e;
}

Quat quat_from_euler_zyx(const EulerZYX& e) {
  // D_b_i = R1(r) R2(p) R3(y) = (Rz(y) Ry(p) Rx(r))^T with active elementary rotations, so
  // q_b_i = qz(yaw) (x) qy(pitch) (x) qx(roll) in Hamilton order [1, Ch. 2]. Not sign-normalised.
  const double cy = std::cos(0.5 * e.yaw), sy = std::sin(0.5 * e.yaw);
  const double cp = std::cos(0.5 * e.pitch), sp = std::sin(0.5 * e.pitch);
  const double cr = std::cos(0.5 * e.roll), sr = std::sin(0.5 * e.roll);
  return Quat(cy * cp * cr + sy * sp * sr,   // w
              cy * cp * sr - sy * sp * cr,   // x
              cy * sp * cr + sy * cp * sr,   // y
              sy * cp * cr - cy * sp * sr);  // z
}

EulerZYX euler_zyx_from_quat(const Quat& q_b_i) { return euler_zyx_from_dcm(dcm_from_quat(q_b_i)); }

Vec4 quat_to_wxyz(const Quat& q) { return Vec4(q.w(), q.x(), q.y(), q.z()); }

Quat quat_from_wxyz(const Vec4& wxyz) { return Quat(wxyz(0), wxyz(1), wxyz(2), wxyz(3)); }

Vec4 quat_derivative(const Vec4& q, const Vec3& w) {
  // 1/2 q (x) (0, w), Hamilton product (a, u) (x) (0, w) = (-u.w, a w + u x w).
  const double a = q(0);
  const Vec3 u(q(1), q(2), q(3));
  const Vec3 vec = a * w + u.cross(w);
  return 0.5 * Vec4(-u.dot(w), vec(0), vec(1), vec(2));
}

}  // namespace adcs
