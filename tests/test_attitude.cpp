// test_attitude.cpp — quaternion <-> DCM <-> ZYX Euler angles and quaternion kinematics.  Tag: [attitude]
//
// Summary:
//   1. Elementary rotations are frame (passive) rotations: rot3(90 deg) maps inertial X to body -Y.
//   2. The transpose trap: the quaternion of a +90 deg rotation about Z gives D_b_i = rot3(90 deg), and a 90 deg
//      yaw (Euler, quaternion and DCM routes) gives the same matrix.
//   3. Yaw 180 deg gives D_b_i = diag(-1, -1, 1), the simulation's initial attitude.
//   4. D D^T = I and det D = +1 over a spread of attitudes.
//   5. Round trips q -> D -> q (w >= 0, all four Shepperd branches), Euler -> D -> Euler, Euler -> q -> Euler,
//      including gimbal lock (pitch = +-90 deg exactly and 1e-9 rad from it): no NaN, roll = 0, D reproduced.
//   6. quat_derivative against the exact derivative and finite differences of a pure spin
//      q(t) = q0 (x) (cos(|w| t / 2), sin(|w| t / 2) w/|w|), and the sense of the body rate.
//   7. Scalar-first packing.
// Sources: closed forms only (definitions in attitude.hpp and STYLE.md; Markley & Crassidis 2014, Ch. 2-3).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "adcs/attitude.hpp"
#include "adcs/units.hpp"

using namespace adcs;

namespace {
using units::deg;

double max_abs(const Mat3& A) { return A.cwiseAbs().maxCoeff(); }

// Angle difference wrapped to (-pi, pi].
double angle_diff(double a, double b) { return std::remainder(a - b, units::two_pi); }

std::vector<EulerZYX> euler_spread() {
  std::vector<EulerZYX> out;
  const double yaws[] = {-179.9, -135, -90, -30, 0, 1e-7, 45, 90, 135, 180};
  const double pitches[] = {-90, -89.9999999, -60, -10, 0, 10, 45, 89.9999999, 90};
  const double rolls[] = {-180 + 1e-6, -120, -45, 0, 30, 90, 150, 180};
  for (double y : yaws)
    for (double p : pitches)
      for (double r : rolls) out.push_back(EulerZYX{y * deg, p * deg, r * deg});
  return out;
}

std::vector<Quat> quat_spread() {
  std::vector<Quat> out;
  // A deterministic spread over the unit sphere of R^4 (so the four Shepperd branches are all visited), plus
  // the near-180-degree cases w ~ 0 where the trace branch would lose accuracy.
  for (int k = 0; k < 2000; ++k) {
    const double a = 0.61803398875 * k, b = 0.41421356237 * k, c = 0.73205080757 * k;
    Quat q(std::cos(a) * std::cos(b), std::sin(a) * std::cos(c), std::cos(a) * std::sin(b), std::sin(a) * std::sin(c));
    out.push_back(q.normalized());
  }
  out.push_back(Quat(0, 1, 0, 0));
  out.push_back(Quat(0, 0, 1, 0));
  out.push_back(Quat(0, 0, 0, 1));
  out.push_back(Quat(1e-9, 0.6, 0.8, 0).normalized());
  out.push_back(Quat(1, 0, 0, 0));
  return out;
}
}  // namespace

TEST_CASE("elementary rotations are frame rotations, rot3(90 deg) maps X to -Y", "[attitude]") {
  // Tolerance 1e-15: cos(pi/2) = 6.1e-17 and one product.
  const Vec3 x_b = rot3(90 * deg) * Vec3::UnitX();
  CHECK((x_b - Vec3(0, -1, 0)).norm() <= 1e-15);
  CHECK((rot1(90 * deg) * Vec3::UnitY() - Vec3(0, 0, -1)).norm() <= 1e-15);
  CHECK((rot2(90 * deg) * Vec3::UnitZ() - Vec3(-1, 0, 0)).norm() <= 1e-15);
}

TEST_CASE("the transpose trap: q of +90 deg about Z gives D_b_i = rot3(90 deg)", "[attitude]") {
  // Tolerance 1e-15 per entry: a handful of roundings of O(1) numbers.
  const Quat q(std::cos(45 * deg), 0, 0, std::sin(45 * deg));  // body frame turned +90 deg about Z
  const Mat3 D_b_i = dcm_from_quat(q);
  CHECK(max_abs(D_b_i - rot3(90 * deg)) <= 1e-15);
  CHECK((D_b_i * Vec3::UnitX() - Vec3(0, -1, 0)).norm() <= 1e-15);  // inertial X seen in the body: -Y
  const EulerZYX yaw90{90 * deg, 0, 0};
  CHECK(max_abs(dcm_from_euler_zyx(yaw90) - rot3(90 * deg)) <= 1e-15);
  CHECK(max_abs(dcm_from_quat(quat_from_euler_zyx(yaw90)) - rot3(90 * deg)) <= 1e-15);
  CHECK(quat_from_euler_zyx(yaw90).z() > 0.0);  // same quaternion, not its conjugate
  CHECK(std::abs(euler_zyx_from_quat(q).yaw - 90 * deg) <= 1e-15);
}

TEST_CASE("yaw 180 deg gives D_b_i = diag(-1, -1, 1)", "[attitude]") {
  // Tolerance 1e-15: sin(pi) = 1.2e-16.
  const EulerZYX e{180 * deg, 0, 0};
  const Mat3 expected = Vec3(-1, -1, 1).asDiagonal();
  CHECK(max_abs(dcm_from_euler_zyx(e) - expected) <= 1e-15);
  CHECK(max_abs(dcm_from_quat(quat_from_euler_zyx(e)) - expected) <= 1e-15);
  const EulerZYX back = euler_zyx_from_dcm(expected);
  CHECK(std::abs(back.yaw - units::pi) <= 1e-15);  // (-pi, pi]: +pi, not -pi
  CHECK(back.pitch == 0.0);
  CHECK(back.roll == 0.0);
}

TEST_CASE("DCMs are proper orthonormal", "[attitude]") {
  // Tolerance 1e-14: products of unit-norm rows, 3 terms each.
  double worst_orth = 0.0, worst_det = 0.0;
  for (const EulerZYX& e : euler_spread()) {
    const Mat3 D = dcm_from_euler_zyx(e);
    worst_orth = std::max(worst_orth, max_abs(D * D.transpose() - Mat3::Identity()));
    worst_det = std::max(worst_det, std::abs(D.determinant() - 1.0));
  }
  for (const Quat& q : quat_spread()) {
    const Mat3 D = dcm_from_quat(q);
    worst_orth = std::max(worst_orth, max_abs(D * D.transpose() - Mat3::Identity()));
    worst_det = std::max(worst_det, std::abs(D.determinant() - 1.0));
  }
  CHECK(worst_orth <= 1e-14);
  CHECK(worst_det <= 1e-14);
  // A non-normalised quaternion is normalised first.
  CHECK(max_abs(dcm_from_quat(Quat(2, 0, 0, 2)) - rot3(90 * deg)) <= 1e-15);
}

TEST_CASE("quaternion -> DCM -> quaternion (Shepperd, w >= 0)", "[attitude]") {
  // Tolerance 1e-14 per component: Shepperd divides by the largest component (>= 1/2), so errors stay at a few
  // ulps; the DCM from the recovered quaternion must match to the same level.
  double worst_q = 0.0, worst_D = 0.0;
  for (const Quat& q : quat_spread()) {
    const Mat3 D = dcm_from_quat(q);
    const Quat r = quat_from_dcm(D);
    REQUIRE(r.w() >= 0.0);
    const Quat q_pos = q.w() < 0 ? Quat(-q.w(), -q.x(), -q.y(), -q.z()) : q;
    double err = (quat_to_wxyz(r) - quat_to_wxyz(q_pos)).cwiseAbs().maxCoeff();
    if (std::abs(q.w()) < 1e-8) err = std::min(err, (quat_to_wxyz(r) + quat_to_wxyz(q_pos)).cwiseAbs().maxCoeff());
    worst_q = std::max(worst_q, err);
    worst_D = std::max(worst_D, max_abs(dcm_from_quat(r) - D));
    CHECK(std::abs(r.norm() - 1.0) <= 1e-15);
  }
  CHECK(worst_q <= 1e-14);
  CHECK(worst_D <= 1e-14);
}

TEST_CASE("Euler ZYX round trips, gimbal lock included", "[attitude]") {
  // Tolerances: the DCM rebuilt from the extracted angles matches to 1e-14 everywhere (gimbal lock included,
  // where the angles are not unique); away from +-90 deg pitch (|cos pitch| > 1e-3) the angles themselves match
  // to 1e-12 rad (conditioning 1/cos(pitch) times ulps); pitch matches to 1e-14 rad everywhere, gimbal lock
  // included, because it is extracted as atan2(-D(0,2), hypot(D(0,0), D(0,1))) (an asin would lose 1e-8 rad
  // there, its derivative being infinite). Measured: 5.7e-16, 8.9e-16, 4.4e-16.
  double worst_D = 0.0, worst_angle = 0.0, worst_pitch = 0.0;
  for (const EulerZYX& e : euler_spread()) {
    for (int route = 0; route < 2; ++route) {
      const EulerZYX b = route == 0 ? euler_zyx_from_dcm(dcm_from_euler_zyx(e))
                                    : euler_zyx_from_quat(quat_from_euler_zyx(e));
      REQUIRE(std::isfinite(b.yaw));
      REQUIRE(std::isfinite(b.pitch));
      REQUIRE(std::isfinite(b.roll));
      REQUIRE(b.yaw > -units::pi);
      REQUIRE(b.yaw <= units::pi);
      REQUIRE(b.roll > -units::pi);
      REQUIRE(b.roll <= units::pi);
      REQUIRE(std::abs(b.pitch) <= units::pi / 2);
      worst_D = std::max(worst_D, max_abs(dcm_from_euler_zyx(b) - dcm_from_euler_zyx(e)));
      worst_pitch = std::max(worst_pitch, std::abs(b.pitch - e.pitch));
      if (std::cos(e.pitch) > 1e-3) {
        worst_angle = std::max({worst_angle, std::abs(angle_diff(b.yaw, e.yaw)), std::abs(angle_diff(b.roll, e.roll))});
      }
    }
  }
  CHECK(worst_D <= 1e-14);
  CHECK(worst_angle <= 1e-12);
  CHECK(worst_pitch <= 1e-14);

  SECTION("at gimbal lock roll is 0 and yaw takes the whole Z rotation") {
    // pitch +90: D depends on yaw - roll only; pitch -90: on yaw + roll. Tolerance 1e-14 rad (few ulps).
    const EulerZYX up{50 * deg, 90 * deg, 20 * deg};
    const EulerZYX u = euler_zyx_from_dcm(dcm_from_euler_zyx(up));
    CHECK(u.roll == 0.0);
    CHECK(std::abs(u.yaw - 30 * deg) <= 1e-14);
    CHECK(std::abs(u.pitch - 90 * deg) <= 1e-14);
    const EulerZYX down{50 * deg, -90 * deg, 20 * deg};
    const EulerZYX d = euler_zyx_from_dcm(dcm_from_euler_zyx(down));
    CHECK(d.roll == 0.0);
    CHECK(std::abs(d.yaw - 70 * deg) <= 1e-14);
  }
  SECTION("entries slightly outside [-1, 1] give no NaN") {
    Mat3 D = rot2(90 * deg);
    D(0, 2) = -1.0 - 1e-15;  // rounding of a product of DCMs
    const EulerZYX e = euler_zyx_from_dcm(D);
    CHECK(std::isfinite(e.pitch));
    CHECK(std::abs(e.pitch - 90 * deg) <= 1e-7);
  }
}

TEST_CASE("quat_derivative: pure spin, exact and finite-difference derivative", "[attitude]") {
  const Vec3 w(0.3, -0.7, 0.45);  // rad/s, body frame
  const double wn = w.norm();
  const Quat q0 = Quat(0.4, -0.2, 0.7, 0.5).normalized();
  const auto q_at = [&](double t) {
    const Vec3 axis = w / wn;
    const Quat spin(std::cos(0.5 * wn * t), std::sin(0.5 * wn * t) * axis.x(), std::sin(0.5 * wn * t) * axis.y(),
                    std::sin(0.5 * wn * t) * axis.z());
    return quat_to_wxyz(q0 * spin);  // Eigen's * is the Hamilton product
  };
  const double t = 2.7;
  const Vec4 qdot = quat_derivative(q_at(t), w);
  SECTION("against the exact derivative q0 (x) (-|w|/2 sin, |w|/2 cos w_hat)") {
    // Tolerance 1e-15: same closed form, a few roundings.
    const Vec3 axis = w / wn;
    const double s = std::sin(0.5 * wn * t), c = std::cos(0.5 * wn * t);
    const Quat dspin(-0.5 * wn * s, 0.5 * wn * c * axis.x(), 0.5 * wn * c * axis.y(), 0.5 * wn * c * axis.z());
    const Vec4 exact = quat_to_wxyz(q0 * dspin);
    CHECK((qdot - exact).cwiseAbs().maxCoeff() <= 1e-15);
  }
  SECTION("against central finite differences") {
    // h = 1e-5 s: truncation |q'''| h^2 / 6 ~ (|w|/2)^3 h^2 / 6 = 1.3e-12, rounding 1e-16 / h = 1e-11; 1e-10.
    const double h = 1e-5;
    const Vec4 fd = (q_at(t + h) - q_at(t - h)) / (2 * h);
    CHECK((qdot - fd).cwiseAbs().maxCoeff() <= 1e-10);
  }
  SECTION("a positive rate about body Z turns the body frame positively: D_b_i(t) = rot3(w t)") {
    // Tolerance 1e-15 per entry.
    const double rate = 0.024;  // rad/s, the simulation's initial rate
    const Vec3 wz(0, 0, rate);
    const Quat q(std::cos(0.5 * rate * 10.0), 0, 0, std::sin(0.5 * rate * 10.0));
    CHECK(max_abs(dcm_from_quat(q) - rot3(rate * 10.0)) <= 1e-15);
    const Vec4 d = quat_derivative(quat_to_wxyz(q), wz);
    CHECK(std::abs(d(3) - 0.5 * rate * std::cos(0.5 * rate * 10.0)) <= 1e-17);
    CHECK(std::abs(d(0) + 0.5 * rate * std::sin(0.5 * rate * 10.0)) <= 1e-17);
  }
  SECTION("the derivative is orthogonal to q (the norm is preserved)") {
    CHECK(std::abs(qdot.dot(q_at(t))) <= 1e-16);
  }
}

TEST_CASE("scalar-first packing", "[attitude]") {
  const Quat q(0.1, 0.2, 0.3, 0.4);  // Eigen's constructor is (w, x, y, z)
  const Vec4 v = quat_to_wxyz(q);
  CHECK(v(0) == 0.1);
  CHECK(v(1) == 0.2);
  CHECK(v(2) == 0.3);
  CHECK(v(3) == 0.4);
  const Quat back = quat_from_wxyz(v);
  CHECK(back.w() == 0.1);
  CHECK(back.x() == 0.2);
  CHECK(back.z() == 0.4);
}
