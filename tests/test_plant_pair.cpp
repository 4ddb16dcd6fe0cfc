// test_plant_pair.cpp — two runs' plants in the two SIMD lanes of one register (plant_pair.hpp) give each run the
// bits it gets alone: the right-hand side lane by lane against gyrostat_rhs over random bodies, states and
// inputs; whole control periods through Plant::advance_pair against Plant::advance (the state, the reported
// excess, the integrator's counts), and the periods it must leave to advance() (a wheel able to reach its limit,
// a clamped wheel, different steps) left untouched. The campaign's pairs of whole cases: tests/test_campaign.cpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>

#include "adcs/attitude.hpp"
#include "adcs/plant.hpp"
#include "adcs/plant_pair.hpp"

using namespace adcs;

namespace {
struct Draws {
  std::mt19937_64 rng{20261222};
  std::normal_distribution<double> n01{0.0, 1.0};
  double n() { return n01(rng); }
  Vec3 v3(double scale) { return Vec3(n(), n(), n()) * scale; }
  Mat3 inertia() {
    Mat3 A;
    for (int i = 0; i < 9; ++i) A.data()[i] = n();
    return A * A.transpose() * 50.0 + 300.0 * Mat3::Identity();
  }
  HeldInputs inputs(double t0) {
    HeldInputs u;
    u.tau_rw_b = v3(0.05);
    u.m_mtq_b = v3(20.0);
    u.b_i = v3(3e-5);
    u.b_i_rate = v3(5e-8);
    u.t0 = t0;
    return u;
  }
  /// A state with the wheels at up to `omega` rad/s (a unit quaternion, rates of a tumbling satellite).
  void state(double* x, double omega) {
    const Vec4 q = quat_to_wxyz(quat_from_euler_zyx({n(), n(), n()}));
    for (int i = 0; i < 4; ++i) x[i] = q[i];
    for (int i = 4; i < 7; ++i) x[i] = 0.02 * n();
    for (int i = 7; i < 10; ++i) x[i] = omega * std::tanh(n());
  }
};
}  // namespace

TEST_CASE("the right-hand side in two lanes gives each lane the bits of gyrostat_rhs", "[dynamics][pair]") {
  Draws d;
  long differing = 0, states = 0;
  for (int body = 0; body < 100; ++body) {
    const BodyParams pa(d.inertia(), 0.01 + 0.01 * std::fabs(d.n())), pb(d.inertia(), 0.02);
    for (int i = 0; i < 500; ++i) {
      const double t0 = 1e4 * std::fabs(d.n()), t = t0 + 0.1 * std::fabs(d.n());
      const HeldInputs ua = d.inputs(t0), ub = d.inputs(t0);
      double xa[10], xb[10];
      for (double& v : xa) v = d.n();
      for (double& v : xb) v = 500.0 * d.n();  // wheel-speed-sized entries everywhere: the other lane's scale
      double la[10], lb[10], ra[10], rb[10];
      const PlantLanes lanes{{&pa, &pb}, {&ua, &ub}};
      const double* const x[2] = {xa, xb};
      double* const xdot[2] = {la, lb};
      gyrostat_rhs_lanes(lanes, t, x, xdot);
      gyrostat_rhs(pa, ua, t, xa, ra);
      gyrostat_rhs(pb, ub, t, xb, rb);
      states += 2;
      if (std::memcmp(la, ra, sizeof la) != 0) ++differing;
      if (std::memcmp(lb, rb, sizeof lb) != 0) ++differing;
    }
  }
  INFO(differing << " of " << states << " states differ in at least one bit");
  CHECK(differing == 0);
}

TEST_CASE("two plants advanced together end with the bits each gets from advance", "[dynamics][pair]") {
  Draws d;
  WheelParams wheels;  // 4000 RPM, 0.075 N m
  long paired = 0, differing = 0;
  // rk4_step 0.1 s: one step per 0.1-s period (the assignment); 0.03 s: four equal steps
  for (const double h : {0.1, 0.03}) {
    IntegratorSettings is;
    is.rk4_step = h;
    for (int i = 0; i < 300; ++i) {
      const Mat3 Ja = d.inertia(), Jb = d.inertia();
      Plant a(Ja, wheels, is), b(Jb, wheels, is), a1(Ja, wheels, is), b1(Jb, wheels, is);
      double xa[10], xb[10];
      d.state(xa, 300.0);  // below 4000 RPM = 419 rad/s by more than a period's worth of torque
      d.state(xb, 300.0);
      double ya[10], yb[10];
      std::copy(xa, xa + 10, ya);
      std::copy(xb, xb + 10, yb);
      // several consecutive periods, each with new held inputs, as a run does
      for (int k = 0; k < 5; ++k) {
        const double t = 0.1 * (100 + k), t1 = 0.1 * (101 + k);
        const HeldInputs ua = d.inputs(t), ub = d.inputs(t);
        const Vec3 na = ua.b_i + 0.1 * ua.b_i_rate, nb = ub.b_i + 0.1 * ub.b_i_rate;
        a.hold(t, xa, ua, na);
        b.hold(t, xb, ub, nb);
        a1.hold(t, ya, ua, na);
        b1.hold(t, yb, ub, nb);
        double over_a = -1, over_b = -1;
        const bool together = Plant::advance_pair(a, xa, b, xb, t, t1, over_a, over_b);
        REQUIRE(together);
        ++paired;
        const double alone_a = a1.advance(t, t1, ya), alone_b = b1.advance(t, t1, yb);
        if (std::memcmp(xa, ya, sizeof xa) != 0 || std::memcmp(xb, yb, sizeof xb) != 0) ++differing;
        CHECK(over_a == alone_a);
        CHECK(over_b == alone_b);
      }
      CHECK(a.stats().steps == a1.stats().steps);
      CHECK(a.stats().rhs_evals == a1.stats().rhs_evals);
      CHECK(b.stats().steps == b1.stats().steps);
    }
  }
  INFO(differing << " of " << paired << " paired periods differ from the periods alone in at least one bit");
  CHECK(differing == 0);
}

TEST_CASE("a period the pair cannot take together is left to advance untouched", "[dynamics][pair]") {
  Draws d;
  WheelParams wheels;
  IntegratorSettings is, fine;
  fine.rk4_step = 0.05;
  const Mat3 J = d.inertia();
  double xa[10], xb[10];
  d.state(xa, 100.0);
  d.state(xb, 100.0);
  HeldInputs u = d.inputs(10.0);
  const Vec3 next = u.b_i + 0.1 * u.b_i_rate;
  const auto untouched = [&](Plant& a, double* x0, Plant& b, double* x1) {
    double ca[10], cb[10];
    std::copy(x0, x0 + 10, ca);
    std::copy(x1, x1 + 10, cb);
    double oa = -1, ob = -1;
    const bool together = Plant::advance_pair(a, x0, b, x1, 10.0, 10.1, oa, ob);
    CHECK_FALSE(together);
    CHECK(std::memcmp(ca, x0, sizeof ca) == 0);
    CHECK(std::memcmp(cb, x1, sizeof cb) == 0);
    CHECK(a.stats().steps == 0);
    CHECK(oa == -1);
  };
  SECTION("a wheel able to reach its limit within the period") {
    Plant a(J, wheels, is), b(J, wheels, is);
    xb[8] = wheels.Omega_max - 1e-4;  // 0.075 N m over 0.1 s moves a wheel by 0.39 rad/s
    u.tau_rw_b = Vec3(0.0, wheels.tau_max, 0.0);
    a.hold(10.0, xa, u, next);
    b.hold(10.0, xb, u, next);
    untouched(a, xa, b, xb);
  }
  SECTION("a wheel clamped at its limit") {
    Plant a(J, wheels, is), b(J, wheels, is);
    xa[7] = wheels.Omega_max;
    u.tau_rw_b = Vec3(wheels.tau_max, 0.0, 0.0);
    a.hold(10.0, xa, u, next);
    b.hold(10.0, xb, u, next);
    untouched(a, xa, b, xb);
  }
  SECTION("different RK4 steps") {
    Plant a(J, wheels, is), b(J, wheels, fine);
    a.hold(10.0, xa, u, next);
    b.hold(10.0, xb, u, next);
    untouched(a, xa, b, xb);
  }
}
