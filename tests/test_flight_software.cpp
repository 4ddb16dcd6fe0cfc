// test_flight_software.cpp — the moded flight software in closed loop (flight_software.hpp, modes.hpp) and the
// shipped realistic run (configs/realistic4000.json). Tags: [modes], [simulation].
//
// What is checked, and against what:
// 1. The wheel-friction feed-forward: with the software's friction model equal to the truth's, the torque the
//    body feels from the wheels (-tau_motor + f, wheel_model.hpp) is the one the law asked for, to rounding; off,
//    it differs by the friction itself (the plant's friction function, not the feed-forward's code).
// 2. The momentum-exchange DETUMBLE: the wheels' torque opposes the body's rate (the body feels -kd w), and the
//    run reaches the detumbled state in less than an orbit where B-dot alone is still detumbling after 2 h.
// 3. Every mode transition of a realistic run obeys its rule as seen in the output samples: DETUMBLE left only
//    after the measured |w| stayed below the exit rate for the dwell; ECLIPSE entered only in shadow with no light;
//    SUN_POINTING entered only on a Sun vector valid for the confirmation time.
// 4. The momentum management: with an excess along the Sun line the coils' torque removes it at the largest rate
//    any saturated coil triad can, m_max (|b_y| + |b_z|) for s = +X (the maximum of m . (b x s) over the box),
//    faster than the assignment's law on the wheels' momentum; the roll turns the body about the Sun line toward
//    the nearest Y-Z diagonal of H, and not at all when H is on it.
// 5. realistic4000.json meets the table where the hardware allows (README: detumbled within two orbits,
//    the 99th percentile in sunlight <= 0.5 deg, re-acquisition after eclipses <= 600 s, every limit held, the
//    wheel-speed norm below 20 % of the limit from 6 h on); the one it cannot meet (acquisition within the first
//    sunlit arc) is shown in the README with the physical bound (fig. 22), not asserted here.
#include <catch2/catch.hpp>
#include <cmath>

#include "adcs/actuators.hpp"
#include "adcs/flight_software.hpp"
#include "adcs/units.hpp"
#include "adcs/wheel_model.hpp"
#include "sim_util.hpp"

using namespace adcs;
using simutil::Collect;
using simutil::igrf;
using simutil::NullSink;
using simutil::scenario;

namespace {
ModeParams pointing_modes() {
  ModeParams p;
  p.enabled = true;
  p.initial = Mode::sun_pointing;
  p.bdot_gain = 1.0;  // unused here (no DETUMBLE), but Bdot needs a valid gain
  return p;
}
SensorReadings readings(const Vec3& Omega_rw) {
  SensorReadings y;
  y.t = 0;
  y.s_b = Vec3(0.99, 0.1, -0.05).normalized();
  y.w_b_bi = Vec3(1e-3, -2e-3, 5e-4);
  y.b_b = Vec3(2e-5, -1e-5, 3e-5);
  y.Omega_rw = Omega_rw;
  return y;
}
}  // namespace

TEST_CASE("the wheel-friction feed-forward gives the body the torque the law asked for", "[modes]") {
  const ControllerParams c;
  const WheelParams w;
  const MtqParams m;
  const WheelImperfections truth = realistic_wheel_imperfections();  // c = 2 mN m, b = 1e-5 N m s/rad, 10 RPM
  ModeParams with = pointing_modes();
  with.friction_ff_coulomb = truth.coulomb;
  with.friction_ff_viscous = truth.viscous;
  with.friction_ff_smoothing = truth.smoothing_speed;
  // speeds across the regimes: beyond the smoothing, inside it, at rest
  for (const Vec3& Omega : {Vec3(100, -50, 3), Vec3(0.3, -0.7, 0), Vec3::Zero().eval()}) {
    ModedFlightSoftware ff(with, c, w, m), plain(pointing_modes(), c, w, m);
    const SensorReadings y = readings(Omega);
    const Commands a = ff.step(y), b = plain.step(y);
    const Vec3 f = wheel_friction_torque(truth, Omega);        // the plant's friction on the rotors
    const Vec3 body_ff = -a.tau_rw_b + f, body_plain = -b.tau_rw_b + f, asked = -b.tau_rw_b;
    INFO("Omega " << Omega.transpose() << ", f " << f.transpose());
    CHECK((body_ff - asked).norm() < 1e-15);                   // rounding of a sum of mN m terms
    CHECK((body_plain - asked).norm() == Approx(f.norm()).margin(1e-18));  // off: the friction disturbs the body
    CHECK(a.m_mtq_b == b.m_mtq_b);                             // the coils are not touched
  }
  // the limits hold after the feed-forward: a command at the torque limit stays at it
  ModedFlightSoftware ff(with, c, w, m);
  SensorReadings y = readings(Vec3(200, 0, 0));
  y.s_b = Vec3(0, 1, 0);     // 90 deg off: the law asks for its largest torque
  y.w_b_bi = Vec3(0.2, 0, 0);
  const Commands a = ff.step(y);
  CHECK(a.tau_rw_b.cwiseAbs().maxCoeff() <= w.tau_max);
  // a wheel at its speed limit takes no torque that pushes it further, friction included
  y = readings(Vec3(w.Omega_max, 0, 0));
  y.w_b_bi = Vec3(0.01, 0, 0);  // the rate loop asks for +X wheel torque (tau = -u = kd (w - w_ref)): blocked
  const Commands lim = ModedFlightSoftware(with, c, w, m).step(y);
  CHECK(lim.tau_rw_b.x() <= 0);
}

TEST_CASE("bad wheel-friction feed-forward and mode keys are refused with the key path", "[modes][config]") {
  ModeParams p = pointing_modes();
  p.friction_ff_coulomb = -1e-3;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("modes.friction_ff_coulomb_Nm") && Catch::Contains("-0.001"));
  p = pointing_modes();
  p.friction_ff_smoothing = 0;
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("modes.friction_ff_smoothing_rpm"));
  CHECK_THROWS_WITH(scenario("realistic4000", {"modes.detumble_wheels=1"}), Catch::Contains("modes.detumble_wheels"));
  CHECK_THROWS_WITH(scenario("realistic4000", {"modes.momentum_margin=0"}), Catch::Contains("modes.momentum_margin"));
  CHECK_THROWS_WITH(scenario("realistic4000", {"modes.roll_rate_deg_s=-0.1"}), Catch::Contains("modes.roll_rate_deg_s"));
  CHECK_THROWS_WITH(scenario("realistic4000", {"modes.initial_mode=\"hover\""}),
                    Catch::Contains("modes.initial_mode") && Catch::Contains("hover") && Catch::Contains("\"detumble\""));
  CHECK_THROWS_WITH(scenario("realistic4000", {"modes.friction_ff_viscous_Nms_rad=-1"}),
                    Catch::Contains("modes.friction_ff_viscous_Nms_rad"));
}

TEST_CASE("the momentum management removes first what keeps the Sun from being held, and rolls H across it onto "
          "the wheels' diagonal", "[modes]") {
  ModeParams p = pointing_modes();
  p.momentum_management = true;
  p.inertia = Vec3(310, 360, 530).asDiagonal();
  const ControllerParams c;
  const WheelParams w;
  const MtqParams m;
  const double cap = p.momentum_margin * w.J_rw * w.Omega_max;  // 6.40 N m s per wheel while pointing
  auto at_rest = [&](const Vec3& h, const Vec3& b) {
    SensorReadings y;
    y.s_b = Vec3::UnitX();
    y.w_b_bi = Vec3::Zero();
    y.b_b = b;
    y.Omega_rw = h / w.J_rw;
    return y;
  };
  auto second_step = [&](ModedFlightSoftware& f, SensorReadings y) {  // the first one takes the Sun estimate
    f.step(y);
    y.t = 0.1;
    return f.step(y);
  };
  // H.s = 7.6 N m s > cap; b nearly across X, where the assignment's law on h = J_rw Omega turns coil Y the
  // other way (its b x h has the sign of -b_z on Y)
  const Vec3 h(7.6, 0.5, -1.0), b(3e-5, 1e-5, -0.2e-5);
  ModedFlightSoftware managed(p, c, w, m), plain(pointing_modes(), c, w, m);
  const Commands a = second_step(managed, at_rest(h, b)), o = second_step(plain, at_rest(h, b));
  const double best = -m.m_max * (std::fabs(b.y()) + std::fabs(b.z()));  // N m, d(H.s)/dt at best: -3.6e-4
  INFO("d(H.s)/dt: managed " << a.tau_mtq_b.x() << ", the assignment's law " << o.tau_mtq_b.x() << " N m");
  CHECK(a.tau_mtq_b.x() == Approx(best).epsilon(1e-12));
  // the assignment's law: coil Y works against the excess, -m_max (|b_y| - |b_z|) = -2.4e-4 N m
  CHECK(o.tau_mtq_b.x() == Approx(-m.m_max * (std::fabs(b.y()) - std::fabs(b.z()))).epsilon(1e-12));
  // the roll: H across X along +Y (psi = 0, 45 deg from the diagonal): turn at -roll_rate about +X (psi grows at
  // -w_x); s = +X exactly and the body at rest: the law's torque is kd (w_ref - w) = -kd roll_rate about X
  const Commands r = second_step(managed, at_rest(Vec3(3, 7, 0), b));
  CHECK(7 > cap);
  CHECK(r.u_b.x() == Approx(-c.kd * p.roll_rate).epsilon(1e-12));
  CHECK(r.u_b.tail<2>().norm() < 1e-15);
  ModedFlightSoftware on_diagonal(p, c, w, m);
  const Commands d = second_step(on_diagonal, at_rest(Vec3(3, 5, 5), b));
  CHECK(d.u_b.norm() < 1e-15);
  // off, nothing of it: the assignment's unloading of J_rw Omega
  CHECK(o.m_mtq_b == mtq_dipole(m, w.J_rw * at_rest(h, b).Omega_rw, b));
}

TEST_CASE("the momentum-exchange DETUMBLE stops the body within an orbit, where B-dot is still at work after 2 h",
          "[modes][simulation]") {
  // realistic4000: 3 deg/s, |H0| = 22.3 N m s. The wheels hold up to 8.0 N m s each, so the body stops as soon
  // as the coils have brought |H| into their reach (~14 N m s); B-dot must remove nearly all of it (README).
  ModeParams p = pointing_modes();
  p.initial = Mode::detumble;
  p.detumble_wheels = true;
  const ControllerParams c;
  const WheelParams w;
  ModedFlightSoftware fsw(p, c, w, MtqParams{});
  SensorReadings y = readings(Vec3::Zero());
  y.w_b_bi = Vec3(0.03, -0.02, 0.04);
  const Commands a = fsw.step(y);
  CHECK(fsw.mode() == static_cast<int>(Mode::detumble));
  CHECK(a.tau_rw_b.dot(y.w_b_bi) > 0);  // the wheels take the rate: the body feels -tau, against w

  const double orbit = 86400 / 14.42061004;  // s, the TLE's mean motion
  Scenario sc = scenario("realistic4000", {"duration_s=7200"});
  NullSink sink;
  const Summary s_wheels = run_simulation(sc, igrf(), sink);
  sc.modes.detumble_wheels = false;
  const Summary s_bdot = run_simulation(sc, igrf(), sink);
  INFO("detumbled: with the wheels " << s_wheels.t_detumbled << " s, B-dot alone " << s_bdot.t_detumbled << " s");
  CHECK(s_wheels.t_detumbled > 0);
  CHECK(s_wheels.t_detumbled < orbit);
  CHECK(s_bdot.t_detumbled == -1);  // B-dot: 20 914 s in the README's run
  CHECK(s_wheels.max_wheel_speed <= w.Omega_max * (1 + 1e-9));
}

TEST_CASE("every mode transition of the realistic run obeys its rule", "[modes][simulation]") {
  const Scenario sc = scenario("realistic4000", {"duration_s=21600"});
  Collect rows;
  run_simulation(sc, igrf(), rows);
  const auto& r = rows.rows;
  REQUIRE(r.size() == 21601);  // 1-Hz output
  REQUIRE(r[0].mode == static_cast<int>(Mode::detumble));
  int changes = 0, pointing_entries = 0, eclipse_entries = 0;
  for (size_t k = 1; k < r.size(); ++k) {
    if (r[k].mode == r[k - 1].mode) continue;
    ++changes;
    INFO("t = " << r[k].t << " s: mode " << r[k - 1].mode << " -> " << r[k].mode);
    if (r[k - 1].mode == static_cast<int>(Mode::detumble)) {
      // |w| measured below 0.5 deg/s at every output sample of the 60 s before (a subset of the 10-Hz steps)
      for (size_t j = k - 60; j <= k; ++j) CHECK(r[j].meas_w_b_bi.norm() < sc.modes.detumble_exit_rate);
    }
    if (r[k].mode == static_cast<int>(Mode::eclipse)) {
      ++eclipse_entries;
      CHECK(r[k].sun_fraction == 0);  // no light on any sensor: umbra
      CHECK(r[k - 1].sun_fraction < 1);
    }
    if (r[k].mode == static_cast<int>(Mode::sun_pointing)) {
      ++pointing_entries;
      CHECK(r[k].sun_valid);
      CHECK(r[k - 1].sun_valid);  // valid for the confirmation time, 1 s
    }
  }
  CHECK(changes >= 6);  // out of DETUMBLE in the shadow at 1.5 h, then 5 entries of SUN_POINTING and ECLIPSE by 6 h
  CHECK(pointing_entries >= 3);
  CHECK(eclipse_entries >= 3);
}

TEST_CASE("realistic4000 meets the issue's table where the hardware allows it (24 h)", "[modes][simulation]") {
  const Scenario sc = scenario("realistic4000", {});
  REQUIRE(sc.duration == 86400);
  NullSink sink;
  const Summary s = run_simulation(sc, igrf(), sink);
  const double orbit = 86400 / 14.42061004;
  INFO("detumbled " << s.t_detumbled << " s, 1 deg in sunlight " << s.t_acq_1deg_sunlit << " s, p99 "
                    << units::rad_to_deg(s.point_err_p99_sunlit) << " deg, reacq " << s.reacq_max << " s");
  CHECK(s.t_detumbled > 0);
  CHECK(s.t_detumbled <= 2 * orbit);
  CHECK(s.t_acq_1deg_sunlit > s.t_detumbled);
  CHECK(s.point_err_p99_sunlit > 0);
  CHECK(s.point_err_p99_sunlit <= units::deg_to_rad(0.5));
  CHECK(s.reacq_max >= 0);
  CHECK(s.reacq_max <= 600);
  CHECK(s.max_wheel_speed <= sc.wheels.Omega_max * (1 + 1e-9));
  CHECK(s.max_wheel_torque <= sc.wheels.tau_max * (1 + 1e-12));
  CHECK(s.max_dipole <= sc.mtq.m_max);
  // the 20 % of the issue from 6 h on (README: 12 of 12 seeds meet it, by 224-461 s; no coil law could before 5.35 h)
  CHECK(s.wheel_speed_norm_max_after_6h >= 0);
  CHECK(s.wheel_speed_norm_max_after_6h < 0.2 * sc.wheels.Omega_max);
  CHECK(s.eclipses >= 14);
}
