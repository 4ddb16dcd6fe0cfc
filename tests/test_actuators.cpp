// test_actuators.cpp — wheel limits and the magnetorquer law (actuators.hpp).
//
// 1. Torque clipping at +-0.075 N m (the assignment's limit) per axis.
// 2. The speed limit: a wheel at its limit takes no torque that pushes it further, and is released at once by a
//    torque back (NASA 42's wheel model).
// 3. The time to the speed limit at constant acceleration (closed form (limit - Omega) / Omega_dot).
// 4. The dipole law in SI: b = 30 000 nT along Z and h = 0.05 N m s along X with k = -0.01 1/s give
//    t_hat = -5e-4 N m along X, d = b x t_hat / b_avg^2 = -16.667 A m^2 along Y, and d x b = t_hat exactly
//    (b is perpendicular to t_hat and |b| = b_avg): hand-computed.
// 5. Per-coil saturation at 30 A m^2.
#include <catch2/catch.hpp>
#include <cmath>

#include "adcs/actuators.hpp"
#include "adcs/units.hpp"

using namespace adcs;

TEST_CASE("wheel torque is clipped per axis", "[actuators]") {
  WheelParams p;
  const Vec3 t = clip_wheel_torque(p, Vec3(0.2, -0.01, -1.0));
  CHECK(t[0] == 0.075);
  CHECK(t[1] == -0.01);
  CHECK(t[2] == -0.075);
}

TEST_CASE("a wheel at its speed limit is not pushed further but may be torqued back", "[actuators]") {
  WheelParams p;
  p.Omega_max = units::rpm_to_rad_s(4000);
  const Vec3 Om(p.Omega_max, -p.Omega_max, 100.0);
  const Vec3 t = speed_limit_wheel_torque(p, Vec3(0.05, -0.05, 0.05), Om);
  CHECK(t[0] == 0.0);   // at +limit, pushed further up: refused
  CHECK(t[1] == 0.0);   // at -limit, pushed further down: refused
  CHECK(t[2] == 0.05);  // below the limit: untouched
  const Vec3 back = speed_limit_wheel_torque(p, Vec3(-0.05, 0.05, 0), Om);
  CHECK(back[0] == -0.05);  // released at once
  CHECK(back[1] == 0.05);
}

TEST_CASE("time to the speed limit at constant acceleration", "[actuators]") {
  WheelParams p;
  p.Omega_max = 400;
  const WheelLimitHit h = time_to_speed_limit(p, Vec3(390, 0, -395), Vec3(2.0, 0, -1.0));
  CHECK(h.axis == 0);  // (400 - 390) / 2 = 5 s before (400 - 395) / 1 = 5 s? tie broken by order: both 5 s
  CHECK(h.dt == Approx(5.0));
  const WheelLimitHit h2 = time_to_speed_limit(p, Vec3(390, 0, -395), Vec3(1.0, 0, -1.0));
  CHECK(h2.axis == 2);
  CHECK(h2.dt == Approx(5.0));
  const WheelLimitHit none = time_to_speed_limit(p, Vec3(0, 0, 0), Vec3(0, 0, 0));
  CHECK(none.axis == -1);
  CHECK(std::isinf(none.dt));
}

TEST_CASE("magnetorquer dipole in SI units", "[actuators]") {
  MtqParams p;
  p.b_avg = units::nT_to_T(30000);
  p.k_mtr = -0.01;
  const Vec3 b(0, 0, units::nT_to_T(30000));
  const Vec3 h(0.05, 0, 0);
  const Vec3 d = mtq_dipole(p, h, b);
  CHECK(d[0] == Approx(0).margin(1e-12));
  CHECK(d[1] == Approx(-50.0 / 3.0).epsilon(1e-12));
  CHECK(d[2] == Approx(0).margin(1e-12));
  const Vec3 tau = mtq_torque(d, b);
  CHECK(tau[0] == Approx(-5e-4).epsilon(1e-12));  // = k_mtr h: opposes the wheel momentum
  CHECK(tau[1] == Approx(0).margin(1e-18));
  CHECK(tau[2] == Approx(0).margin(1e-18));
}

TEST_CASE("each coil saturates at its own limit", "[actuators]") {
  MtqParams p;
  p.k_mtr = -0.01;
  const Vec3 b = Vec3(2e-5, -3e-5, 4e-5);
  const Vec3 d = mtq_dipole(p, Vec3(5.0, 3.0, -2.0), b);  // far beyond the limit unsaturated
  for (int k = 0; k < 3; ++k) CHECK(std::fabs(d[k]) <= 30.0);
  CHECK(d.cwiseAbs().maxCoeff() == 30.0);
  // the sign of each coil is that of the unsaturated law
  const Vec3 raw = b.cross(p.k_mtr * Vec3(5.0, 3.0, -2.0)) / (p.b_avg * p.b_avg);
  for (int k = 0; k < 3; ++k) CHECK((d[k] > 0) == (raw[k] > 0));
}

TEST_CASE("the wheel drive's speed limiter reaches the limit at the end of the period", "[actuators]") {
  // With dt > 0 a wheel takes no more torque toward its limit than J_rw (Omega_max - |Omega|) / dt: held for dt
  // at constant acceleration it lands on the limit (closed form), and torque back is untouched.
  WheelParams p;
  p.Omega_max = 400;
  const double dt = 0.1;
  const Vec3 Om(399.9, -399.99, 10.0);
  const Vec3 t = speed_limit_wheel_torque(p, Vec3(0.075, -0.075, 0.075), Om, dt);
  CHECK(t[0] == Approx(p.J_rw * 0.1 / dt).epsilon(1e-9));   // 0.01911 N m
  CHECK(t[1] == Approx(-p.J_rw * 0.01 / dt).epsilon(1e-9));  // toward -400
  CHECK(t[2] == 0.075);                                      // far from the limit: the command
  CHECK(Om[0] + t[0] / p.J_rw * dt == Approx(p.Omega_max).epsilon(1e-12));
  const Vec3 back = speed_limit_wheel_torque(p, Vec3(-0.075, 0.075, 0), Om, dt);
  CHECK(back[0] == -0.075);
  CHECK(back[1] == 0.075);
}
