// sensor_suite.hpp — the sensors the flight software reads, as one set of parameters: ideal (the assignment's,
//   sensors.hpp) or realistic (sun_sensors.hpp, gyro.hpp, magnetometer.hpp, tachometer.hpp), and the realistic
//   defaults taken from real parts' datasheets.
//
// References (the defaults of realistic_sensor_suite()):
//   [1] Xsens MTi-1 series (MEMS IMU), gyroscope: noise density 0.007 deg/s/sqrt(Hz), "zero offset (bias)
//       instability" 10 deg/h (the table "Characteristics of IMU Xsens MTi-1 sensors" quoted in Trans. Aerospace
//       Research, doi 10.2478/tar-2023-0022, from the datasheet). N = 0.007 deg/s/sqrt(Hz) = 0.007 * 60
//       deg/sqrt(h) = 0.42 deg/sqrt(h). The datasheet gives no rate random walk: K is set so that the +1/2 slope
//       K sqrt(tau/3) reaches the bias instability B at tau_B = 1000 s, K = B sqrt(3/tau_B) = 10 deg/h *
//       sqrt(3/1000 s) * 60 sqrt(s)/sqrt(h) = 32.86, rounded to 32.9 deg/h/sqrt(h) (an assumption: a pure random walk standing in
//       for the flicker floor over the attitude loop's time scales). The device outputs floating-point rates:
//       no quantisation (quantum 0). Turn-on bias (10, -7, 5) deg/h and scale errors (1000, -800, 600) ppm:
//       assumed residuals after calibration, of the order of B and of its 0.1 % non-linearity.
//   [2] Honeywell HMR2300 (AMR magnetometer): resolution < 70 microgauss (7 nT, taken as the 1-sigma noise),
//       accuracy < 0.5 % of full scale (2 gauss: 1000 nT) over +-1 gauss. Bias (200, -150, 100) nT, scale errors
//       (0.2, -0.1, 0.15) % and misalignment 0.1 deg per axis: assumed residuals inside that accuracy.
//       Coil coupling: a point dipole 0.4 m from the sensor along body Y, B = mu0/(4 pi r^3) (3 (m.y) y - m),
//       i.e. 1562.5 nT per A m^2 times diag(-1, 2, -1) (closed form, not a datasheet); duty cycle: coils off for
//       the first 10 % of each control period, the magnetometer read then.
//   [3] Bradford Space Cosine Sun Sensor (CoSS): cosine detector, 160 deg full-cone field of view (80 deg
//       half-angle), "typically eight to twelve per platform": the 12-detector standard_css_set(). Noise 1 % of
//       the normalised output (assumed; the 1-2 %).
//   [4] NewSpace Systems NFSS-411 fine Sun sensor: field of view 140 deg (70 deg half-angle), accuracy 0.1 deg
//       (taken as the RMS of the total angle error, 0.1/sqrt 2 = 0.0707 deg per axis); 5 Hz update.
//   Tachometers: noise 0.05 rpm, quantum 0.1 rpm per count (assumed; no part cited).
// Conventions: SI inside (see each model's header); the config's keys carry user units (src/config/sensors.cpp,
//   schema/sensors.schema.json). The noise streams are named "sun_sensor", "gyro", "magnetometer", "tachometer"
//   (RandomStream(seed, name)): one per source, owned by the caller.
#pragma once
#include <string>

#include <cstdint>

#include "adcs/gyro.hpp"
#include "adcs/random.hpp"
#include "adcs/sensors.hpp"
#include "adcs/magnetometer.hpp"
#include "adcs/sun_sensors.hpp"
#include "adcs/tachometer.hpp"

namespace adcs {

enum class SensorModel { ideal, realistic };

/// The realistic defaults in the config's user units (the references above): realistic_sensor_suite() and the
/// config reader's defaults are both built from these, so that the JSON defaults are these exact numbers.
namespace realistic_defaults {
inline constexpr double css_fov_deg = 80, css_noise = 0.01, css_scale = 1;       // [3]
inline constexpr int min_lit = 3;
inline constexpr double lit_threshold = 0;
inline constexpr bool fine = true;
inline constexpr double fine_fov_deg = 70, fine_noise_deg = 0.0707;              // [4]: 0.1 / sqrt 2, rounded
inline constexpr double arw_deg_rt_h = 0.42, rrw_deg_h_rt_h = 32.9;              // [1]: 32.86 rounded
inline constexpr double gyro_bias_deg_h[3] = {10, -7, 5}, gyro_scale_error_ppm[3] = {1000, -800, 600};
inline constexpr double gyro_quantum_deg_s = 0;
inline constexpr double mag_noise_nT = 7, mag_bias_nT[3] = {200, -150, 100};    // [2]
inline constexpr double mag_scale_error[3] = {0.002, -0.001, 0.0015}, mag_misalignment_deg[3] = {0.1, 0.1, 0.1};
inline constexpr double mag_coupling_diag_nT_per_Am2[3] = {-1562.5, 3125, -1562.5};  // 1e-7/0.4^3 (-1, 2, -1)
inline constexpr double mag_duty_off_fraction = 0.1;
inline constexpr double tach_noise_rpm = 0.05, tach_quantum_rpm = 0.1;
}  // namespace realistic_defaults

struct SensorSuiteParams {
  SensorModel model = SensorModel::ideal;  // sensors.model: "ideal" (default: sensors.hpp) or "realistic"
  SunSensorParams sun;                     // sensors.sun
  GyroParams gyro;                         // sensors.gyro
  MagnetometerParams magnetometer;         // sensors.magnetometer
  TachometerParams tachometer;             // sensors.tachometer
  /// Validates every model's parameters (ConfigError naming the key path under "sensors.").
  void validate() const;
};

/// The realistic suite of the references above (model = realistic).
SensorSuiteParams realistic_sensor_suite();

/// The truth the sensors see at a control sample (STYLE.md step 2).
struct SensorTruth {
  double t;            // s
  Vec3 s_b;            // unit, the true Sun direction, body frame
  double sun_fraction; // shadow function
  Vec3 w_b_bi;         // rad/s
  Vec3 b_b;            // T, the geomagnetic field at the spacecraft
  Vec3 Omega_rw;       // rad/s
  Vec3 m_mtq_b;        // A m^2, the coils' dipole held from the previous period (their field at the magnetometer)
};

/// The sensors of a run: ideal (sensors.hpp, the assignment) or the realistic models, each drawing from its own
/// stream (seed, "sun_sensor" / "gyro" / "magnetometer" / "tachometer"); the gyro keeps its bias walk.
class SensorSuite {
 public:
  SensorSuite(const SensorSuiteParams& p, std::uint64_t seed, double dt);
  SensorReadings read(const SensorTruth& truth);

 private:
  SensorSuiteParams p_;
  std::vector<double> sun_cos_fov_;  // fov_cosines(p_.sun), once
  double dt_;
  Gyro gyro_;
  RandomStream sun_rng_, gyro_rng_, mag_rng_, tach_rng_;
};

}  // namespace adcs
