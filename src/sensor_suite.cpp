// sensor_suite.cpp — the realistic defaults (see sensor_suite.hpp for every number's source).
#include "adcs/sensor_suite.hpp"

#include <cmath>

#include "adcs/units.hpp"

namespace adcs {

void SensorSuiteParams::validate() const {
  sun.validate("sensors.sun");
  gyro.validate("sensors.gyro");
  magnetometer.validate("sensors.magnetometer");
  tachometer.validate("sensors.tachometer");
}

SensorSuiteParams realistic_sensor_suite() {
  using namespace units;
  namespace d = realistic_defaults;
  auto v3 = [](const double (&a)[3], double unit) { return Vec3(a[0] * unit, a[1] * unit, a[2] * unit); };
  SensorSuiteParams s;
  s.model = SensorModel::realistic;
  s.sun.css = standard_css_set(deg_to_rad(d::css_fov_deg), d::css_noise, d::css_scale);  // [3]
  s.sun.min_lit = d::min_lit;
  s.sun.lit_threshold = d::lit_threshold;
  s.sun.fine = d::fine;  // [4]
  s.sun.fine_fov_half_angle = deg_to_rad(d::fine_fov_deg);
  s.sun.fine_noise_sigma = deg_to_rad(d::fine_noise_deg);
  s.gyro.arw = d::arw_deg_rt_h * deg_rt_h;  // [1]
  s.gyro.rrw = d::rrw_deg_h_rt_h * deg_h_rt_h;
  s.gyro.bias0 = v3(d::gyro_bias_deg_h, deg_h);
  s.gyro.scale_error = v3(d::gyro_scale_error_ppm, 1e-6);
  s.gyro.quantum = deg_to_rad(d::gyro_quantum_deg_s);
  s.magnetometer.noise_sigma = d::mag_noise_nT * nT;  // [2]
  s.magnetometer.bias = v3(d::mag_bias_nT, nT);
  s.magnetometer.scale_error = v3(d::mag_scale_error, 1.0);
  s.magnetometer.misalignment = v3(d::mag_misalignment_deg, deg);
  s.magnetometer.coupling = v3(d::mag_coupling_diag_nT_per_Am2, nT).asDiagonal();
  s.magnetometer.duty_off_fraction = d::mag_duty_off_fraction;
  s.tachometer.noise_sigma = rpm_to_rad_s(d::tach_noise_rpm);  // assumed
  s.tachometer.quantum = rpm_to_rad_s(d::tach_quantum_rpm);
  return s;
}

SensorSuite::SensorSuite(const SensorSuiteParams& p, std::uint64_t seed, double dt)
    : p_(p), dt_(dt), gyro_(p.gyro), sun_rng_(seed, "sun_sensor"), gyro_rng_(seed, "gyro"),
      mag_rng_(seed, "magnetometer"), tach_rng_(seed, "tachometer") {
  p_.validate();
  sun_cos_fov_ = fov_cosines(p_.sun);
}

SensorReadings SensorSuite::read(const SensorTruth& x) {
  SensorReadings y;
  y.t = x.t;
  const SunSensorOutput sun = measure_sun(p_.sun, sun_cos_fov_, x.s_b, x.sun_fraction, sun_rng_);
  y.sun_valid = sun.valid;
  y.sun_light = sun.n_lit > 0 || sun.from_fine;
  y.s_b = sun.valid ? sun.s_b : Vec3::Zero();
  y.w_b_bi = gyro_.measure(x.w_b_bi, dt_, gyro_rng_);
  y.b_b = measure_field(p_.magnetometer, x.b_b, dipole_at_measurement(p_.magnetometer, x.m_mtq_b), mag_rng_);
  y.Omega_rw = measure_wheel_speeds(p_.tachometer, x.Omega_rw, tach_rng_);
  return y;
}

}  // namespace adcs
