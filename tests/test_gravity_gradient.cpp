// test_gravity_gradient.cpp — the gravity-gradient torque (gravity_gradient.hpp). Tag: [gravity_gradient].
//
// Summary:
//   1. r_b along a principal axis gives no torque (the mission inertia's eigenvectors and a diagonal inertia).
//   2. r_b turned by theta in a principal plane: |tau| = 3 mu / (2 r^3) |J_a - J_b| sin 2 theta about the third
//      axis, with its sign, for the three planes and a spread of theta [W, Sec. 17.2].
//   3. The 600-kg configuration (J of the assignment, r = 7130 km): the largest torque over all directions is
//      3 mu / (2 r^3) (lambda_max - lambda_min) = 3.641e-4 N m (eigenvalues 309.971, 360.024, 530.705 kg m^2),
//      reached at 45 deg between the principal axes of the largest and the smallest moment; a 1-deg sweep over
//      the sphere stays below it (its maximum: 3.6409e-4 N m).
//   4. Pitch libration: a rigid body in a circular orbit, principal axes near the local-vertical-local-horizontal
//      frame, pitch 1 mrad, integrated with RK4 (1 s) under this torque only, oscillates in pitch with
//      omega = n sqrt(3 (J_x - J_z) / J_y) [H, Ch. 8; W, Sec. 17.2] (x along-track, y the negative orbit normal,
//      z nadir); measured 4418.09 s against the closed form's 4418.09 s (orbit 5991.63 s), relative difference
//      2.5e-7 = (2 theta0)^2 / 16, the amplitude effect of the exact sin 2 theta law.
// Sources:
//   [W] Wertz (1978) Sec. 17.2: the torque and its principal-plane form.
//   [H] Hughes (1986) Ch. 8: the linearised pitch equation J_y theta'' + 3 n^2 (J_x - J_z) theta = 0.
//   [A] the assignment: J = [[310, 1.11, 1.01], [1.11, 360, -0.35], [1.01, -0.35, 530.7]] kg m^2, a = 7130 km.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "adcs/error.hpp"
#include "adcs/gravity_gradient.hpp"
#include "adcs/units.hpp"
#include "body_util.hpp"

using namespace adcs;

namespace {
using testutil::mission_inertia;
constexpr double r_orbit = 7130e3;  // m [A]

Mat3 skew(const Vec3& w) {
  Mat3 S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}
}  // namespace

TEST_CASE("no torque with the position along a principal axis", "[gravity_gradient]") {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(mission_inertia());
  for (int k = 0; k < 3; ++k) {
    for (double sgn : {1.0, -1.0}) {
      const Vec3 r_b = sgn * r_orbit * eig.eigenvectors().col(k);
      // 1e-15 N m: the eigenvectors are accurate to ~1e-15 rad, times 3 mu / r^3 * 530 kg m^2 ~ 2e-3 N m
      CHECK(gravity_gradient_torque(r_b, mission_inertia()).norm() <= 1e-15);
    }
  }
  const Mat3 J = Vec3(310, 360, 530.7).asDiagonal();
  for (int k = 0; k < 3; ++k) {
    // diagonal inertia: u x (J u) is exactly zero in floating point
    CHECK(gravity_gradient_torque(r_orbit * Vec3::Unit(k), J).norm() == 0.0);
  }
}

TEST_CASE("principal-plane closed form 3 mu / (2 r^3) (J_a - J_b) sin 2 theta", "[gravity_gradient]") {
  const Vec3 Jd(310, 360, 530.7);
  const Mat3 J = Jd.asDiagonal();
  const double k = 3.0 * earth::mu / (2.0 * std::pow(r_orbit, 3));
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;  // r turns from axis a toward axis b; the torque is about c
    for (double th_deg : {1.0, 10.0, 30.0, 45.0, 60.0, 89.0, 135.0, -20.0}) {
      const double th = th_deg * units::deg;
      const Vec3 r_b = r_orbit * (std::cos(th) * Vec3::Unit(a) + std::sin(th) * Vec3::Unit(b));
      const Vec3 tau = gravity_gradient_torque(r_b, J);
      // (u x J u)_c = u_a u_b (J_b - J_a) for u = cos th e_a + sin th e_b: the sign is part of the closed form
      const double expected = k * (Jd[b] - Jd[a]) * std::sin(2 * th);
      // 1e-16 N m: rounding of torques <= 4e-4 N m (a few ulps, ~1e-19), with margin
      CHECK(tau[c] == Approx(expected).margin(1e-16));
      CHECK(tau[a] == Approx(0).margin(1e-16));
      CHECK(tau[b] == Approx(0).margin(1e-16));
    }
  }
}

TEST_CASE("peak torque of the 600-kg configuration at 7130 km", "[gravity_gradient]") {
  const Mat3 J = mission_inertia();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(J);  // eigenvalues ascending
  const Vec3 lam = eig.eigenvalues();
  const double peak = 3.0 * earth::mu / (2.0 * std::pow(r_orbit, 3)) * (lam[2] - lam[0]);
  INFO("eigenvalues " << lam.transpose() << " kg m^2, closed-form peak " << peak << " N m");
  CHECK(peak == Approx(3.641e-4).margin(0.0005e-4));  // the figure stated in the summary, to its 4 digits
  // At 45 deg between the axes of the largest and smallest moment the closed form is reached.
  const Vec3 u45 = (eig.eigenvectors().col(0) + eig.eigenvectors().col(2)).normalized();
  CHECK(gravity_gradient_torque(r_orbit * u45, J).norm() == Approx(peak).margin(1e-15));  // rounding, as above
  // A 1-deg sweep over the sphere never exceeds it and comes within 1e-3 of it (grid spacing 1 deg: the
  // maximum is flat to second order, (0.5 deg)^2 * 2 ~ 1.5e-4 relative at worst).
  double worst = 0;
  for (int i = 0; i <= 180; ++i) {
    const double lat = (i - 90) * units::deg;
    for (int j = 0; j < 360; ++j) {
      const double lon = j * units::deg;
      const Vec3 u(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
      worst = std::max(worst, gravity_gradient_torque(r_orbit * u, J).norm());
    }
  }
  INFO("sweep maximum " << worst << " N m");
  CHECK(worst <= peak * (1 + 1e-12));
  CHECK(worst >= peak * (1 - 1e-3));
}

TEST_CASE("bad positions are rejected", "[gravity_gradient]") {
  const Mat3 J = mission_inertia();
  CHECK_THROWS_AS(gravity_gradient_torque(Vec3::Zero(), J), ConfigError);
  CHECK_THROWS_AS(gravity_gradient_torque(Vec3(NAN, 0, 0), J), ConfigError);
  CHECK_THROWS_WITH(gravity_gradient_torque(Vec3(0.5, 0, 0), J), Catch::Contains("|r_b| = 0.5 m"));
}

TEST_CASE("pitch libration period matches n sqrt(3 (J_x - J_z) / J_y)", "[gravity_gradient]") {
  // The mission's moments with the largest along-track (x) and the smallest toward nadir (z): the stable pitch
  // configuration. Diagonal, so a pure pitch motion stays a pure pitch motion.
  const Vec3 Jd(530.7, 360.0, 310.0);
  const Mat3 J = Jd.asDiagonal();
  const Mat3 J_inv = J.inverse();
  const double n = std::sqrt(earth::mu / std::pow(r_orbit, 3));
  const double omega_p = n * std::sqrt(3.0 * (Jd.x() - Jd.z()) / Jd.y());
  const double T_closed = units::two_pi / omega_p;

  // Circular orbit in the inertial X-Y plane. Orbit frame o: x along-track, y = -orbit normal, z nadir.
  auto D_i_o = [&](double t) {
    const double c = std::cos(n * t), s = std::sin(n * t);
    Mat3 D;
    D.col(0) = Vec3(-s, c, 0);
    D.col(1) = Vec3(0, 0, -1);
    D.col(2) = Vec3(-c, -s, 0);
    return D;
  };
  auto r_i = [&](double t) { return Vec3(r_orbit * std::cos(n * t), r_orbit * std::sin(n * t), 0); };
  const double theta0 = 1e-3;  // rad
  Mat3 R2;  // D_b_o of a pitch theta0 about y
  R2 << std::cos(theta0), 0, -std::sin(theta0), 0, 1, 0, std::sin(theta0), 0, std::cos(theta0);
  Mat3 D = R2 * D_i_o(0).transpose();  // D_b_i
  Vec3 w(0, -n, 0);                    // w_b_bi: the orbit frame's rate n about +Z = -y_o

  struct Deriv {
    Mat3 dD;
    Vec3 dw;
  };
  auto f = [&](double t, const Mat3& Dbi, const Vec3& wb) {
    const Vec3 tau = gravity_gradient_torque(Dbi * r_i(t), J);
    return Deriv{-skew(wb) * Dbi, J_inv * (tau - wb.cross(J * wb))};
  };
  auto pitch = [&](double t, const Mat3& Dbi) {
    const Mat3 Dbo = Dbi * D_i_o(t);
    return std::atan2(-Dbo(0, 2), Dbo(0, 0));
  };

  const double h = 1.0;  // s
  std::vector<double> ups;  // upward zero crossings of the pitch angle
  double t = 0, th_prev = pitch(0, D), worst_roll_yaw = 0;
  while (t < 5.5 * T_closed) {
    const Deriv k1 = f(t, D, w);
    const Deriv k2 = f(t + h / 2, D + h / 2 * k1.dD, w + h / 2 * k1.dw);
    const Deriv k3 = f(t + h / 2, D + h / 2 * k2.dD, w + h / 2 * k2.dw);
    const Deriv k4 = f(t + h, D + h * k3.dD, w + h * k3.dw);
    D += h / 6 * (k1.dD + 2 * k2.dD + 2 * k3.dD + k4.dD);
    w += h / 6 * (k1.dw + 2 * k2.dw + 2 * k3.dw + k4.dw);
    t += h;
    const double th = pitch(t, D);
    if (th_prev < 0 && th >= 0) ups.push_back(t - h * th / (th - th_prev));
    th_prev = th;
    const Mat3 Dbo = D * D_i_o(t);
    worst_roll_yaw = std::max({worst_roll_yaw, std::fabs(Dbo(1, 2)), std::fabs(Dbo(0, 1))});
  }
  REQUIRE(ups.size() >= 4);
  const double T_meas = (ups.back() - ups.front()) / static_cast<double>(ups.size() - 1);
  INFO("orbit period " << units::two_pi / n << " s, libration closed form " << T_closed << " s, measured "
                       << T_meas << " s over " << ups.size() - 1 << " periods, relative difference "
                       << (T_meas - T_closed) / T_closed << ", roll/yaw <= " << worst_roll_yaw);
  // 1e-5 relative: the amplitude effect of the exact sin 2 theta law is (2 theta0)^2 / 16 = 2.5e-7, RK4 at
  // 1 s (omega_p h = 1.4e-3) errs ~1e-12, and the interpolated crossings ~1e-9 s.
  CHECK(T_meas == Approx(T_closed).epsilon(1e-5));
  CHECK(worst_roll_yaw <= 1e-12);  // the motion stays in the pitch plane (rounding only)
}
