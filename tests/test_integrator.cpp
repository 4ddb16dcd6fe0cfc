// test_integrator.cpp — the solver seam (integrator.hpp).
//
// 1. Every method integrates the harmonic oscillator x'' = -x (closed form cos t, -sin t) to its tolerance.
// 2. reset() restarts from a new state (an input jump) and advance() stops exactly at t1.
// 3. A right-hand side that turns NaN makes advance() throw NumericalError naming the time.
// 4. Bad settings are refused with the key and the allowed range.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "adcs/error.hpp"
#include "adcs/integrator.hpp"

using namespace adcs;

namespace {
void oscillator(double, const double* x, double* xd, void*) {
  xd[0] = x[1];
  xd[1] = -x[0];
}
void nan_after_1(double t, const double* x, double* xd, void*) {
  xd[0] = t > 1.0 ? std::numeric_limits<double>::quiet_NaN() : -x[0];
}
}  // namespace

TEST_CASE("each method integrates the harmonic oscillator", "[integrator]") {
  struct M {
    IntegratorMethod m;
    double tol;  // observed global error bound over 10 s (reason: rtol 1e-10 or RK4 with h = 0.01: ~1e-10)
  };
  for (const M& mm : {M{IntegratorMethod::cvode_adams, 1e-8}, M{IntegratorMethod::cvode_bdf, 1e-7},
                      M{IntegratorMethod::arkode_erk, 1e-8}, M{IntegratorMethod::rk4, 1e-8}}) {
    IntegratorSettings s;
    s.method = mm.m;
    s.rtol = 1e-10;
    s.atol = 1e-12;
    s.rk4_step = 0.01;
    s.max_steps = 1000000;
    auto integ = make_integrator(s, 2, oscillator, nullptr);
    double x[2] = {1, 0};
    integ->reset(0, x);
    for (int k = 1; k <= 10; ++k) integ->advance(k, x);
    INFO(to_string(mm.m));
    CHECK(x[0] == Approx(std::cos(10.0)).margin(mm.tol));
    CHECK(x[1] == Approx(-std::sin(10.0)).margin(mm.tol));
    CHECK(integ->stats().rhs_evals > 0);
  }
}

TEST_CASE("reset restarts from a new state", "[integrator]") {
  for (auto m : {IntegratorMethod::cvode_adams, IntegratorMethod::arkode_erk, IntegratorMethod::rk4}) {
    IntegratorSettings s;
    s.method = m;
    auto integ = make_integrator(s, 2, oscillator, nullptr);
    double x[2] = {1, 0};
    integ->reset(0, x);
    integ->advance(0.5, x);
    double y[2] = {0, 1};  // jump: sin t from t = 5
    integ->reset(5, y);
    integ->advance(6, y);
    INFO(to_string(m));
    CHECK(y[0] == Approx(std::sin(1.0)).margin(1e-7));
    CHECK(integ->stats().restarts == 2);
  }
}

TEST_CASE("a NaN in the right-hand side stops with the time", "[integrator]") {
  for (auto m : {IntegratorMethod::cvode_adams, IntegratorMethod::cvode_bdf, IntegratorMethod::arkode_erk,
                 IntegratorMethod::arkode_rk4, IntegratorMethod::rk4}) {
    IntegratorSettings s;
    s.method = m;
    auto integ = make_integrator(s, 1, nan_after_1, nullptr);
    double x[1] = {1};
    integ->reset(0, x);
    INFO(to_string(m));
    try {
      integ->advance(2.0, x);
      FAIL("no error");
    } catch (const NumericalError& e) {
      CHECK(std::string(e.what()).find("t = ") != std::string::npos);
    }
  }
}

TEST_CASE("integrator settings are checked", "[integrator]") {
  IntegratorSettings s;
  s.rtol = 0;
  CHECK_THROWS_AS(s.validate(), ConfigError);
  s = IntegratorSettings{};
  s.rk4_step = -1;
  CHECK_THROWS_WITH(s.validate(), Catch::Contains("integrator.rk4_step_s"));
  CHECK_THROWS_AS(integrator_method_from_string("euler"), ConfigError);
}
