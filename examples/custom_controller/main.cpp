// main.cpp — fly your own flight software through the sunsim plant: a plain PD law on the Sun vector,
// implemented as an adcs::AttitudeController and run by adcs::run_simulation.
//
// The law (SI): e = x_hat x s_b (sin of the pointing error times its axis), u = kp e - kd w_b_bi (the body
// torque asked for), tau_rw = -u (the body feels minus the wheel torque), magnetorquers off. Unlike the built-in
// SunPointingController it has no rate limit and no momentum unloading. The plant clips the wheel torque and
// holds a wheel at its speed limit whatever the law commands.
//
// Usage: custom_controller                      a scenario built in code (30 min)
//        custom_controller CONFIG [KEY=VALUE...] a sunsim run config (its controller section is ignored),
//                                               with --set-style overrides, e.g. duration_s=600
// The IGRF tables are those installed with the library (adcs_DATA_DIR), or $SUNSIM_DATA_DIR when set.
#include <adcs/config.hpp>
#include <adcs/controller.hpp>
#include <adcs/igrf.hpp>
#include <adcs/simulation.hpp>
#include <adcs/units.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

namespace {

class SunPd final : public adcs::AttitudeController {
 public:
  SunPd(double kp, double kd) : kp_(kp), kd_(kd) {}
  adcs::Commands step(const adcs::SensorReadings& y) override {
    const adcs::Vec3 e = adcs::Vec3::UnitX().cross(y.s_b);
    adcs::Commands c;
    c.u_b = kp_ * e - kd_ * y.w_b_bi;
    c.tau_rw_b = -c.u_b;
    c.m_mtq_b.setZero();
    c.tau_mtq_b.setZero();
    c.point_err = adcs::pointing_error(y.s_b);
    ++steps_;
    return c;
  }
  long steps() const { return steps_; }

 private:
  double kp_;    // N m / rad
  double kd_;    // N m s / rad
  long steps_ = 0;  // the controller's own memory: samples seen
};

/// Keeps the last output sample.
class LastSample final : public adcs::SampleSink {
 public:
  void on_sample(const adcs::Sample& s) override {
    last = s;
    ++count;
  }
  adcs::Sample last{};
  long count = 0;
};

adcs::Scenario scenario_in_code() {
  using adcs::units::deg_to_rad;
  adcs::Scenario sc;
  sc.name = "custom_pd";
  sc.epoch_utc = {2022, 6, 4, 11, 0, 0.0};
  sc.orbit.a = 7130.092e3;
  sc.orbit.e = 0.001111;
  sc.orbit.i = deg_to_rad(98.405);
  sc.orbit.raan = deg_to_rad(230.327);
  sc.orbit.argp = deg_to_rad(90.0);
  sc.orbit.anomaly = deg_to_rad(305.0);
  sc.orbit.kind = adcs::AnomalyKind::mean;
  sc.attitude0 = {deg_to_rad(120.0), deg_to_rad(20.0), 0.0};  // yaw, pitch, roll
  sc.w0_b_bi = adcs::Vec3(0.001, -0.002, 0.003);               // rad/s
  sc.J_b << 310.0, 1.11, 1.01, 1.11, 360.0, -0.35, 1.01, -0.35, 530.7;
  sc.wheels.J_rw = 0.01911;
  sc.wheels.tau_max = 0.075;
  sc.wheels.Omega_max = adcs::units::rpm_to_rad_s(4000);
  sc.duration = 1800;
  sc.control_dt = 0.1;
  sc.output_dt = 10;
  return sc;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const char* env = std::getenv("SUNSIM_DATA_DIR");
    const std::string data_dir = env && *env ? env : ADCS_DATA_DIR;
    adcs::Scenario sc;
    std::string igrf_path = data_dir + "/igrf13coeffs.txt";
    if (argc > 1) {
      const std::vector<std::string> overrides(argv + 2, argv + argc);
      const adcs::RunConfig rc = adcs::load_run_config(argv[1], overrides, data_dir);
      sc = rc.scenario;
      igrf_path = rc.igrf_coeffs;
    } else {
      sc = scenario_in_code();
    }
    const adcs::IgrfModel igrf = adcs::IgrfModel::load(igrf_path);
    SunPd fsw(0.05, 9.0);  // N m/rad, N m s/rad: about critically damped for J ~ 400 kg m^2
    LastSample sink;
    const adcs::Summary s = adcs::run_simulation(sc, igrf, sink, {}, &fsw);

    using adcs::units::rad_s_to_rpm;
    using adcs::units::rad_to_deg;
    std::printf("custom_controller: %s, %.0f s simulated with a PD law on the Sun vector\n", sc.name.c_str(),
                sc.duration);
    std::printf("  controller steps     %ld (output samples %ld)\n", fsw.steps(), sink.count);
    std::printf("  t_acq_1deg_s         %.1f\n", s.t_acq_1deg);
    std::printf("  final_point_err_deg  %.3e\n", rad_to_deg(s.final_point_err));
    std::printf("  max_wheel_rpm        %.1f (limit %.0f)\n", rad_s_to_rpm(s.max_wheel_speed),
                rad_s_to_rpm(sc.wheels.Omega_max));
    std::printf("  wall_s               %.3f\n", s.wall_s);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "custom_controller: %s\n", e.what());
    return 1;
  }
}
