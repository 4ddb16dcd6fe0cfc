// test_controller.cpp — the Sun-pointing law and unloading (controller.hpp).
//
// 1. pointing_error is the angle between +X and s_b, exact at 0, 90 and 180 deg (closed form).
// 2. The control axis: with the Sun along body +Y, the body torque must be about +Z (x_hat x s_b), which turns
//    +X toward +Y (right-hand rule); with the wrong sign the craft would settle pointing away from the Sun.
// 3. Near the target the law is a PD: u = kp e - kd w (closed form of the law).
// 4. The known magnetorquer torque is fed forward: tau_rw = tau_mtq - u when nothing saturates.
// 5. The torque limit scales the whole command by one factor (the direction is kept).
// 6. The law is continuous through theta = pi (no NaN) and still turns +X toward the Sun.
// 7. Through the shadow (no Sun vector) the law flies the last measured s_b propagated with the gyro: at a
//    constant rate it equals the closed-form rotation R(-w t) s_b(0); with no Sun seen yet it damps the rate.
// 8. pointing_error's one-entry memo returns what the computation gives: repeats, a different vector, the
//    signs of zero (atan2(0, -0) = pi, atan2(0, +0) = 0) and back, compared bit for bit with atan2(|x x s|, s_x).
#include <catch2/catch.hpp>
#include <cstring>
#include <limits>
#include <thread>
#include <vector>
#include <cmath>

#include "adcs/controller.hpp"
#include "adcs/units.hpp"

using namespace adcs;

namespace {
SensorReadings readings(const Vec3& s_b, const Vec3& w = Vec3::Zero()) {
  SensorReadings y;
  y.s_b = s_b.normalized();
  y.w_b_bi = w;
  y.b_b = Vec3(1e-5, 2e-5, -3e-5);
  y.Omega_rw = Vec3::Zero();
  return y;
}
}  // namespace

TEST_CASE("pointing error angle", "[controller]") {
  CHECK(pointing_error(Vec3(1, 0, 0)) == 0.0);
  CHECK(pointing_error(Vec3(0, 1, 0)) == Approx(units::pi / 2).epsilon(1e-15));
  CHECK(pointing_error(Vec3(-1, 0, 0)) == Approx(units::pi).epsilon(1e-15));
  CHECK(pointing_error(Vec3(std::cos(1e-9), std::sin(1e-9), 0)) == Approx(1e-9).epsilon(1e-12));  // no acos loss
}

TEST_CASE("the control torque turns +X toward the Sun", "[controller]") {
  ControllerParams c;
  c.unloading = false;
  SunPointingController ctrl(c, WheelParams{}, MtqParams{});
  const Commands cmd = ctrl.step(readings(Vec3(0, 1, 0)));
  CHECK(cmd.u_b[2] > 0);  // about +Z: x_hat x y_hat = z_hat
  CHECK(std::fabs(cmd.u_b[0]) < 1e-15);
  CHECK(std::fabs(cmd.u_b[1]) < 1e-15);
  CHECK(cmd.tau_rw_b[2] < 0);  // the wheels take the reaction: tau_rw = -u
}

TEST_CASE("near the target the law is a PD", "[controller]") {
  ControllerParams c;
  c.unloading = false;
  SunPointingController ctrl(c, WheelParams{}, MtqParams{});
  const double a = 1e-3;  // rad, well inside the linear zone (kp/kd a < w_max)
  const Vec3 w(1e-5, -2e-5, 3e-5);
  const Commands cmd = ctrl.step(readings(Vec3(std::cos(a), 0, std::sin(a)), w));
  // e = a * unit(x_hat x s) = a * (0, -1, 0)
  const Vec3 expected = c.kp * Vec3(0, -a, 0) - c.kd * w;
  for (int k = 0; k < 3; ++k) CHECK(cmd.u_b[k] == Approx(expected[k]).margin(1e-15));
}

TEST_CASE("the known magnetorquer torque is fed forward to the wheels", "[controller]") {
  ControllerParams c;
  MtqParams m;
  m.k_mtr = -0.01;
  SunPointingController ctrl(c, WheelParams{}, m);
  SensorReadings y = readings(Vec3(std::cos(1e-4), std::sin(1e-4), 0));
  y.Omega_rw = Vec3(50, -30, 20);
  const Commands cmd = ctrl.step(y);
  const Vec3 m_expected = mtq_dipole(m, WheelParams{}.J_rw * y.Omega_rw, y.b_b);
  for (int k = 0; k < 3; ++k) CHECK(cmd.m_mtq_b[k] == m_expected[k]);
  const Vec3 tau_expected = mtq_torque(m_expected, y.b_b) - cmd.u_b;
  for (int k = 0; k < 3; ++k) CHECK(cmd.tau_rw_b[k] == Approx(tau_expected[k]).margin(1e-18));
}

TEST_CASE("the torque limit keeps the direction of the command", "[controller]") {
  ControllerParams c;
  c.unloading = false;
  SunPointingController ctrl(c, WheelParams{}, MtqParams{});
  const Commands cmd = ctrl.step(readings(Vec3(0.2, 0.7, -0.5), Vec3(0.01, 0.02, 0.024)));
  CHECK(cmd.tau_rw_b.cwiseAbs().maxCoeff() == Approx(0.075).epsilon(1e-15));
  const Vec3 dir = cmd.tau_rw_b.normalized(), want = (-cmd.u_b).normalized();
  CHECK(dir.dot(want) == Approx(1.0).epsilon(1e-14));
}

TEST_CASE("the law is defined with the Sun exactly behind", "[controller]") {
  ControllerParams c;
  c.unloading = false;
  SunPointingController ctrl(c, WheelParams{}, MtqParams{});
  const Commands cmd = ctrl.step(readings(Vec3(-1, 0, 0)));
  CHECK(cmd.u_b.allFinite());
  CHECK(cmd.u_b.norm() > 0);  // it does not sit at the unstable equilibrium
  CHECK(cmd.point_err == Approx(units::pi));
}

TEST_CASE("through the shadow the law flies the Sun vector propagated with the gyro", "[controller]") {
  // Closed form: a body turning at a constant rate w sees a fixed inertial direction s turn by -w:
  // s_b(t) = R(-w t) s_b(0) (Rodrigues). The law must point at that estimate as it would at a measurement.
  ControllerParams c;
  SunPointingController ctrl(c, WheelParams{}, MtqParams{});
  const Vec3 w(0.002, -0.001, 0.003);  // rad/s
  const Vec3 s0 = Vec3(0.6, 0.8, 0.0);
  SensorReadings y = readings(s0, w);
  y.t = 0;
  (void)ctrl.step(y);  // sunlit: the estimate is the measurement
  const double dt = 0.1;
  Commands last{};
  for (int k = 1; k <= 600; ++k) {  // 60 s in umbra
    SensorReadings z = readings(Vec3::Zero(), w);
    z.t = k * dt;
    z.sun_valid = false;
    last = ctrl.step(z);
  }
  const double t = 60, phi = w.norm() * t;
  const Vec3 n = w.normalized();
  const Vec3 s_true = s0 * std::cos(phi) - n.cross(s0) * std::sin(phi) + n * (n.dot(s0) * (1 - std::cos(phi)));
  SensorReadings truth = readings(s_true, w);
  truth.t = t;
  const Commands expect = ctrl.compute(truth);
  INFO("pointing error flown " << last.point_err << " rad, from the true direction " << expect.point_err);
  // Rounding only (a constant rate makes each step's rotation exact): 1e-12 rad over 600 steps.
  CHECK(last.point_err == Approx(expect.point_err).margin(1e-12));
  CHECK((last.u_b - expect.u_b).norm() < 1e-12);
}

TEST_CASE("with no Sun seen yet the law damps the rate and keeps unloading", "[controller]") {
  ControllerParams c;
  MtqParams m;
  SunPointingController ctrl(c, WheelParams{}, m);
  SensorReadings y = readings(Vec3::Zero(), Vec3(0.01, 0.0, -0.02));
  y.sun_valid = false;
  y.b_b = Vec3(2e-5, -1e-5, 3e-5);
  y.Omega_rw = Vec3(100, -50, 20);
  const Commands cmd = ctrl.step(y);
  CHECK(cmd.point_err == -1);
  CHECK((cmd.u_b + c.kd * y.w_b_bi).norm() < 1e-15);           // u = -kd w
  CHECK((cmd.m_mtq_b - mtq_dipole(m, WheelParams{}.J_rw * y.Omega_rw, y.b_b)).norm() == 0);  // unloading on
}

TEST_CASE("pointing_error's memo returns what the computation gives", "[controller]") {
  const auto direct = [](const Vec3& s) { return std::atan2(Vec3::UnitX().cross(s).norm(), s.x()); };
  const std::vector<Vec3> seq = {Vec3(0.6, 0.8, 0),  Vec3(0.6, 0.8, 0), Vec3(0.6, 0, 0.8),   Vec3(+0.0, 0, 0),
                                 Vec3(-0.0, 0, 0),   Vec3(-0.0, 0, 0),  Vec3(+0.0, 0, 0),   Vec3(0.6, 0.8, 0),
                                 Vec3(-1, 1e-300, 0), Vec3(-1, 0, 1e-300)};
  for (const Vec3& s : seq) {
    const double a = pointing_error(s), b = direct(s);
    CHECK(std::memcmp(&a, &b, sizeof a) == 0);
  }
  CHECK(pointing_error(Vec3(-0.0, 0, 0)) == units::pi);
  CHECK(pointing_error(Vec3(+0.0, 0, 0)) == 0.0);
  // A thread's first call with any vector computes it, (NaN, 0, 0) included (a review found 0 returned there).
  double first = 0;
  std::thread([&] { first = pointing_error(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0)); }).join();
  CHECK(std::isnan(first));
}
