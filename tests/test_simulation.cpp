// test_simulation.cpp — whole runs through the library (simulation.hpp), against the full 24-h runs.
//
// 1. Regression: 2-h runs of both shipped configs reproduce the acquisition times that the full 24-h runs
//    established (README "Results": 4000 RPM 2477.7 s / 2649.7 s, 6000 RPM 558.2 s / 658.5 s for 1 deg /
//    0.1 deg), and the settled hold (from 10 min after the first sample below 0.01 deg) stays far below 0.01 deg
//    (3.3e-5 deg and 3.6e-5 deg in the full runs; bound 1e-3 deg). The run is deterministic; the bound of 2 s (20 control steps) allows another compiler's or libm's
//    rounding to shift the saturated tumble slightly.
// 2. Limits never exceeded (the requirement): wheel speed by at most 1e-9 of the limit, wheel torque
//    <= 0.075 N m, each coil <= 30 A m^2, at every control sample.
// 3. The 4000 RPM case saturates its wheels (the initial 12.74 N m s exceeds 8.0 N m s per wheel) and still
//    acquires; the 6000 RPM case acquires first.
// 4. Unloading: holding the Sun pointing with 500 RPM on each wheel, the chosen k_mtr (< 0) makes the wheel
//    momentum decay over one orbit, while the opposite sign does not (the sign trap of the spec).
// 5. RK4 at the control step and CVODE at tight tolerance give the same 10-minute run (independent methods).
// 6. A sink that reads the light samples (SampleSink::Content::light, a campaign's envelope) gets every field
//    but the orbit and the Euler angles with the bits a full sink gets, those NaN, and the same summary.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "adcs/config.hpp"
#include "sim_util.hpp"
#include "adcs/igrf.hpp"
#include "adcs/units.hpp"
#include "source_dir.hpp"

using namespace adcs;
using namespace simutil;

namespace {
using testutil::src;



/// Largest differences between two runs' samples: pointing error (rad) and wheel speed (rad/s).
std::pair<double, double> max_differences(const Collect& a, const Collect& b) {
  REQUIRE(a.rows.size() == b.rows.size());
  double dp = 0, dw = 0;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    dp = std::max(dp, std::fabs(a.rows[i].point_err - b.rows[i].point_err));
    dw = std::max(dw, (a.rows[i].Omega_rw - b.rows[i].Omega_rw).cwiseAbs().maxCoeff());
  }
  return {dp, dw};
}


}  // namespace

TEST_CASE("regression: 2-h runs reproduce the acquisition of the full runs", "[simulation]") {
  struct Ref {
    const char* name;
    double t1, t01;
  };
  for (const Ref& r : {Ref{"case4000", 2477.7, 2649.7}, Ref{"case6000", 558.2, 658.5}}) {
    const Scenario sc = scenario(r.name, {"duration_s=7200"});
    NullSink sink;
    const Summary s = run_simulation(sc, igrf(), sink);
    INFO(r.name << ": t_acq_1deg " << s.t_acq_1deg << " t_acq_0p1deg " << s.t_acq_0p1deg);
    CHECK(s.t_acq_1deg == Approx(r.t1).margin(2.0));
    CHECK(s.t_acq_0p1deg == Approx(r.t01).margin(2.0));
    CHECK(s.max_point_err_after_acq < units::deg_to_rad(0.01));
    CHECK(s.max_point_err_hold >= 0);
    CHECK(s.max_point_err_hold < units::deg_to_rad(1e-3));
    CHECK(s.max_wheel_speed <= sc.wheels.Omega_max * (1 + 1e-9));
    CHECK(s.max_wheel_torque <= sc.wheels.tau_max * (1 + 1e-12));
    CHECK(s.max_dipole <= sc.mtq.m_max);
    CHECK(s.max_quat_norm_error < 1e-9);
  }
}

TEST_CASE("the 4000 RPM case saturates its wheels and still acquires", "[simulation]") {
  const Scenario sc = scenario("case4000", {"duration_s=3600"});
  Collect c;
  const Summary s = run_simulation(sc, igrf(), c);
  CHECK(s.wheel_saturated_time > 100);  // at the limit for a long while during the tumble
  CHECK(s.max_wheel_speed == Approx(sc.wheels.Omega_max).epsilon(1e-12));  // reaches it exactly ...
  CHECK(s.max_speed_overshoot <= 1e-9 * sc.wheels.Omega_max);              // ... and never passes it
  CHECK(s.t_acq_1deg > 0);
  CHECK(s.t_acq_1deg < 3600);
  for (const Sample& r : c.rows) REQUIRE(r.Omega_rw.cwiseAbs().maxCoeff() <= sc.wheels.Omega_max * (1 + 1e-9));
}

TEST_CASE("the unloading gain's sign makes the wheel momentum decay", "[simulation][actuators]") {
  Scenario sc = scenario("case6000", {"duration_s=6000", "attitude.w_b_bi_rad_s=[0,0,0]",
                                      "wheels.initial_speed_rpm=[500,-500,500]"});
  const Vec3 s_i = sun_direction(sc);  // start pointing at the Sun: first row of D_b_i = s_i
  sc.attitude0 = {std::atan2(s_i.y(), s_i.x()), std::asin(-s_i.z()), 0.0};
  NullSink sink;
  const double h0 = sc.wheels.J_rw * sc.Omega0_rw.norm();
  const Summary good = run_simulation(sc, igrf(), sink);
  sc.mtq.k_mtr = -sc.mtq.k_mtr;
  const Summary bad = run_simulation(sc, igrf(), sink);
  INFO("h0 " << h0 << " N m s; after one orbit: k < 0 -> " << good.h_rw_norm_end << ", k > 0 -> " << bad.h_rw_norm_end);
  CHECK(good.h_rw_norm_end < 0.01 * h0);  // one orbit removes > 99 %
  CHECK(bad.h_rw_norm_end > h0);          // the wrong sign pumps momentum in
  CHECK(good.max_point_err_after_acq < units::deg_to_rad(0.01));  // pointing held while the coils work
}

TEST_CASE("RK4 and CVODE give the same run", "[simulation][integrator]") {
  const Scenario a = scenario("case6000", {"duration_s=600", "integrator.method=cvode_adams", "integrator.rtol=1e-13",
                                           "integrator.atol=1e-15"});
  const Scenario b = scenario("case6000", {"duration_s=600", "integrator.method=\"rk4\""});
  REQUIRE(a.integrator.method == IntegratorMethod::cvode_adams);
  REQUIRE(b.integrator.method == IntegratorMethod::rk4);
  Collect ca, cb;
  run_simulation(a, igrf(), ca);
  run_simulation(b, igrf(), cb);
  const auto [dp, dw] = max_differences(ca, cb);
  INFO("max differences: pointing " << dp << " rad, wheel speed " << dw << " rad/s");
  CHECK(dp > 0);  // two different methods were compared
  // RK4 at 0.1 s is self-converged here (test below: ~4e-11 deg); CVODE at rtol 1e-13, restarted 6000 times,
  // differs from it by ~5e-9 deg and ~1e-7 rad/s (measured), the wheel loop (kd / J_rw ~ 1000 1/s) amplifying
  // the solver's error in the body rate. Bounds 1e-6 deg and 1e-4 rad/s leave room for CVODE's error control,
  // which is not reproducible across compilers to better than a few orders of magnitude of its tolerance.
  CHECK(dp < units::deg_to_rad(1e-6));
  CHECK(dw < 1e-4);
}

TEST_CASE("the plant enforces the actuator limits for any flight software", "[simulation][actuators]") {
  // A deliberately bad controller: full torque one way on every wheel, far too much dipole.
  struct Greedy final : AttitudeController {
    Commands step(const SensorReadings&) override {
      Commands c{};
      c.tau_rw_b = Vec3(1.0, -1.0, 1.0);
      c.m_mtq_b = Vec3(100, -100, 100);
      c.tau_mtq_b = Vec3::Zero();
      c.u_b = Vec3::Zero();
      c.point_err = 0;
      return c;
    }
  } greedy;
  const Scenario sc = scenario("case4000", {"duration_s=300"});  // 0.075 N m reaches 4000 RPM in 112 s
  Collect c;
  const Summary s = run_simulation(sc, igrf(), c, {}, &greedy);
  CHECK(s.max_wheel_torque <= sc.wheels.tau_max * (1 + 1e-12));
  CHECK(s.max_dipole == sc.mtq.m_max);
  CHECK(s.max_wheel_speed == Approx(sc.wheels.Omega_max).epsilon(1e-12));
  CHECK(s.max_speed_overshoot <= 1e-9 * sc.wheels.Omega_max);
  CHECK(s.wheel_saturated_time > 100);
}

TEST_CASE("the shipped integrator set-up is converged", "[simulation][integrator]") {
  // The shipped configs integrate with RK4 at the control period (0.1 s). Halving the step twice (0.025 s)
  // changes the first 2 h of the 4000 RPM run (tumble, saturation, acquisition) by ~4e-11 deg in pointing and
  // ~4e-9 RPM in wheel speed (bench_integrators): RK4's error scales as h^4, so these differences are the
  // error of the shipped set-up. Bounds 100x above what was measured, to allow other compilers' rounding.
  const Scenario a = scenario("case4000", {"duration_s=7200"});
  const Scenario b = scenario("case4000", {"duration_s=7200", "integrator.rk4_step_s=0.025"});
  REQUIRE(a.integrator.method == IntegratorMethod::rk4);
  REQUIRE(a.integrator.rk4_step == 0.1);
  Collect ca, cb;
  run_simulation(a, igrf(), ca);
  run_simulation(b, igrf(), cb);
  const auto [dp, dw] = max_differences(ca, cb);
  INFO("max differences: pointing " << units::rad_to_deg(dp) << " deg, wheel speed " << units::rad_s_to_rpm(dw) << " RPM");
  CHECK(units::rad_to_deg(dp) < 4e-9);
  CHECK(units::rad_s_to_rpm(dw) < 4e-7);
}

TEST_CASE("case4000_env meets its table in the real environment (24 h)", "[simulation][environment]") {
  // The requirements of the shipped environment run (24 h, ideal sensors): acquire 1 deg for good in
  // sunlight before 3600 s; once below 0.1 deg, stay below it in sunlight but within 10 min of an eclipse exit;
  // no limit exceeded; the wheel-speed norm bounded (README: 52 / 58 / 85 RPM at 6 / 12 / 24 h; bound 300 RPM,
  // far below what a secular build-up of the disturbances' ~1e-5 N m mean would reach, ~1000 RPM a day).
  const Scenario sc = scenario("case4000_env", {});
  REQUIRE(sc.duration == 86400);
  NullSink sink;
  const Summary s = run_simulation(sc, igrf(), sink);
  INFO("t_acq_1deg_sunlit " << s.t_acq_1deg_sunlit << ", above 0.1 deg in sunlight " << s.sunlit_above_0p1deg_time
                            << " s, max sunlit " << units::rad_to_deg(s.max_point_err_sunlit) << " deg, eclipses "
                            << s.eclipses);
  CHECK(s.t_acq_1deg_sunlit > 0);
  CHECK(s.t_acq_1deg_sunlit < 3600);
  CHECK(s.t_first_0p1deg_sunlit > 0);
  CHECK(s.sunlit_above_0p1deg_time == 0);
  CHECK(s.max_point_err_sunlit < units::deg_to_rad(0.1));
  CHECK(s.eclipses >= 14);  // ~32-min eclipses every ~100-min orbit
  CHECK(s.max_wheel_speed <= sc.wheels.Omega_max * (1 + 1e-9));
  CHECK(s.max_wheel_torque <= sc.wheels.tau_max * (1 + 1e-12));
  CHECK(s.max_dipole <= sc.mtq.m_max);
  for (double w : {s.wheel_speed_norm_6h, s.wheel_speed_norm_12h, s.wheel_speed_norm_end}) {
    CHECK(w >= 0);
    CHECK(w < units::rpm_to_rad_s(300));
  }
  CHECK(s.max_dist_torque > 1e-4);  // the disturbances are on (gravity gradient ~3.6e-4 N m)
}

namespace {
struct CollectLight final : SampleSink {
  std::vector<Sample> rows;
  void on_sample(const Sample& s) override { rows.push_back(s); }
  Content content() const override { return Content::light; }
};
bool same_light_part(const Sample& a, const Sample& b) {
  return a.t == b.t && a.q_b_i == b.q_b_i && a.w_b_bi == b.w_b_bi && a.s_b == b.s_b && a.point_err == b.point_err &&
         a.tau_rw_b == b.tau_rw_b && a.Omega_rw == b.Omega_rw && a.h_rw_norm == b.h_rw_norm && a.b_b == b.b_b &&
         a.tau_mtq_b == b.tau_mtq_b && a.m_mtq_b == b.m_mtq_b && a.s_i == b.s_i && a.sun_fraction == b.sun_fraction &&
         a.tau_gg_b == b.tau_gg_b && a.tau_rmd_b == b.tau_rmd_b && a.tau_aero_b == b.tau_aero_b &&
         a.tau_srp_b == b.tau_srp_b && a.meas_s_b == b.meas_s_b && a.sun_valid == b.sun_valid &&
         a.meas_w_b_bi == b.meas_w_b_bi && a.meas_b_b == b.meas_b_b && a.mode == b.mode;
}
bool nan_rest(const Sample& s) {
  return s.orbit.r_i.array().isNaN().all() && s.orbit.v_i.array().isNaN().all() && std::isnan(s.orbit.nu) &&
         std::isnan(s.orbit.M) && std::isnan(s.orbit.E) && std::isnan(s.euler_b_i.yaw) && std::isnan(s.euler_b_i.pitch) &&
         std::isnan(s.euler_b_i.roll) && std::isnan(s.euler_b_e.yaw) && std::isnan(s.euler_b_e.pitch) &&
         std::isnan(s.euler_b_e.roll);
}
}  // namespace

TEST_CASE("a light sink gets the light part of every row with the full rows' bits", "[simulation]") {
  // the exact and the interpolated environment (whose orbit and frame a light run does not interpolate), the
  // assignment's case and the environment's (SGP4, the moving Sun, the eclipse, the disturbance torques)
  const std::vector<std::vector<std::string>> runs = {{"duration_s=600"},
                                                      {"duration_s=600", "environment_interval_s=5"}};
  for (const char* name : {"case4000", "case4000_env"})
    for (const auto& sets : runs) {
      const Scenario sc = scenario(name, sets);
      Collect full;
      CollectLight light;
      const Summary a = run_simulation(sc, igrf(), full);
      const Summary b = run_simulation(sc, igrf(), light);
      INFO(name << " " << sets.back());
      REQUIRE(full.rows.size() == 601);
      REQUIRE(light.rows.size() == full.rows.size());
      long same = 0, nan = 0;
      for (std::size_t i = 0; i < full.rows.size(); ++i) {
        same += same_light_part(full.rows[i], light.rows[i]);
        nan += nan_rest(light.rows[i]);
      }
      CHECK(same == 601);
      CHECK(nan == 601);
      CHECK(!nan_rest(full.rows[300]));
      CHECK(a.t_acq_1deg == b.t_acq_1deg);
      CHECK(a.max_point_err_after_acq == b.max_point_err_after_acq);
      CHECK(a.wheel_speed_norm_6h == b.wheel_speed_norm_6h);
      CHECK(a.final_point_err == b.final_point_err);
      CHECK(a.rhs_evals == b.rhs_evals);
    }
}
