// simulation.hpp — one run of Sun-acquisition mode: the plant (orbit, environment, gyrostat) integrated between
// control samples, the flight software (sensors -> controller -> commands, zero-order hold) at each sample.
//
// References: STYLE.md "One simulation step"; the assignment for the models and parameters.
// Per control sample t_k (STYLE.md): orbit -> GMST -> D_e_i -> r_e -> geodetic -> D_n_e -> IGRF b_n -> b_i;
//   ideal sensors; commands held to t_k+1; integrate (split exactly where a wheel reaches its speed limit);
//   renormalise q; check for NaN and quaternion-norm drift.
#pragma once
#include <csignal>
#include <string>

#include "adcs/actuators.hpp"
#include "adcs/attitude.hpp"
#include "adcs/controller.hpp"
#include "adcs/integrator.hpp"
#include "adcs/orbit.hpp"
#include "adcs/time.hpp"
#include "adcs/types.hpp"

namespace adcs {

class IgrfModel;

/// Everything a run needs, in SI.
struct Scenario {
  std::string name = "run";
  UtcCalendar epoch_utc;
  KeplerElements orbit;
  EulerZYX attitude0;                  // initial D_b_i as ZYX Euler angles
  Vec3 w0_b_bi = Vec3::Zero();         // rad/s
  Vec3 Omega0_rw = Vec3::Zero();       // rad/s
  Mat3 J_b = Mat3::Identity();         // kg m^2
  WheelParams wheels;
  MtqParams mtq;
  ControllerParams controller;
  IntegratorSettings integrator;
  double duration = 86400;             // s
  double control_dt = 0.1;             // s
  double output_dt = 1.0;              // s, a whole multiple of control_dt
};

/// One sample of the run; every value belongs to time t.
struct Sample {
  double t;              // s since the epoch
  OrbitState orbit;      // r_i, v_i, nu, M, E
  Vec4 q_b_i;            // scalar-first
  Vec3 w_b_bi;           // rad/s
  Vec3 s_b;              // unit
  double point_err;      // rad
  Vec3 tau_rw_b;         // N m, applied to the wheels (after limits), held from t
  Vec3 Omega_rw;         // rad/s
  double h_rw_norm;      // N m s
  Vec3 b_b;              // T
  Vec3 tau_mtq_b;        // N m, applied magnetorquer torque at t
  Vec3 m_mtq_b;          // A m^2, held from t
  EulerZYX euler_b_i;    // rad
  EulerZYX euler_b_e;    // rad
};

/// Receives the output samples (every output_dt).
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void on_sample(const Sample& s) = 0;
};

/// Metrics of a run, computed from every control sample.
struct Summary {
  double t_acq_1deg = -1;            // s, first time after which the error stays < 1 deg (-1: never)
  double t_acq_0p1deg = -1;          // s, same for 0.1 deg
  double t_first_0p01deg = -1;       // s, first time the error falls below 0.01 deg
  double max_point_err_after_acq = -1;  // rad, max error after t_first_0p01deg (-1: never reached)
  double max_point_err_hold = -1;    // rad, max error from t_first_0p01deg + 600 s on: the settled hold
  double final_point_err = 0;        // rad
  double max_wheel_speed = 0;        // rad/s, max over wheels and time of |Omega|
  double wheel_speed_norm_6h = -1;   // rad/s, |Omega| at t = 6 h (-1 when the run is shorter)
  double wheel_speed_norm_12h = -1;  // rad/s
  double wheel_speed_norm_end = 0;   // rad/s
  double wheel_saturated_time = 0;   // s, control periods that start with a wheel within 1e-6 of its speed limit
  double max_wheel_torque = 0;       // N m, max |tau_rw| per axis
  double max_dipole = 0;             // A m^2, max |m| per axis
  double h_rw_norm_end = 0;          // N m s
  double max_quat_norm_error = 0;    // | |q| - 1 | before renormalisation, max
  double max_speed_overshoot = 0;    // rad/s, largest |Omega| - Omega_max seen before projection (rounding-sized)
  double sun_i[3] = {0, 0, 0};       // the constant Sun vector
  long control_steps = 0;
  long steps = 0;                    // integrator internal steps
  long rhs_evals = 0;
  long restarts = 0;
  double wall_s = 0;
};

/// Progress report (fraction done in [0, 1]); may be null.
using ProgressFunction = void (*)(double fraction, double t, void* user);

struct RunOptions {
  ProgressFunction progress = nullptr;
  void* progress_user = nullptr;
  const volatile std::sig_atomic_t* stop = nullptr;  // set non-zero to stop the run (throws Interrupted)
};

/// Thrown when RunOptions::stop becomes non-zero.
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The run's Sun unit vector in ECI: the Almanac formula at the epoch, held constant (the assignment).
Vec3 sun_direction(const Scenario& sc);

/// Runs the scenario; samples go to `sink` every output_dt (t = 0 included, t = duration included).
/// `fsw` is the flight software; null flies the scenario's SunPointingController. Whatever it commands, the
/// plant clips the wheel torque to +-tau_max, holds a wheel at its speed limit and clips each coil to +-m_max.
/// Throws NumericalError (with t and the reason) on integrator failure, NaN or quaternion-norm drift.
Summary run_simulation(const Scenario& sc, const IgrfModel& igrf, SampleSink& sink, const RunOptions& opt = {},
                       AttitudeController* fsw = nullptr);

}  // namespace adcs
