// test_dynamics.cpp — the gyrostat equations (dynamics.hpp).
//
// 1. Torque-free body with spinning wheels, motors off: the inertial angular momentum D_i_b H_b and the kinetic
//    energy are invariants of the exact equations [Markley & Crassidis 2014, Sec. 3.3.5]; CVODE at rtol 1e-13
//    keeps both to <= 1e-10 relative over 10 orbits (60 000 s).
// 2. The same case with RK4 (0.05 s) and CVODE agree (the two are independent methods).
// 3. A pure spin about a principal axis of a diagonal inertia stays a pure spin (closed form: w constant,
//    q(t) = rotation about the axis by |w| t).
// 4. A wheel torque produces the opposite body torque: at w = 0, dH_b/dt = 0 and J' dw/dt = -tau_rw.
// 5. A clamped wheel keeps its speed (dOmega/dt = 0) and the momentum balance still holds.
// 6. The attitude part of the right-hand side is the quaternion kinematics, checked by finite differences.
// 7. The scalar fast path of gyrostat_rhs (runs without disturbance torques) gives the same bits as the Eigen
//    statement of the same equations (gyrostat_rhs_eigen, what the regression references were made with) over
//    200 000 random states, inputs and inertias, every clamp pattern, non-unit quaternions included: no tolerance.
//    The same with every disturbance torque on (100 000 states): the plants' path for the environment's runs.
// 8. The held disturbance sum (HeldInputs::dist0, the run loop's evaluation at the period's start): the scalar and
//    general right-hand sides give the same bits with it at (t0, x), take it there (a poisoned sum shows), and
//    nowhere else (t0 + 0.05 s, a quaternion one ulp away): 20 000 random cases each.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <atomic>
#include <random>
#include <thread>
#include <vector>

#include "adcs/attitude.hpp"
#include "adcs/dynamics.hpp"
#include "adcs/gyrostat_general.hpp"
#include "adcs/wheel_model.hpp"
#include "adcs/integrator.hpp"
#include "body_util.hpp"

using namespace adcs;

namespace {
struct SpinCase {
  BodyParams body;
  HeldInputs u;
};
void rhs(double t, const double* x, double* xdot, void* user) {
  auto* c = static_cast<SpinCase*>(user);
  gyrostat_rhs(c->body, c->u, t, x, xdot);
}
using testutil::mission_inertia;
using testutil::initial_state;
}  // namespace

TEST_CASE("torque-free gyrostat conserves inertial momentum and energy over 10 orbits", "[dynamics]") {
  SpinCase c{BodyParams(mission_inertia(), 0.01911), HeldInputs{}};
  double x[10];
  initial_state(x);
  const Vec3 H0 = inertial_momentum(c.body, x);
  const double T0 = kinetic_energy(c.body, x);
  IntegratorSettings s;
  s.method = IntegratorMethod::cvode_adams;
  s.rtol = 1e-13;
  s.atol = 1e-15;
  s.max_steps = 10000000;
  auto integ = make_integrator(s, 10, rhs, &c);
  integ->reset(0, x);
  double worstH = 0, worstT = 0;
  for (int k = 1; k <= 100; ++k) {  // 10 orbits of ~6000 s, checked every 600 s
    integ->advance(600.0 * k, x);
    worstH = std::max(worstH, (inertial_momentum(c.body, x) - H0).norm() / H0.norm());
    worstT = std::max(worstT, std::fabs(kinetic_energy(c.body, x) - T0) / T0);
  }
  INFO("relative drift: H " << worstH << ", T " << worstT);
  CHECK(worstH <= 1e-10);  // the requirement; conservation is exact in the equations, so only the solver errs
  CHECK(worstT <= 1e-10);
}

TEST_CASE("CVODE and RK4 agree on the torque-free gyrostat", "[dynamics][integrator]") {
  SpinCase c{BodyParams(mission_inertia(), 0.01911), HeldInputs{}};
  double xa[10], xb[10];
  initial_state(xa);
  initial_state(xb);
  IntegratorSettings sa;
  sa.rtol = 1e-13;
  sa.atol = 1e-15;
  sa.max_steps = 1000000;
  IntegratorSettings sb;
  sb.method = IntegratorMethod::rk4;
  sb.rk4_step = 0.05;
  auto a = make_integrator(sa, 10, rhs, &c);
  auto b = make_integrator(sb, 10, rhs, &c);
  a->reset(0, xa);
  b->reset(0, xb);
  a->advance(2000, xa);
  b->advance(2000, xb);
  // RK4 at 0.05 s on rates of ~0.03 rad/s has a global error ~ (h w)^4 w t ~ 1e-12: agree to 1e-9.
  for (int i = 0; i < 7; ++i) CHECK(xa[i] == Approx(xb[i]).margin(1e-9));
  for (int i = 7; i < 10; ++i) CHECK(xa[i] == Approx(xb[i]).margin(1e-9));
}

TEST_CASE("a pure spin about a principal axis stays a pure spin", "[dynamics]") {
  Mat3 J = Vec3(310, 360, 530.7).asDiagonal();
  SpinCase c{BodyParams(J, 0.01911), HeldInputs{}};
  const double wz = 0.024;
  double x[10] = {1, 0, 0, 0, 0, 0, wz, 0, 0, 100.0};  // a wheel spinning along the same axis
  IntegratorSettings s;
  s.rtol = 1e-12;
  s.atol = 1e-14;
  auto integ = make_integrator(s, 10, rhs, &c);
  integ->reset(0, x);
  const double t = 1000;
  integ->advance(t, x);
  CHECK(std::fabs(x[4]) < 1e-14);  // no transverse rate appears: exactly zero in the equations
  CHECK(std::fabs(x[5]) < 1e-14);
  CHECK(x[6] == Approx(wz).margin(1e-14));
  // q(t) = (cos(w t / 2), 0, 0, sin(w t / 2)); tolerance: rtol 1e-12 over 24 rad of rotation
  CHECK(x[0] == Approx(std::cos(wz * t / 2)).margin(1e-9));
  CHECK(x[3] == Approx(std::sin(wz * t / 2)).margin(1e-9));
  CHECK(std::fabs(x[1]) < 1e-12);
  CHECK(std::fabs(x[2]) < 1e-12);
}

TEST_CASE("a wheel torque produces the opposite body torque", "[dynamics]") {
  Mat3 J = Vec3(310, 360, 530.7).asDiagonal();
  const double Jrw = 0.01911;
  SpinCase c{BodyParams(J, Jrw), HeldInputs{}};
  c.u.tau_rw_b = Vec3(0.05, -0.02, 0.01);
  const double x[10] = {1, 0, 0, 0, 0, 0, 0, 10, 20, 30};
  double xd[10];
  gyrostat_rhs(c.body, c.u, 0.0, x, xd);
  for (int k = 0; k < 3; ++k) {
    // (J_kk - J_rw) dw_k/dt = -tau_k at w = 0 (diagonal J): exact up to rounding
    CHECK(xd[4 + k] == Approx(-c.u.tau_rw_b[k] / (J(k, k) - Jrw)).epsilon(1e-14));
    // total momentum unchanged: J dw/dt + J_rw dOmega/dt = 0
    CHECK(J(k, k) * xd[4 + k] + Jrw * xd[7 + k] == Approx(0).margin(1e-16));
  }
}

TEST_CASE("a clamped wheel holds its speed and the momentum balance holds", "[dynamics]") {
  SpinCase c{BodyParams(mission_inertia(), 0.01911), HeldInputs{}};
  c.u.tau_rw_b = Vec3(0.05, -0.02, 0.07);
  c.u.m_mtq_b = Vec3(10, -20, 5);
  c.u.b_i = Vec3(2e-5, -1e-5, 3e-5);
  c.u.clamp_mask = 0b100;  // wheel Z held
  double x[10];
  initial_state(x);
  double xd[10];
  gyrostat_rhs(c.body, c.u, 0.0, x, xd);
  CHECK(xd[9] == 0.0);
  // dH_b/dt = tau_mtq - w x H regardless of the clamp (the clamp torque is internal)
  const Quat q(x[0], x[1], x[2], x[3]);
  const Vec3 w(x[4], x[5], x[6]), Om(x[7], x[8], x[9]);
  const Vec3 b_b = q.normalized().conjugate() * c.u.b_i;
  const Vec3 H = c.body.J_b * w + c.body.J_rw * Om;
  const Vec3 Hdot = c.body.J_b * Vec3(xd[4], xd[5], xd[6]) + c.body.J_rw * Vec3(xd[7], xd[8], xd[9]);
  const Vec3 expected = c.u.m_mtq_b.cross(b_b) - w.cross(H);
  for (int k = 0; k < 3; ++k) CHECK(Hdot[k] == Approx(expected[k]).margin(1e-15));
  // the applied motor torque of the clamped wheel is what holds it: J_rw dw_z/dt
  const Vec3 tau = applied_wheel_torque(c.body, c.u, 0.0, x);
  CHECK(tau[2] == Approx(c.body.J_rw * xd[6]).margin(1e-18));
  CHECK(tau[0] == c.u.tau_rw_b[0]);
}

TEST_CASE("the attitude part of the right-hand side is the quaternion kinematics", "[dynamics]") {
  SpinCase c{BodyParams(mission_inertia(), 0.01911), HeldInputs{}};
  double x[10];
  initial_state(x);
  double xd[10];
  gyrostat_rhs(c.body, c.u, 0.0, x, xd);
  // finite difference of the exact rotation q(t) = q0 (x) exp(w t / 2) for constant w, central, h = 1e-3 s
  const Quat q0(x[0], x[1], x[2], x[3]);
  const Vec3 w(x[4], x[5], x[6]);
  auto at = [&](double t) {
    const double a = w.norm() * t;
    const Quat dq(Eigen::AngleAxisd(a, w.normalized()));
    return quat_to_wxyz(q0 * dq);
  };
  const double h = 1e-3;
  const Vec4 fd = (at(h) - at(-h)) / (2 * h);
  for (int k = 0; k < 4; ++k) CHECK(xd[k] == Approx(fd[k]).margin(1e-10));  // O(h^2 |w|^3) ~ 1e-11
}

namespace {
/// A random inertia (positive definite, 300-~500 kg m^2) as the right-hand-side tests draw them.
Mat3 random_inertia(std::mt19937_64& rng, std::normal_distribution<double>& n01) {
  Mat3 A;
  for (int i = 0; i < 9; ++i) A.data()[i] = n01(rng);
  return A * A.transpose() * 50.0 + 300.0 * Mat3::Identity();
}

/// Random held inputs (every field a period reads; with `dist` the disturbances' environment too) and state:
/// wheel speeds of hundreds of rad/s, t0 up to ~1e4 s, clamp pattern i % 8.
void random_inputs(std::mt19937_64& rng, std::normal_distribution<double>& n01, int i, const DisturbanceTerms* dist,
                   const Mat3& J, HeldInputs& u, double x[10]) {
  const auto v3 = [&](double scale) -> Vec3 { return Vec3(n01(rng), n01(rng), n01(rng)) * scale; };
  u.tau_rw_b = v3(0.05);
  u.m_mtq_b = v3(20.0);
  u.b_i = v3(3e-5);
  u.b_i_rate = v3(5e-8);
  u.t0 = 1e4 * std::fabs(n01(rng));
  u.clamp_mask = i % 8;
  if (dist) {
    u.dist = dist;
    u.J_b = &J;
    u.dist_env.r_i = v3(1.0).normalized() * 7.0e6;
    u.dist_env.r_i_rate = v3(4.3e3);
    u.dist_env.v_rel_i = v3(4.3e3);
    u.dist_env.density = 1e-11;
    u.dist_env.s_i = v3(1.0).normalized();
    u.dist_env.pressure = 4.56e-6;
  }
  for (int k = 0; k < 10; ++k) x[k] = n01(rng);
  for (int k = 7; k < 10; ++k) x[k] *= 500.0;
}

/// Every disturbance torque on: a residual dipole, a box of faces and, with `tilted`, a face off the body axes
/// (its cosine a dot product; the box's an axis' component).
DisturbanceParams every_disturbance(bool tilted) {
  DisturbanceParams dist;
  dist.gravity_gradient = dist.residual_dipole = dist.srp = dist.aero.enabled = true;
  dist.rmd.m_b = Vec3(0.02, -0.01, 0.03);
  dist.faces = box_faces(Vec3(0.6, 0.8, 1.0), Vec3(0.02, -0.01, 0.05), 0.6, 0.3, 0.1);
  if (tilted) {
    Face f = dist.faces[2];
    f.normal_b = Vec3(0.6, -0.48, 0.64);
    f.cp_b = Vec3(0.3, 0.2, -0.4);
    dist.faces.push_back(f);
  }
  return dist;
}

/// gyrostat_rhs against gyrostat_rhs_eigen over `bodies` random inertias of 1000 random states and inputs each,
/// every clamp pattern (with `dist`, every disturbance torque's environment random too): the states whose
/// right-hand sides differ in at least one bit, of `states`. gyrostat_rhs is taken twice, the second time with
/// the wheels' accelerations held as Plant::hold divides them (wheel_accel_valid); both must give the bits.
long rhs_differing(std::uint64_t seed, int bodies, const DisturbanceTerms* dist, long& states) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  long differing = 0;
  states = 0;
  for (int body = 0; body < bodies; ++body) {
    const Mat3 J = random_inertia(rng, n01);
    const BodyParams p(J, 0.01 + 0.01 * std::fabs(n01(rng)));
    for (int i = 0; i < 1000; ++i) {
      HeldInputs u;
      double x[10];
      random_inputs(rng, n01, i, dist, J, u, x);
      const double t = u.t0 + 0.1 * std::fabs(n01(rng));
      double fast[10], held[10], ref[10];
      gyrostat_rhs(p, u, t, x, fast);
      HeldInputs uh = u;
      for (int k = 0; k < 3; ++k) uh.wheel_accel[k] = u.tau_rw_b[k] / p.J_rw;
      uh.wheel_accel_valid = true;
      gyrostat_rhs(p, uh, t, x, held);
      gyrostat_rhs_eigen(p, u, t, x, ref);
      ++states;
      if (std::memcmp(fast, ref, sizeof fast) != 0 || std::memcmp(held, ref, sizeof held) != 0) ++differing;
    }
  }
  return differing;
}
/// The memo's tests' random body and held inputs from `seed`, the wheels' torques zero (the field's torque and
/// the rates' terms alone set the body's acceleration), and the generator they go on drawing from.
struct MemoInputs {
  explicit MemoInputs(std::uint64_t seed) : rng(seed), J(random_inertia(rng, n01)), p(J, 0.02) {
    random_inputs(rng, n01, 0, nullptr, J, u, x);
    u.tau_rw_b.setZero();
  }
  std::mt19937_64 rng;
  std::normal_distribution<double> n01{0.0, 1.0};
  Mat3 J;
  BodyParams p;
  HeldInputs u;
  double x[10];
};
}  // namespace

TEST_CASE("the scalar right-hand side gives the bits of its Eigen statement", "[dynamics]") {
  long states = 0;
  const long differing = rhs_differing(42, 200, nullptr, states);
  INFO(differing << " of " << states << " states differ in at least one bit");
  CHECK(differing == 0);
}

TEST_CASE("the right-hand side's memo of the normalised quaternion gives the bits of the computation", "[dynamics]") {
  // A sequence of states on one thread (the memo is one entry per thread), as RK4's stages and periods take
  // them: the same quaternion bits again (a hit, with other rates, wheel speeds and instants), a quaternion one
  // ulp away in one component, or a zero of either sign (misses). Each frame (disturbance_frame: the
  // normalised conjugate c and b_b, which the right-hand side uses) must have the bits of Eigen's q.normalized().conjugate() and its rotation of b_i(t),
  // and each right-hand side the bits of the Eigen statement, which keeps no memo. The rates and wheel speeds
  // are zero half the time, so that the field's torque alone sets the body's acceleration and every bit of b_b
  // shows in it. A memo that ignored its key, or compared fewer than all four components, fails here.
  MemoInputs in(44);
  std::mt19937_64& rng = in.rng;
  std::normal_distribution<double>& n01 = in.n01;
  const BodyParams& p = in.p;
  const HeldInputs& u = in.u;
  double* x = in.x;
  long differing = 0, calls = 0;
  const auto check = [&](const double* y, double t) {
    double c[4], b_b[3], fast[10], ref[10];
    disturbance_frame(u, t, y, c, b_b);
    const Quat qc = Quat(y[0], y[1], y[2], y[3]).normalized().conjugate();
    const Vec3 b_ref = qc * u.b_i_at(t);
    const double c_ref[4] = {qc.w(), qc.x(), qc.y(), qc.z()};
    gyrostat_rhs(p, u, t, y, fast);
    gyrostat_rhs_eigen(p, u, t, y, ref);
    ++calls;
    if (std::memcmp(c, c_ref, sizeof c) != 0 || std::memcmp(b_b, b_ref.data(), sizeof b_b) != 0 ||
        std::memcmp(fast, ref, sizeof fast) != 0)
      ++differing;
  };
  for (int i = 0; i < 2000; ++i) {
    const double t = u.t0 + 0.1 * std::fabs(n01(rng));
    double y[10];
    std::memcpy(y, x, sizeof y);
    if (i % 2) for (int k = 4; k < 10; ++k) y[k] = 0.0;
    check(y, t);
    for (int k = 4; k < 10; ++k) y[k] = i % 2 ? 0.0 : n01(rng);  // the same quaternion: the memo's hit
    check(y, t + 0.05);
    const int j = (i / 2) % 4;
    y[j] = std::nextafter(y[j], (i / 8) % 2 ? 2.0 : -2.0);  // one ulp in one component: a miss
    check(y, t);
    if (i % 50 == 0) {  // a zero of either sign: the conjugate's zero has the other sign
      y[j] = 0.0;
      check(y, t);
      y[j] = -0.0;
      check(y, t);
    }
    for (int k = 0; k < 4; ++k) x[k] = n01(rng);  // the next state's quaternion
  }
  INFO(differing << " of " << calls << " frames or right-hand sides differ in at least one bit");
  CHECK(differing == 0);
  CHECK(calls > 6000);
}

TEST_CASE("the right-hand side's memo is each thread's own: threads sharing one HeldInputs get their bits", "[dynamics]") {
  // Two threads take right-hand sides of their own states, each quaternion twice in a row (a hit on a
  // per-thread memo), through one shared const HeldInputs and BodyParams, as a caller may; a memo kept in the
  // shared inputs would hand one thread the other's quaternion, and its results would differ from Eigen's.
  const MemoInputs in(45);
  const BodyParams& p = in.p;
  const HeldInputs& shared = in.u;
  long differing[2] = {0, 0};
  std::atomic<int> ready{0};
  const auto work = [&](int id) {
    std::mt19937_64 r(100 + id);
    std::normal_distribution<double> g(0.0, 1.0);
    ++ready;
    while (ready.load() < 2) {
    }  // both at once
    for (int i = 0; i < 200000; ++i) {
      double y[10] = {g(r), g(r), g(r), g(r), 0, 0, 0, 0, 0, 0};
      for (int pass = 0; pass < 2; ++pass) {
        double fast[10], ref[10];
        gyrostat_rhs(p, shared, shared.t0, y, fast);
        gyrostat_rhs_eigen(p, shared, shared.t0, y, ref);
        if (std::memcmp(fast, ref, sizeof fast) != 0) ++differing[id];
      }
    }
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  INFO(differing[0] << " and " << differing[1] << " of 400 000 right-hand sides each differ in at least one bit");
  CHECK(differing[0] + differing[1] == 0);
}

TEST_CASE("the scalar right-hand side with disturbance torques gives the bits of its Eigen statement", "[dynamics]") {
  const DisturbanceParams dist = every_disturbance(true);
  const DisturbanceTerms terms(dist);
  long states = 0;
  const long differing = rhs_differing(43, 100, &terms, states);
  INFO(differing << " of " << states << " states differ in at least one bit");
  CHECK(differing == 0);
}

TEST_CASE("the scalar general right-hand side gives the bits of its Eigen statement", "[dynamics][wheel_model]") {
  // gyrostat_rhs_general (with the cached inverses, as the plant calls it) against gyrostat_rhs_general_eigen:
  // 200 bodies of random inertia, rotor inertia, misaligned axes (up to ~3 deg) and friction (Coulomb, viscous,
  // Stribeck), 500 random states and inputs each, every clamp pattern; every other body with every disturbance
  // torque on (a box and a tilted face). memcmp: the sign of a zero and every last bit.
  const DisturbanceParams dist = every_disturbance(true);
  const DisturbanceTerms terms(dist);
  std::mt19937_64 rng(45);
  std::normal_distribution<double> n01(0.0, 1.0);
  long states = 0, differing = 0;
  for (int body = 0; body < 200; ++body) {
    const Mat3 J = random_inertia(rng, n01);
    const BodyParams p(J, 0.01 + 0.01 * std::fabs(n01(rng)));
    WheelImperfections wi;
    Mat3 phi;
    for (int i = 0; i < 9; ++i) phi.data()[i] = 0.02 * n01(rng);
    wi.axes = misaligned_wheel_axes(phi);
    wi.coulomb = 1e-3 * std::fabs(n01(rng));
    wi.viscous = 1e-5 * std::fabs(n01(rng));
    wi.stribeck = body % 3 ? 5e-4 * std::fabs(n01(rng)) : 0.0;
    wi.stribeck_speed = 5.0 + std::fabs(n01(rng));
    wi.smoothing_speed = 0.5 + std::fabs(n01(rng));
    Mat3 M_inv[8];
    for (int mask = 0; mask < 8; ++mask) M_inv[mask] = general_system_inverse(p, wi.axes, mask);
    for (int i = 0; i < 500; ++i) {
      HeldInputs u;
      double x[10];
      random_inputs(rng, n01, i, body % 2 ? &terms : nullptr, J, u, x);
      if (i % 7 == 0) x[7 + i % 3] = 0.0;  // a wheel at rest: the friction's smooth zero
      const double t = u.t0 + 0.1 * std::fabs(n01(rng));
      double fast[10], ref[10];
      gyrostat_rhs_general(p, wi, u, t, x, fast, M_inv);
      gyrostat_rhs_general_eigen(p, wi, u, t, x, ref, M_inv);
      ++states;
      if (std::memcmp(fast, ref, sizeof fast) != 0) ++differing;
    }
  }
  INFO(differing << " of " << states << " states differ in at least one bit");
  CHECK(differing == 0);
}

TEST_CASE("the right-hand side takes the held disturbance sum at t0 and its state alone, with the same bits", "[dynamics]") {
  // The run loop evaluates the disturbance torques at the period's start from the state (disturbance_frame, the
  // right-hand side's own inputs) and hands their sum over (HeldInputs::dist0); RK4's first stage, at t0 and that
  // state, takes it instead of evaluating them again. Over 20 000 random bodies, states, inputs and environments
  // (every torque on), scalar and general right-hand sides: at (t0, x) the held sum gives the bits of the
  // evaluation; a poisoned sum (1 N m) shows it is taken there, and not at t0 + 0.05 s, nor for a quaternion one
  // ulp away.
  const DisturbanceParams dist = every_disturbance(false);
  const DisturbanceTerms terms(dist);
  std::mt19937_64 rng(44);
  std::normal_distribution<double> n01(0.0, 1.0);
  const WheelImperfections wi;  // the general right-hand side with ideal wheels
  long states = 0, same_at_t0 = 0, poison_taken = 0, poison_elsewhere = 0;
  for (int i = 0; i < 20000; ++i) {
    const Mat3 J = random_inertia(rng, n01);
    const BodyParams p(J, 0.01 + 0.01 * std::fabs(n01(rng)));
    HeldInputs u;
    double x[10];
    random_inputs(rng, n01, i, &terms, J, u, x);
    HeldInputs held = u;
    double c[4], b_b[3];
    disturbance_frame(held, u.t0, x, c, b_b);
    disturbance_torque_sum(terms, J, c, b_b, u.dist_env, 0.0, held.dist0);
    std::memcpy(held.dist0_q, x, sizeof held.dist0_q);
    held.dist0_valid = true;
    HeldInputs poisoned = held;
    poisoned.dist0[0] = poisoned.dist0[1] = poisoned.dist0[2] = 1.0;
    double x_ulp[10];
    std::memcpy(x_ulp, x, sizeof x);
    x_ulp[1] = std::nextafter(x[1], 10.0);
    for (int general = 0; general < 2; ++general) {
      const auto rhs = [&](const HeldInputs& in, double t, const double* s, double* out) {
        if (general) {
          gyrostat_rhs_general(p, wi, in, t, s, out);
        } else {
          gyrostat_rhs(p, in, t, s, out);
        }
      };
      double a[10], b[10];
      ++states;
      rhs(u, u.t0, x, a);
      rhs(held, u.t0, x, b);
      same_at_t0 += std::memcmp(a, b, sizeof a) == 0;
      rhs(poisoned, u.t0, x, b);
      poison_taken += std::memcmp(a, b, sizeof a) != 0;
      const double t1 = u.t0 + 0.05;
      rhs(u, t1, x, a);
      rhs(poisoned, t1, x, b);
      poison_elsewhere += std::memcmp(a, b, sizeof a) != 0;
      rhs(u, u.t0, x_ulp, a);
      rhs(poisoned, u.t0, x_ulp, b);
      poison_elsewhere += std::memcmp(a, b, sizeof a) != 0;
    }
  }
  INFO(states << " states: the same at t0 " << same_at_t0 << ", poison taken " << poison_taken << ", elsewhere "
              << poison_elsewhere);
  CHECK(same_at_t0 == states);
  CHECK(poison_taken == states);
  CHECK(poison_elsewhere == 0);
}
