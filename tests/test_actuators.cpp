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
// 6. The speed limiter's shortcut (no division for a wheel far from its limit) gives the bits of the plain
//    formula J_rw (Omega_max - |Omega|) / dt, over random draws and at both tests' edges.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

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

TEST_CASE("the speed limiter's shortcut gives the plain formula's bits", "[actuators]") {
  // The limiter as it was written before the shortcut: every outward torque compared with J_rw room / dt.
  const auto plain = [](const WheelParams& p, const Vec3& tau, const Vec3& Omega, double dt) {
    Vec3 out = tau;
    for (int k = 0; k < 3; ++k) {
      const bool outward = (tau[k] > 0 && Omega[k] >= 0) || (tau[k] < 0 && Omega[k] <= 0);
      if (!outward) continue;
      const double room = p.Omega_max - std::fabs(Omega[k]);
      if (room <= 0) {
        out[k] = 0;
      } else if (dt > 0) {
        const double most = p.J_rw * room / dt;
        if (std::fabs(tau[k]) > most) out[k] = std::copysign(most, tau[k]);
      }
    }
    return out;
  };
  std::mt19937_64 rng(20261222);
  const auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const auto log_u = [&](double lo, double hi) { return std::exp(u(std::log(lo), std::log(hi))); };
  const double eps = std::numeric_limits<double>::epsilon();
  long differ = 0, limited = 0, edge_half = 0;
  for (int i = 0; i < 300000; ++i) {
    WheelParams p;
    p.J_rw = log_u(1e-4, 0.1);
    p.Omega_max = log_u(10, 2000);
    const double dt = log_u(1e-3, 10);
    Vec3 Omega, tau;
    for (int k = 0; k < 3; ++k) {
      Omega[k] = u(-1.0, 1.0) * p.Omega_max;
      tau[k] = (u(0, 1) < 0.5 ? -1 : 1) * log_u(1e-6, 10);
      const double room_h = p.J_rw * (p.Omega_max - std::fabs(Omega[k]));
      const int mode = i % 3;  // 1: |tau| at the shortcut's edge (|tau| dt = room_h / 2); 2: at `most`
      const double j = static_cast<double>((i / 3) % 9 - 4) * eps;
      if (mode == 1) tau[k] = std::copysign(0.5 * room_h / dt * (1 + j), tau[k]);
      if (mode == 2) tau[k] = std::copysign(room_h / dt * (1 + j), tau[k]);
      if (mode == 1) edge_half += std::fabs(tau[k]) * dt < 0.5 * room_h;
    }
    const Vec3 a = speed_limit_wheel_torque(p, tau, Omega, dt), b = plain(p, tau, Omega, dt);
    differ += std::memcmp(a.data(), b.data(), sizeof(double) * 3) != 0;
    limited += a != tau;
  }
  CHECK(differ == 0);
  CHECK(limited > 10000);     // the limiter acts in many draws (those at `most`, and wheels near their limit)
  CHECK(edge_half > 10000);   // and the shortcut's own test turns within the few ulps drawn at its edge
  CHECK(edge_half < 290000);
}
