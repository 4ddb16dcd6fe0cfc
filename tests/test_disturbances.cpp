// test_disturbances.cpp — the disturbance torques summed into the plant (disturbances.hpp), in whole runs.
// Tag: [disturbances] (and [simulation]).
//
// 1. Momentum balance from the run's own output: with every torque of configs/case4000_env.json on (gravity
//    gradient, residual dipole, drag, radiation pressure, and the coils), the inertial angular momentum
//    H_i = D_i_b (J_b w + J_rw Omega) of the output samples changes by the integral of the external torques,
//    d(H_i)/dt = D_i_b (tau_mtq + tau_dist): closed form (Euler's law; the wheel torques are internal).
//    The integral is taken period by period from the samples at 0.1 s: the coils' dipole is held over the period
//    (each end with the period's own dipole), the disturbances by the trapezoid rule. Tolerance: the trapezoid's
//    error, dt^2/12 |d^2 tau/dt^2| per unit time; the torques change on the slew's time scale (|w| <= 0.024
//    rad/s): ~ 1e-3 N m * (0.024)^2 * 0.01 / 12 * 1200 s ~ 6e-7 N m s; bound 1e-5 N m s, against a change of
//    ~ 1e-1 N m s that the torques make (checked: the test must see them act).
// 2. Each torque is zero when its switch is off, and the sum is recorded per sample (tau_dist = the parts).
// 3. A run with the disturbances all off has identically zero torques and the default environment columns
//    (the assignment's runs: tests/test_regression.cpp holds their old columns bit for bit).
// 4. disturbance_torque_sum, the scalar statement the plants' right-hand sides call, gives the bits of
//    disturbance_torques(...).sum() (the models' Eigen statements), and disturbance_torque_parts those of each part, over random bodies, faces (boxes and tilted
//    ones), attitudes and environments, every combination of switches, lit and unlit faces, a zero relative
//    velocity: no tolerance.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "adcs/attitude.hpp"
#include "adcs/config.hpp"
#include "adcs/disturbances.hpp"
#include "adcs/error.hpp"
#include "sim_util.hpp"
#include "adcs/igrf.hpp"
#include "source_dir.hpp"

using namespace adcs;
using namespace simutil;

namespace {
using testutil::src;




Mat3 D_i_b(const Sample& s) { return dcm_from_quat(quat_from_wxyz(s.q_b_i)).transpose(); }
}  // namespace

TEST_CASE("a run with every torque on conserves inertial momentum but for their integral", "[disturbances][simulation]") {
  // 1200 s from the start: the tumble, the acquisition and the coils unloading, every sample kept.
  const Scenario sc = scenario("case4000_env", {"duration_s=1200", "output_interval_s=0.1"});
  REQUIRE(sc.disturbances.any());
  Collect c;
  run_simulation(sc, igrf(), c);
  REQUIRE(c.rows.size() == 12001);
  auto H_i = [&](const Sample& s) { return Vec3(D_i_b(s) * (sc.J_b * s.w_b_bi + sc.wheels.J_rw * s.Omega_rw)); };
  Vec3 integral = Vec3::Zero(), dist_only = Vec3::Zero();
  double max_gg = 0;
  for (std::size_t k = 0; k + 1 < c.rows.size(); ++k) {
    const Sample &a = c.rows[k], &b = c.rows[k + 1];
    const double dt = b.t - a.t;
    // coils: the dipole of period k (held) in the field at each end
    const Vec3 mtq_a = D_i_b(a) * a.m_mtq_b.cross(a.b_b), mtq_b = D_i_b(b) * a.m_mtq_b.cross(b.b_b);
    const Vec3 dist_a = D_i_b(a) * (a.tau_gg_b + a.tau_rmd_b + a.tau_aero_b + a.tau_srp_b);
    const Vec3 dist_b = D_i_b(b) * (b.tau_gg_b + b.tau_rmd_b + b.tau_aero_b + b.tau_srp_b);
    integral += 0.5 * dt * (mtq_a + mtq_b + dist_a + dist_b);
    dist_only += 0.5 * dt * (dist_a + dist_b);
    max_gg = std::max(max_gg, a.tau_gg_b.norm());
  }
  const Vec3 dH = H_i(c.rows.back()) - H_i(c.rows.front());
  INFO("dH_i = " << dH.transpose() << " N m s; integral of the torques = " << integral.transpose()
                 << "; of the disturbances alone = " << dist_only.transpose() << "; difference "
                 << (dH - integral).norm());
  CHECK(dist_only.norm() > 0.05);  // the disturbances act (~0.1 N m s over 1200 s) ...
  CHECK(max_gg > 1e-4);
  CHECK((dH - integral).norm() < 1e-5);  // ... and the balance holds (bound: see the header)
  // Without the disturbances in the integral the balance fails by their integral: the test can fail.
  CHECK((dH - (integral - dist_only)).norm() > 100 * 1e-5);
}

TEST_CASE("each torque is zero when its switch is off and the sum is recorded", "[disturbances][simulation]") {
  for (const char* only : {"gravity_gradient", "residual_dipole", "aero_drag", "srp"}) {
    std::vector<std::string> sets = {"duration_s=60", "disturbances.gravity_gradient=false",
                                     "disturbances.residual_dipole=false", "disturbances.aero_drag=false",
                                     "disturbances.srp=false"};
    sets.push_back(std::string("disturbances.") + only + "=true");
    Collect c;
    run_simulation(scenario("case4000_env", sets), igrf(), c);
    INFO(only);
    for (const Sample& s : c.rows) {
      const std::string o = only;
      CHECK((o == "gravity_gradient") == (s.tau_gg_b.norm() > 0));
      CHECK((o == "residual_dipole") == (s.tau_rmd_b.norm() > 0));
      CHECK((o == "aero_drag") == (s.tau_aero_b.norm() > 0));
      if (o == "srp") CHECK((s.tau_srp_b.norm() > 0 || s.sun_fraction == 0));  // none in umbra
      else CHECK(s.tau_srp_b.norm() == 0);
    }
  }
  Collect none;
  run_simulation(scenario("case4000", {"duration_s=60"}), igrf(), none);
  for (const Sample& s : none.rows) {
    CHECK((s.tau_gg_b + s.tau_rmd_b + s.tau_aero_b + s.tau_srp_b).cwiseAbs().maxCoeff() == 0);
    CHECK(s.sun_fraction == 1);
  }
}

TEST_CASE("the scalar disturbance sum and parts give the bits of the models' Eigen statements", "[disturbances]") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const auto v3 = [&](double scale) -> Vec3 { return Vec3(n01(rng), n01(rng), n01(rng)) * scale; };
  long differing = 0, evaluations = 0, lit = 0, moving = 0;
  for (int body = 0; body < 200; ++body) {
    DisturbanceParams p;
    const int switches = body % 16;  // every combination, 12 or more bodies each
    p.gravity_gradient = switches & 1;
    p.residual_dipole = switches & 2;
    p.aero.enabled = switches & 4;
    p.srp = switches & 8;
    p.rmd.m_b = v3(0.5);
    p.aero.cd = 1.0 + 2.0 * u01(rng);
    const double spec = 0.5 * u01(rng), diff = 0.5 * u01(rng);
    p.faces = box_faces(Vec3(0.3 + u01(rng), 0.3 + u01(rng), 0.3 + u01(rng)), v3(0.05), 1.0 - spec - diff, spec, diff);
    Face tilted = p.faces[0];  // a face off the body axes
    tilted.normal_b = v3(1.0).normalized();
    tilted.cp_b = v3(0.4);
    p.faces.push_back(tilted);
    const DisturbanceTerms terms(p);
    Mat3 A;
    for (int i = 0; i < 9; ++i) A.data()[i] = n01(rng);
    const Mat3 J = A * A.transpose() * 50.0 + 300.0 * Mat3::Identity();
    for (int i = 0; i < 1000; ++i) {
      // every 50th: the body's axes along the Sun and the flow, so the box's cosines include exact zeros of
      // either sign (the axis' component against the dot product: both must skip the face)
      const bool on_axes = i % 50 == 1;
      DisturbanceEnvironment e;
      e.r_i = v3(1.0).normalized() * (6.7e6 + 1e6 * u01(rng));
      e.r_i_rate = v3(4.3e3);
      e.v_rel_i = i % 100 == 0 ? Vec3::Zero() : v3(4.3e3);
      e.density = 1e-10 * u01(rng);
      e.s_i = v3(1.0).normalized();
      e.pressure = i % 10 == 0 ? 0.0 : 4.56e-6 * u01(rng);
      if (on_axes) {
        e.s_i = Vec3(0.0, i % 100 == 1 ? 1.0 : -1.0, 0.0);
        e.v_rel_i = Vec3(-0.0, 0.0, -7.5e3);
      }
      const Quat q = on_axes ? Quat::Identity() : Quat(n01(rng), n01(rng), n01(rng), n01(rng)).normalized();
      const Vec3 b_b = v3(3e-5);
      const double dt = 0.1 * u01(rng);
      const Vec3 ref = disturbance_torques(p, J, q, b_b, e, dt).sum();
      const Quat q_to_b = q.conjugate();
      const double c[4] = {q_to_b.w(), q_to_b.x(), q_to_b.y(), q_to_b.z()};
      double sum[3];
      disturbance_torque_sum(terms, J, c, b_b.data(), e, dt, sum);
      DisturbanceParts parts;
      disturbance_torque_parts(terms, J, c, b_b.data(), e, dt, parts);
      const DisturbanceTorques each = disturbance_torques(p, J, q, b_b, e, dt);
      ++evaluations;
      if (std::memcmp(sum, ref.data(), sizeof sum) != 0 || std::memcmp(parts.gg, each.gg.data(), sizeof parts.gg) ||
          std::memcmp(parts.rmd, each.rmd.data(), sizeof parts.rmd) ||
          std::memcmp(parts.aero, each.aero.data(), sizeof parts.aero) ||
          std::memcmp(parts.srp, each.srp.data(), sizeof parts.srp))
        ++differing;
      if (each.srp.squaredNorm() > 0) ++lit;  // a face lit: a torque to compare, not only the switches' zeros
      if (each.aero.squaredNorm() > 0) ++moving;
    }
  }
  INFO(differing << " of " << evaluations << " evaluations differ in at least one bit");
  CHECK(differing == 0);
  CHECK(lit > 50000);  // half the bodies have each switch on; nearly every attitude lights a face
  CHECK(moving > 50000);
  // the gravity gradient's refusal of a position at the Earth's centre, as disturbance_torques gives it
  DisturbanceParams p;
  p.gravity_gradient = true;
  DisturbanceEnvironment at_centre;
  at_centre.r_i = Vec3::Zero();
  const double c[4] = {1, 0, 0, 0}, b_b[3] = {0, 0, 0};
  double sum[3];
  CHECK_THROWS_AS(disturbance_torque_sum(DisturbanceTerms(p), Mat3::Identity(), c, b_b, at_centre, 0.0, sum),
                  ConfigError);
  CHECK_THROWS_AS(disturbance_torques(p, Mat3::Identity(), Quat::Identity(), Vec3::Zero(), at_centre, 0.0),
                  ConfigError);
}
