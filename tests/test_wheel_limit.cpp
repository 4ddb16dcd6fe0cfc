// test_wheel_limit.cpp — the plant's wheel-limit prediction (WheelLimitBound, plant.hpp): the cheap form
// (ruled_out: 1-norms, no square root or division) may answer only where the bound the plant decides by
// (reachable) says the same, so that the plant's path, and with it every run's bits, is what it was with the
// bound alone. Checked over random bodies, states and held inputs at scales from a settled satellite to a fast
// tumble, with the wheels anywhere from rest to past their limit, and at the edge: wheels placed so that their
// room is the bound itself times 1 -+ a few ulps.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "adcs/plant.hpp"

using namespace adcs;

namespace {
struct Draw {
  std::mt19937_64 rng{20261222};
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  double log_u(double lo, double hi) { return std::exp(u(std::log(lo), std::log(hi))); }
  Vec3 v3(double scale) {
    std::normal_distribution<double> n(0.0, 1.0);
    return Vec3(n(rng), n(rng), n(rng)) * scale;
  }
  WheelLimitBound bound() {
    WheelLimitBound b;
    Mat3 A;
    for (int i = 0; i < 9; ++i) A.data()[i] = u(-1, 1);
    b.J_b = A * A.transpose() * log_u(0.01, 100) + log_u(0.01, 1000) * Mat3::Identity();
    b.J_rw = log_u(1e-4, 0.1);
    b.inv_J_rw = 1.0 / b.J_rw;
    b.Omega_max = log_u(50, 2000);
    b.M_inv_norm = log_u(1e-3, 100);
    b.J_b_norm1 = b.J_b.cwiseAbs().colwise().sum().maxCoeff();
    return b;
  }
  HeldInputs inputs() {
    HeldInputs in;
    in.tau_rw_b = v3(log_u(1e-6, 0.2));
    in.m_mtq_b = v3(log_u(1e-3, 30));
    in.b_i = v3(log_u(1e-6, 6e-5));
    in.tau_ext_bound = u(0, 1) < 0.5 ? 0.0 : log_u(1e-9, 1e-3);
    return in;
  }
};

/// The right-hand side of reachable()'s test for a wheel whose torque is tau (its formula, written out here):
/// the room a wheel must have for reachable() to leave it out.
double bound_rhs(const WheelLimitBound& b, const Vec3& w, const Vec3& Omega, const HeldInputs& in,
                 const Vec3& b_next, double dt, double tau) {
  const double H = (b.J_b * w + b.J_rw * Omega).norm();
  const double wdot = 2 * b.M_inv_norm * (in.m_mtq_b.norm() * std::max(in.b_i.norm(), b_next.norm()) +
                                          in.tau_rw_b.norm() + w.norm() * H + in.tau_ext_bound);
  return (std::fabs(tau) / b.J_rw + wdot) * dt * 2;
}
}  // namespace

TEST_CASE("wheel limit: the cheap bound rules a period out only where the plant's bound does") {
  Draw d;
  long ruled_out = 0, far = 0, far_ruled_out = 0, reachable = 0;
  for (int i = 0; i < 200000; ++i) {
    const WheelLimitBound b = d.bound();
    const HeldInputs in = d.inputs();
    const Vec3 b_next = in.b_i + d.v3(1e-7);
    const Vec3 w = d.v3(d.log_u(1e-6, 1.0));
    Vec3 Omega;
    for (int j = 0; j < 3; ++j) Omega[j] = d.u(-1.001, 1.001) * b.Omega_max;  // up to just past the limit
    const double dt = d.log_u(1e-3, 2.0);
    const bool r = b.reachable(w, Omega, in, b_next, dt);
    const bool o = b.ruled_out(w, Omega, in, b_next, dt);
    if (o && r) FAIL_CHECK("draw " << i << ": ruled out but reachable");
    ruled_out += o;
    reachable += r;
    // the room against the plant's bound itself
    const double room = b.Omega_max - Omega.cwiseAbs().maxCoeff();
    const double rhs = bound_rhs(b, w, Omega, in, b_next, dt, in.tau_rw_b.cwiseAbs().maxCoeff());
    if (room > 100 * rhs) {
      ++far;
      far_ruled_out += o;
    }
  }
  // Both answers occur, and the cheap form is not vacuous: where a wheel's room is a hundred times the bound it
  // answers (its looseness is the 1-norms' sqrt(3) per factor, some 10x at most, unless |J_b w + J_rw Omega|
  // nearly cancels: a rare draw).
  CHECK(ruled_out > 10000);
  CHECK(reachable > 10000);
  REQUIRE(far > 10000);
  CHECK(static_cast<double>(far_ruled_out) / static_cast<double>(far) > 0.99);
}

TEST_CASE("wheel limit: at the edge of the plant's bound the cheap one does not answer") {
  // One wheel's room set to the bound's right-hand side times (1 + k ulp), k = -4 .. 4: the plant's test turns
  // there, and the cheap form, 1e-9 above it where it is tightest (half the draws), must leave every such period
  // to it (without that margin it fails here).
  Draw d;
  const double eps = std::numeric_limits<double>::epsilon();
  long both_answers[2] = {0, 0};
  for (int i = 0; i < 20000; ++i) {
    const WheelLimitBound b = d.bound();
    HeldInputs in = d.inputs();
    Vec3 w = d.v3(d.log_u(1e-6, 0.1));
    if (i % 2 == 0) {  // every vector along one axis and the body at rest: the 1-norms are the 2-norms, so the
                       // cheap form is the plant's bound times its margin 1 + 1e-9 (to a rounding or two)
      in.tau_rw_b = Vec3(in.tau_rw_b.norm(), 0, 0);
      in.m_mtq_b = Vec3(0, in.m_mtq_b.norm(), 0);
      in.b_i = Vec3(0, 0, in.b_i.norm());
      w.setZero();
    }
    const Vec3 b_next = in.b_i;
    const double dt = d.log_u(1e-3, 2.0);
    Vec3 Omega = d.v3(0.1 * b.Omega_max);
    // the right-hand side does not depend on Omega[0] but through |H|; fix the others, then solve for it twice
    for (int pass = 0; pass < 2; ++pass) Omega[0] = b.Omega_max - bound_rhs(b, w, Omega, in, b_next, dt, in.tau_rw_b[0]);
    const double base = Omega[0];
    for (int k = -4; k <= 4; ++k) {
      Omega[0] = base * (1 + k * eps);
      const bool r = b.reachable(w, Omega, in, b_next, dt);
      const bool o = b.ruled_out(w, Omega, in, b_next, dt);
      if (o && r) FAIL_CHECK("draw " << i << ", " << k << " ulp: ruled out but reachable");
      ++both_answers[r];
    }
  }
  CHECK(both_answers[0] > 1000);  // the plant's test turns within these few ulps, both ways
  CHECK(both_answers[1] > 1000);
}
