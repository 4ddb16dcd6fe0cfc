// test_plant_lanes.cpp — runs' plants in the SIMD lanes of one register (plant_lanes.hpp) give each run the bits
// it gets alone: the right-hand side lane by lane against gyrostat_rhs over random bodies, states and inputs, in 2
// lanes (SSE2), 3 and 4 (AVX where the CPU has it, and as SSE2 pairs, the last one padded, either way); whole control periods through
// Plant::advance_lanes against Plant::advance (the state, the reported excess, the integrator's counts), and the
// plants it must leave to advance() (a wheel able to reach its limit, a clamped wheel, other RK4 steps) left
// untouched while the others go on. The campaign's groups of whole cases: tests/test_campaign.cpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "adcs/attitude.hpp"
#include "adcs/plant.hpp"
#include "adcs/plant_lanes.hpp"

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

TEST_CASE("the right-hand side in SIMD lanes gives each lane the bits of gyrostat_rhs", "[dynamics][lanes]") {
  Draws d;
  INFO("4 lanes in one AVX register: " << plant_lanes_avx());
  long differing = 0, states = 0;
  // avx false: SSE2 pairs where AVX runs (for 3 and 4 lanes: the last pair padded)
  for (const bool avx : {true, false}) {
    for (int lanes_n = 2; lanes_n <= max_plant_lanes; ++lanes_n)
      for (int body = 0; body < 25; ++body) {
        BodyParams bodies[max_plant_lanes] = {BodyParams(d.inertia(), 0.01 + 0.01 * std::fabs(d.n())),
                                              BodyParams(d.inertia(), 0.02), BodyParams(d.inertia(), 0.015),
                                              BodyParams(d.inertia(), 0.03)};
        for (int i = 0; i < 300; ++i) {
          const double t0 = 1e4 * std::fabs(d.n()), t = t0 + 0.1 * std::fabs(d.n());
          PlantLanes lanes;
          lanes.n = lanes_n;
          lanes.allow_avx = avx;
          HeldInputs u[max_plant_lanes];
          double x[max_plant_lanes][10], lane[max_plant_lanes][10];
          const double* xs[max_plant_lanes];
          double* out[max_plant_lanes];
          for (int l = 0; l < lanes_n; ++l) {
            u[l] = d.inputs(t0);
            const double scale = l % 2 ? 500.0 : 1.0;  // wheel-speed-sized entries everywhere in every other lane
            for (double& v : x[l]) v = scale * d.n();
            lanes.body[l] = &bodies[l];
            lanes.u[l] = &u[l];
            xs[l] = x[l];
            out[l] = lane[l];
          }
          gyrostat_rhs_lanes(lanes, t, xs, out);
          for (int l = 0; l < lanes_n; ++l) {
            double ref[10];
            gyrostat_rhs(bodies[l], u[l], t, x[l], ref);
            ++states;
            if (std::memcmp(lane[l], ref, sizeof ref) != 0) ++differing;
          }
        }
      }
  }
  INFO(differing << " of " << states << " states differ in at least one bit");
  CHECK(differing == 0);
}

TEST_CASE("plants advanced together end with the bits each gets from advance", "[dynamics][lanes]") {
  Draws d;
  WheelParams wheels;  // 4000 RPM, 0.075 N m
  long periods = 0, differing = 0;
  // rk4_step 0.1 s: one step per 0.1-s period (the assignment); 0.03 s: four equal steps
  for (const double h : {0.1, 0.03})
    for (int n = 2; n <= max_plant_lanes; ++n) {
      IntegratorSettings is;
      is.rk4_step = h;
      for (int i = 0; i < 100; ++i) {
        std::vector<std::unique_ptr<Plant>> together, alone;
        double x[max_plant_lanes][10], y[max_plant_lanes][10];
        Plant* ps[max_plant_lanes];
        double* xs[max_plant_lanes];
        for (int l = 0; l < n; ++l) {
          const Mat3 J = d.inertia();
          together.push_back(std::make_unique<Plant>(J, wheels, is));
          alone.push_back(std::make_unique<Plant>(J, wheels, is));
          d.state(x[l], 300.0);  // below 4000 RPM = 419 rad/s by more than a period's worth of torque
          std::copy(x[l], x[l] + 10, y[l]);
          ps[l] = together.back().get();
          xs[l] = x[l];
        }
        // several consecutive periods, each with new held inputs, as a run does
        for (int k = 0; k < 5; ++k) {
          const double t = 0.1 * (100 + k), t1 = 0.1 * (101 + k);
          for (int l = 0; l < n; ++l) {
            const HeldInputs u = d.inputs(t);
            const Vec3 next = u.b_i + 0.1 * u.b_i_rate;
            together[l]->hold(t, x[l], u, next);
            alone[l]->hold(t, y[l], u, next);
          }
          double over[max_plant_lanes];
          bool advanced[max_plant_lanes];
          REQUIRE(Plant::advance_lanes(ps, xs, n, t, t1, over, advanced) == n);
          for (int l = 0; l < n; ++l) {
            CHECK(advanced[l]);
            const double alone_over = alone[l]->advance(t, t1, y[l]);
            ++periods;
            if (std::memcmp(x[l], y[l], sizeof x[l]) != 0) ++differing;
            CHECK(over[l] == alone_over);
          }
        }
        for (int l = 0; l < n; ++l) {
          CHECK(together[l]->stats().steps == alone[l]->stats().steps);
          CHECK(together[l]->stats().rhs_evals == alone[l]->stats().rhs_evals);
          CHECK(together[l]->stats().restarts == alone[l]->stats().restarts);
        }
      }
    }
  INFO(differing << " of " << periods << " periods in lanes differ from the periods alone in at least one bit");
  CHECK(differing == 0);
}

TEST_CASE("plants that cannot take the period in lanes are left to advance untouched", "[dynamics][lanes]") {
  Draws d;
  WheelParams wheels;
  IntegratorSettings is, fine;
  fine.rk4_step = 0.05;
  const Mat3 J = d.inertia();
  // plant 0 is the odd one out; plants 1 and 2 can go together (then they do, and plant 0 is untouched); with
  // plant 2 left out (n = 2) plant 1 is alone, and nothing is advanced
  double x[3][10];
  for (auto& xi : x) d.state(xi, 100.0);
  HeldInputs u = d.inputs(10.0);
  const Vec3 next = u.b_i + 0.1 * u.b_i_rate;
  std::unique_ptr<Plant> p0;
  Plant p1(J, wheels, is), p2(J, wheels, is);
  SECTION("a wheel able to reach its limit within the period") {
    p0 = std::make_unique<Plant>(J, wheels, is);
    x[0][8] = wheels.Omega_max - 1e-4;  // 0.075 N m over 0.1 s moves a wheel by 0.39 rad/s
    u.tau_rw_b = Vec3(0.0, wheels.tau_max, 0.0);
  }
  SECTION("a wheel clamped at its limit") {
    p0 = std::make_unique<Plant>(J, wheels, is);
    x[0][7] = wheels.Omega_max;
    u.tau_rw_b = Vec3(wheels.tau_max, 0.0, 0.0);
  }
  SECTION("other RK4 steps") { p0 = std::make_unique<Plant>(J, wheels, fine); }
  p0->hold(10.0, x[0], u, next);
  u.tau_rw_b = Vec3(0.01, -0.01, 0.02);
  p1.hold(10.0, x[1], u, next);
  p2.hold(10.0, x[2], u, next);
  double c0[10], c1[10];
  std::copy(x[0], x[0] + 10, c0);
  std::copy(x[1], x[1] + 10, c1);
  Plant* ps[3] = {p0.get(), &p1, &p2};
  double* xs[3] = {x[0], x[1], x[2]};
  double over[3] = {-1, -1, -1};
  bool advanced[3];
  CHECK(Plant::advance_lanes(ps, xs, 2, 10.0, 10.1, over, advanced) == 0);
  CHECK_FALSE(advanced[0]);
  CHECK_FALSE(advanced[1]);
  CHECK(std::memcmp(c0, x[0], sizeof c0) == 0);
  CHECK(std::memcmp(c1, x[1], sizeof c1) == 0);
  CHECK(over[0] == -1);
  CHECK(Plant::advance_lanes(ps, xs, 3, 10.0, 10.1, over, advanced) == 2);
  CHECK_FALSE(advanced[0]);
  CHECK(advanced[1]);
  CHECK(advanced[2]);
  CHECK(std::memcmp(c0, x[0], sizeof c0) == 0);
  CHECK(p0->stats().steps == 0);
  // what the lanes gave plant 1 is its advance()'s
  Plant q1(J, wheels, is);
  q1.hold(10.0, c1, u, next);
  const double o1 = q1.advance(10.0, 10.1, c1);
  CHECK(std::memcmp(c1, x[1], sizeof c1) == 0);
  CHECK(over[1] == o1);
}
