// test_wheel_model.cpp — wheel friction, command quantisation and noise, misaligned axes (wheel_model.hpp) and the
// generalised gyrostat (gyrostat_general.hpp).
//
// 1. Spin-down of a free wheel (no motor torque), wheel alone (1 degree of freedom, RK4 in the test, h = 0.01 s),
//    against the closed form of the sharp model J dOmega/dt = -(c sign Omega + b Omega):
//      Omega(t) = (Omega0 + c/b) exp(-b t / J) - c/b,  t(Omega1) = (J/b) ln((Omega0 + c/b)/(Omega1 + c/b)),
//      stop t_s = (J/b) ln(1 + b Omega0 / c);  pure Coulomb: t(Omega1) = J (Omega0 - Omega1)/c, t_s = J Omega0 / c.
//    The smooth model reaches Omega1 = Omega_s later than the sharp one by delta, 0 <= delta <= 0.145414 J Omega_s/c
//    (integral of J (coth u - 1)/c over u > 1: 1 - ln(2 sinh 1) = 0.145414): the tolerance; for pure Coulomb delta
//    equals the bound (to exp(-2 Omega0/Omega_s)).
//    The same spin-down through the full generalised gyrostat with a body 1e9 times heavier (body held) agrees.
// 2. No chatter: after the stop, at the plant's step h = 0.1 s, the speed never changes sign and decays to 0 (bound
//    below); a smoothing width 1000 times too narrow (T_f = h / 10) is refused by check_friction_stiffness.
// 3. The friction law: exactly 0 at zero speed, odd, -> c + b Omega well above Omega_s, breakaway c + s with Stribeck.
// 4. Commands: quantised to the nearest quantum; noise with the configured sigma (sample moments over 40 000 draws,
//    bounds 4 standard errors), reproducible per (seed, name), no draw when off.
// 5. validate() names the key, the value and the range; misaligned_wheel_axes gives unit columns at the angle asked.
// 6. Generalised gyrostat: with A = I and no friction it equals gyrostat_rhs (to rounding, clamp patterns included);
//    torque-free, motors off, misaligned axes, no friction: D_i_b H_b and T conserved (closed form: both are
//    invariants); with friction T decays monotonically (dT/dt = -f.Omega) and D_i_b H_b is still conserved (friction
//    is internal); a clamped misaligned wheel holds its speed and the momentum balance holds.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "adcs/attitude.hpp"
#include "adcs/dynamics.hpp"
#include "adcs/error.hpp"
#include "adcs/gyrostat_general.hpp"
#include "adcs/integrator.hpp"
#include "adcs/units.hpp"
#include "adcs/wheel_model.hpp"
#include "body_util.hpp"

using namespace adcs;

namespace {
constexpr double J_rw = 0.01911;  // kg m^2, the assignment's rotor

/// One wheel alone: J dOmega/dt = -f(Omega), classic RK4 step h.
double rk4_wheel(const WheelImperfections& p, double Om, double h) {
  auto f = [&](double w) { return -wheel_friction_torque(p, Vec3(w, 0, 0))[0] / J_rw; };
  const double k1 = f(Om), k2 = f(Om + 0.5 * h * k1), k3 = f(Om + 0.5 * h * k2), k4 = f(Om + h * k3);
  return Om + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

/// The time at which the wheel first falls to Omega1 (linear interpolation inside the step).
double crossing_time(const WheelImperfections& p, double Om0, double Om1, double h) {
  double t = 0, Om = Om0;
  for (;;) {
    const double next = rk4_wheel(p, Om, h);
    if (next <= Om1) return t + h * (Om - Om1) / (Om - next);
    Om = next;
    t += h;
    REQUIRE(t < 1e5);
  }
}

struct WheelCase {
  BodyParams body;
  WheelImperfections w;
  HeldInputs u;
};
void rhs_general(double t, const double* x, double* xdot, void* user) {
  auto* c = static_cast<WheelCase*>(user);
  gyrostat_rhs_general(c->body, c->w, c->u, t, x, xdot);
}
using testutil::mission_inertia;
using testutil::initial_state;
Mat3 misaligned() {  // 0.5, 1 and 2 deg about mixed axes: larger than real, to make the effect visible
  Mat3 phi;
  phi << 0.0, 0.5, -0.3, 1.0, 0.0, 0.4, -2.0, 0.7, 0.0;
  return misaligned_wheel_axes(phi * units::deg);
}
}  // namespace

TEST_CASE("a free wheel spins down in the closed-form time (Coulomb and viscous)", "[wheel_model]") {
  WheelImperfections p;
  p.coulomb = 2e-3;
  p.viscous = 1e-5;
  p.smoothing_speed = 1.0;
  const double Om0 = 400, c = p.coulomb, b = p.viscous, ws = p.smoothing_speed;
  const double t_stop = J_rw / b * std::log(1 + b * Om0 / c);                  // closed form
  const double t_ws = J_rw / b * std::log((Om0 + c / b) / (ws + c / b));        // sharp model at Omega_s
  const double t_meas = crossing_time(p, Om0, ws, 0.01);
  const double bound = (1 - std::log(2 * std::sinh(1.0))) * J_rw * ws / c;  // the delay bound (header, item 1)
  INFO("closed form: stop " << t_stop << " s, at Omega_s " << t_ws << " s; measured at Omega_s " << t_meas
                            << " s (delay " << t_meas - t_ws << " s, bound " << bound << " s)");
  // Sharp-model closed form with these numbers: t_s = 1911 ln 3 = 2099.4 s.
  CHECK(t_stop == Approx(1911.0 * std::log(3.0)).epsilon(1e-12));
  // 1e-4 s: the linear interpolation of the crossing inside one 0.01-s step (RK4's own error is far smaller)
  CHECK(t_meas - t_ws >= -1e-4);
  CHECK(t_meas - t_ws <= bound + 1e-4);
  // The closed-form stop time is J Omega_s / c (= 9.6 s) after the Omega_s crossing, to first order in b Omega_s / c.
  CHECK(t_stop - t_ws == Approx(J_rw / b * std::log(1 + b * ws / c)).epsilon(1e-9));
  WARN("spin-down (c = 2 mN m, b = 1e-5 N m s/rad, 400 rad/s): closed-form stop " << t_stop << " s; Omega_s = 1 rad/s"
       << " reached at " << t_meas << " s vs closed form " << t_ws << " s (delay " << t_meas - t_ws << " s <= "
       << bound << " s)");
}

TEST_CASE("a free wheel spins down in the closed-form time (pure Coulomb)", "[wheel_model]") {
  WheelImperfections p;
  p.coulomb = 2e-3;
  p.smoothing_speed = 1.0;
  const double Om0 = 400;
  const double t_stop = J_rw * Om0 / p.coulomb;  // 3822 s
  const double t_ws = J_rw * (Om0 - p.smoothing_speed) / p.coulomb;
  const double t_meas = crossing_time(p, Om0, p.smoothing_speed, 0.01);
  const double bound = (1 - std::log(2 * std::sinh(1.0))) * J_rw * p.smoothing_speed / p.coulomb;
  INFO("stop " << t_stop << " s; at Omega_s: measured " << t_meas << " s, closed form " << t_ws << " s");
  CHECK(t_meas - t_ws == Approx(bound).margin(1e-4));  // pure Coulomb: the delay is the bound (interpolation 1e-4 s)
  WARN("spin-down pure Coulomb (c = 2 mN m, 400 rad/s): closed-form stop " << t_stop << " s; Omega_s reached at "
       << t_meas << " s vs " << t_ws << " s (delay " << t_meas - t_ws << " s <= " << bound << " s)");
}

TEST_CASE("the spin-down through the generalised gyrostat with the body held matches the wheel alone",
          "[wheel_model][dynamics]") {
  // A body 1e9 times the mission's: it barely moves, so each wheel spins down as if alone. The plant's RK4 at 0.1 s.
  WheelCase c{BodyParams(1e9 * Mat3::Identity(), J_rw), WheelImperfections{}, HeldInputs{}};
  c.w.coulomb = 2e-3;
  c.w.viscous = 1e-5;
  double x[10] = {1, 0, 0, 0, 0, 0, 0, 400, -200, 0};
  IntegratorSettings s;
  s.rk4_step = 0.1;
  auto integ = make_integrator(s, 10, rhs_general, &c);
  integ->reset(0, x);
  const double t = 1000;
  integ->advance(t, x);
  const double b = c.w.viscous, cc = c.w.coulomb;
  // Well above Omega_s the smooth model is the sharp one to 2 exp(-2 Omega/Omega_s) c: the closed form holds.
  const double expect0 = (400 + cc / b) * std::exp(-b * t / J_rw) - cc / b;
  const double expect1 = -((200 + cc / b) * std::exp(-b * t / J_rw) - cc / b);
  CHECK(x[7] == Approx(expect0).margin(1e-6));  // body coupling ~ J_rw/J_b = 2e-11 relative; RK4 error ~1e-12
  CHECK(x[8] == Approx(expect1).margin(1e-6));
  // a wheel at rest stays at rest: f(0) = 0; only the body's rate (~1e-9 rad/s, from the others' reaction) moves it
  CHECK(std::fabs(x[9]) < 1e-9);
}

TEST_CASE("no chatter at zero speed at the plant's step, and a too-narrow width chatters and is refused", "[wheel_model]") {
  WheelImperfections p;
  p.coulomb = 2e-3;
  p.viscous = 1e-5;
  p.smoothing_speed = 1.0;
  const double h = 0.1;
  REQUIRE_NOTHROW(check_friction_stiffness(p, J_rw, h));
  CHECK(friction_time_constant(p, J_rw) == Approx(J_rw / (2e-3 + 1e-5)).epsilon(1e-12));
  double Om = 5.0;  // just after the sharp model's stop: a few Omega_s
  double prev = Om;
  int sign_changes = 0;
  for (int k = 0; k < 20000; ++k) {  // 2000 s, ~210 time constants
    Om = rk4_wheel(p, Om, h);
    if (Om < 0) ++sign_changes;
    CHECK(Om <= prev);  // monotone
    prev = Om;
  }
  CHECK(sign_changes == 0);
  CHECK(std::fabs(Om) < 1e-12);  // 5 exp(-2000/9.5) underflows; 1e-12 rad/s is a bound with room

  WheelImperfections narrow = p;
  narrow.smoothing_speed = 1e-3;  // T_f = 9.5 ms < h: RK4 overshoots through zero
  CHECK_THROWS_AS(check_friction_stiffness(narrow, J_rw, h), ConfigError);
  try {
    check_friction_stiffness(narrow, J_rw, h);
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).find("wheels.imperfections.smoothing_speed") != std::string::npos);
  }
}

TEST_CASE("the friction law: zero at zero speed, odd, Coulomb + viscous well above the width, Stribeck breakaway",
          "[wheel_model]") {
  WheelImperfections p;
  p.coulomb = 2e-3;
  p.viscous = 1e-5;
  p.stribeck = 1e-3;
  p.stribeck_speed = 2.0;
  p.smoothing_speed = 0.1;
  CHECK(wheel_friction_torque(p, Vec3::Zero()) == Vec3::Zero());  // exactly
  const Vec3 Om(0.05, 30.0, -300.0);
  const Vec3 f = wheel_friction_torque(p, Om), g = wheel_friction_torque(p, -Om);
  for (int k = 0; k < 3; ++k) CHECK(f[k] == -g[k]);  // odd, exactly (tanh, exp(-r^2) and the product are)
  // 30 rad/s = 300 widths and 15 Stribeck speeds: exp(-225) and 2 exp(-600) vanish -> c + b Omega to rounding
  CHECK(f[1] == Approx(2e-3 + 1e-5 * 30).epsilon(1e-14));
  CHECK(f[2] == Approx(-(2e-3 + 1e-5 * 300)).epsilon(1e-14));
  // Near zero speed, past the width but before the Stribeck fall-off: the breakaway torque c + s
  const double w = 1.0;  // 10 widths (tanh = 1 - 4e-9), half a Stribeck speed (exp(-0.25) = 0.7788)
  CHECK(wheel_friction_torque(p, Vec3(w, 0, 0))[0] == Approx(2e-3 + 1e-3 * std::exp(-0.25) + 1e-5).epsilon(1e-8));
  CHECK(friction_time_constant(WheelImperfections{}, J_rw) == std::numeric_limits<double>::infinity());
}

TEST_CASE("torque commands are quantised to the nearest quantum, then noised", "[wheel_model]") {
  WheelImperfections p;
  p.command_quantum = 1e-3;
  RandomStream none(1, "wheel_torque_noise");
  const Vec3 q = wheel_command(p, Vec3(0.0123, -0.0127, 0.00049), none);
  CHECK(q[0] == Approx(0.012).margin(1e-15));
  CHECK(q[1] == Approx(-0.013).margin(1e-15));
  CHECK(q[2] == 0.0);
  // No noise: no draw (the stream is where a fresh one is)
  RandomStream fresh(1, "wheel_torque_noise");
  CHECK(none.next() == fresh.next());

  WheelImperfections n;
  n.torque_noise = 1e-4;
  RandomStream s(42, "wheel_torque_noise"), s2(42, "wheel_torque_noise");
  const int N = 40000;
  Vec3 sum = Vec3::Zero(), sq = Vec3::Zero();
  for (int i = 0; i < N; ++i) {
    const Vec3 e = wheel_command(n, Vec3(0.01, 0, -0.02), s) - Vec3(0.01, 0, -0.02);
    sum += e;
    sq += e.cwiseProduct(e);
  }
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / N, sd = std::sqrt(sq[k] / N);
    CHECK(std::fabs(mean) < 4 * 1e-4 / std::sqrt(N));                    // 4 standard errors of the mean
    CHECK(std::fabs(sd - 1e-4) < 4 * 1e-4 / std::sqrt(2.0 * N));        // 4 standard errors of the sigma
  }
  // Reproducible: the same (seed, name) gives the same bits
  RandomStream s3(42, "wheel_torque_noise");
  CHECK(wheel_command(n, Vec3(0.01, 0, -0.02), s2) == wheel_command(n, Vec3(0.01, 0, -0.02), s3));
}

TEST_CASE("bad wheel imperfections are refused with the key, the value and the range", "[wheel_model]") {
  auto message = [](const WheelImperfections& p) {
    try {
      p.validate();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  WheelImperfections ok = realistic_wheel_imperfections();
  CHECK(message(ok).empty());
  CHECK(ok.any());
  CHECK(ok.needs_general_rhs());
  CHECK(!WheelImperfections{}.any());
  CHECK(!WheelImperfections{}.needs_general_rhs());
  WheelImperfections p;
  p.coulomb = -1e-3;
  CHECK(message(p).find("wheels.imperfections.coulomb = -0.001") != std::string::npos);
  CHECK(message(p).find(">= 0") != std::string::npos);
  p = WheelImperfections{};
  p.stribeck = 1e-3;
  CHECK(message(p).find("stribeck_speed") != std::string::npos);
  p = WheelImperfections{};
  p.smoothing_speed = 0;
  CHECK(message(p).find("smoothing_speed") != std::string::npos);
  p = WheelImperfections{};
  p.axes(0, 0) = 1.1;
  CHECK(message(p).find("axes[0]") != std::string::npos);
  p = WheelImperfections{};
  p.axes = misaligned_wheel_axes(Mat3(Vec3(0, 0, 20 * units::deg).asDiagonal()));  // Z wheel about Z: no effect
  CHECK(message(p).empty());
  Mat3 phi = Mat3::Zero();
  phi(1, 0) = 20 * units::deg;  // Y wheel tilted 20 deg about X
  p.axes = misaligned_wheel_axes(phi);
  CHECK(message(p).find("axes[1]") != std::string::npos);
  CHECK(message(p).find("10 deg") != std::string::npos);
}

TEST_CASE("misaligned axes are unit vectors at the angle asked", "[wheel_model]") {
  const Mat3 A = misaligned();
  const double expect_deg[3] = {std::hypot(0.5, 0.3), std::hypot(1.0, 0.4), std::hypot(2.0, 0.7)};
  for (int k = 0; k < 3; ++k) {
    CHECK(A.col(k).norm() == Approx(1).margin(1e-15));
    // the component of phi_k along e_k does nothing; the tilt is the norm of the rest
    CHECK(units::rad_to_deg(std::acos(A(k, k))) == Approx(expect_deg[k]).margin(1e-9));
  }
}

TEST_CASE("with A = I and no friction the general right-hand side equals gyrostat_rhs", "[wheel_model][dynamics]") {
  WheelCase c{BodyParams(mission_inertia(), J_rw), WheelImperfections{}, HeldInputs{}};
  c.u.tau_rw_b = Vec3(0.05, -0.02, 0.07);
  c.u.m_mtq_b = Vec3(10, -20, 5);
  c.u.b_i = Vec3(2e-5, -1e-5, 3e-5);
  c.u.b_i_rate = Vec3(1e-9, 2e-9, -1e-9);
  double x[10];
  initial_state(x);
  for (int mask = 0; mask < 8; ++mask) {
    c.u.clamp_mask = mask;
    double a[10], b[10];
    gyrostat_rhs(c.body, c.u, 3.0, x, a);
    gyrostat_rhs_general(c.body, c.w, c.u, 3.0, x, b);
    INFO("clamp mask " << mask);
    // The same equations; only the 3x3 inverse is recomputed: a few ulp of |dw/dt| ~ 1e-4 rad/s^2, |dOmega/dt| ~ 4
    for (int i = 0; i < 4; ++i) CHECK(a[i] == b[i]);  // the kinematics are the same code
    for (int i = 4; i < 7; ++i) CHECK(a[i] == Approx(b[i]).margin(1e-18));
    for (int i = 7; i < 10; ++i) CHECK(a[i] == Approx(b[i]).margin(1e-14));
    const Vec3 ta = applied_wheel_torque(c.body, c.u, 3.0, x), tb = applied_wheel_torque_general(c.body, c.w, c.u, 3.0, x);
    for (int k = 0; k < 3; ++k) CHECK(ta[k] == Approx(tb[k]).margin(1e-17));
  }
  CHECK(inertial_momentum_general(c.body, Mat3::Identity(), x) == inertial_momentum(c.body, x));
  CHECK(kinetic_energy_general(c.body, Mat3::Identity(), x) == kinetic_energy(c.body, x));
}

TEST_CASE("torque-free with misaligned axes, motors off: inertial momentum and energy are conserved",
          "[wheel_model][dynamics]") {
  WheelCase c{BodyParams(mission_inertia(), J_rw), WheelImperfections{}, HeldInputs{}};
  c.w.axes = misaligned();
  REQUIRE_NOTHROW(check_general_inertia(c.body, c.w.axes));
  double x[10];
  initial_state(x);
  const Vec3 H0 = inertial_momentum_general(c.body, c.w.axes, x);
  const double T0 = kinetic_energy_general(c.body, c.w.axes, x);
  IntegratorSettings s;
  s.rk4_step = 0.05;
  auto integ = make_integrator(s, 10, rhs_general, &c);
  integ->reset(0, x);
  double worstH = 0, worstT = 0;
  for (int k = 1; k <= 20; ++k) {
    integ->advance(100.0 * k, x);
    worstH = std::max(worstH, (inertial_momentum_general(c.body, c.w.axes, x) - H0).norm() / H0.norm());
    worstT = std::max(worstT, std::fabs(kinetic_energy_general(c.body, c.w.axes, x) - T0) / T0);
  }
  INFO("relative drift over 2000 s: H " << worstH << ", T " << worstT);
  // Exact invariants; RK4 at 0.05 s on rates ~0.03 rad/s errs ~ (h w)^4 per unit time: 1e-10 leaves room
  CHECK(worstH <= 1e-10);
  CHECK(worstT <= 1e-10);
  // and the misalignment matters: the nominal-axes momentum is not conserved along the same trajectory
  CHECK((inertial_momentum(c.body, x) - H0).norm() / H0.norm() > 1e-4);
}

TEST_CASE("with friction the energy decays and the inertial momentum is still conserved", "[wheel_model][dynamics]") {
  WheelCase c{BodyParams(mission_inertia(), J_rw), WheelImperfections{}, HeldInputs{}};
  c.w.axes = misaligned();
  c.w.coulomb = 2e-3;
  c.w.viscous = 1e-5;
  c.w.stribeck = 5e-4;
  c.w.stribeck_speed = 2.0;
  double x[10];
  initial_state(x);
  const Vec3 H0 = inertial_momentum_general(c.body, c.w.axes, x);
  double T_prev = kinetic_energy_general(c.body, c.w.axes, x);
  const double T0 = T_prev;
  IntegratorSettings s;
  s.rk4_step = 0.05;
  auto integ = make_integrator(s, 10, rhs_general, &c);
  integ->reset(0, x);
  double worstH = 0;
  bool monotone = true;
  for (int k = 1; k <= 300; ++k) {  // 3000 s: the wheels lose a large part of their speed
    integ->advance(10.0 * k, x);
    worstH = std::max(worstH, (inertial_momentum_general(c.body, c.w.axes, x) - H0).norm() / H0.norm());
    const double T = kinetic_energy_general(c.body, c.w.axes, x);
    // dT/dt = -f.Omega <= 0: strictly over 10 s while the wheels spin; 1e-12 T0 is RK4's rounding room
    if (T > T_prev + 1e-12 * T0) monotone = false;
    T_prev = T;
  }
  INFO("T: " << T0 << " J -> " << T_prev << " J; momentum drift " << worstH);
  CHECK(monotone);
  CHECK(T_prev < 0.5 * T0);
  CHECK(worstH <= 1e-10);  // friction is internal: the invariant holds to the integrator's error
}

TEST_CASE("a clamped misaligned wheel holds its speed and the momentum balance holds", "[wheel_model][dynamics]") {
  WheelCase c{BodyParams(mission_inertia(), J_rw), WheelImperfections{}, HeldInputs{}};
  c.w.axes = misaligned();
  c.w.coulomb = 2e-3;
  c.w.viscous = 1e-5;
  c.u.tau_rw_b = Vec3(0.05, -0.02, 0.07);
  c.u.m_mtq_b = Vec3(10, -20, 5);
  c.u.b_i = Vec3(2e-5, -1e-5, 3e-5);
  c.u.clamp_mask = 0b010;  // wheel Y held
  double x[10];
  initial_state(x);
  double xd[10];
  gyrostat_rhs_general(c.body, c.w, c.u, 0.0, x, xd);
  CHECK(xd[8] == 0.0);
  const Quat q(x[0], x[1], x[2], x[3]);
  const Vec3 w(x[4], x[5], x[6]), Om(x[7], x[8], x[9]), wd(xd[4], xd[5], xd[6]), Omd(xd[7], xd[8], xd[9]);
  const Vec3 b_b = q.normalized().conjugate() * c.u.b_i;
  const Vec3 H = c.body.J_b * w + J_rw * (c.w.axes * Om);
  const Vec3 Hdot = c.body.J_b * wd + J_rw * (c.w.axes * Omd);
  const Vec3 expected = c.u.m_mtq_b.cross(b_b) - w.cross(H);
  for (int k = 0; k < 3; ++k) CHECK(Hdot[k] == Approx(expected[k]).margin(1e-15));  // |terms| ~ 1e-2: rounding
  // each free rotor's axial equation J_rw (dOmega_k/dt + a_k.dw/dt) = tau_k - f_k; the clamped one is held by tau_y
  const Vec3 f = wheel_friction_torque(c.w, Om);
  const Vec3 tau = applied_wheel_torque_general(c.body, c.w, c.u, 0.0, x);
  for (int k = 0; k < 3; ++k)
    CHECK(J_rw * (Omd[k] + c.w.axes.col(k).dot(wd)) == Approx(tau[k] - f[k]).margin(1e-16));
  CHECK(tau[0] == c.u.tau_rw_b[0]);
  CHECK(tau[2] == c.u.tau_rw_b[2]);
}
