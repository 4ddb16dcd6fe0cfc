// simulation.hpp — one run of Sun-acquisition mode: the plant (orbit, environment, gyrostat) integrated between
// control samples, the flight software (sensors -> controller -> commands, zero-order hold) at each sample.
//
// References: STYLE.md "One simulation step"; the assignment for the models and parameters.
// One control step t_k, each stage a piece of its own (simulation.cpp reads as this list):
//   1. environment (environment.hpp): orbit, Earth rotation, field, Sun, shadow — computed ahead, t only;
//   2. sensors (sensors.hpp): truth in, readings out; 3. flight software (controller.hpp): readings in, commands
//   out, held to t_k+1; 4. actuators (actuators.hpp): the hardware's limits; 5. plant (plant.hpp): integrate to
//   t_k+1, stopping exactly where a wheel reaches its speed limit; 6. record: renormalise q, check, metrics
//   (metrics.hpp), an output sample every output_dt.
#pragma once
#include <csignal>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "adcs/actuators.hpp"
#include "adcs/coil_model.hpp"
#include "adcs/wheel_model.hpp"
#include "adcs/attitude.hpp"
#include "adcs/controller.hpp"
#include "adcs/disturbances.hpp"
#include "adcs/environment.hpp"
#include "adcs/modes.hpp"
#include "adcs/sensor_suite.hpp"
#include "adcs/integrator.hpp"
#include "adcs/metrics.hpp"
#include "adcs/orbit.hpp"
#include "adcs/time.hpp"
#include "adcs/types.hpp"

namespace adcs {

class IgrfModel;

/// Everything a run needs, in SI.
struct Scenario {
  std::string name = "run";
  UtcCalendar epoch_utc;
  KeplerElements orbit;                // the two-body orbit (orbit_model two_body)
  OrbitModel orbit_model = OrbitModel::two_body;
  std::vector<std::string> tle;        // orbit_model sgp4: the TLE's two lines (a name line may come first)
  SunModel sun_model = SunModel::fixed_at_epoch;
  EclipseModel eclipse_model{};        // none
  DisturbanceParams disturbances;      // all off
  SensorSuiteParams sensors;           // ideal (sensor_suite.hpp)
  ModeParams modes;                    // off: the assignment's law alone
  std::uint64_t seed = 1;              // the noise sources' streams (random.hpp)
  EulerZYX attitude0;                  // initial D_b_i as ZYX Euler angles
  Vec3 w0_b_bi = Vec3::Zero();         // rad/s
  Vec3 Omega0_rw = Vec3::Zero();       // rad/s
  Mat3 J_b = Mat3::Identity();         // kg m^2
  WheelParams wheels;
  WheelImperfections wheel_imperfections;  // ideal (wheel_model.hpp)
  MtqParams mtq;
  CoilImperfections coil_imperfections;    // ideal (coil_model.hpp)
  ControllerParams controller;
  IntegratorSettings integrator;
  double duration = 86400;             // s
  double control_dt = 0.1;             // s
  double output_dt = 1.0;              // s, a whole multiple of control_dt
  double env_interval = 0;             // s, environment_interval_s: exact environment samples this far apart, the
                                       //   control samples between them interpolated (0: every sample exact)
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
  Vec3 s_i;              // unit, Earth -> Sun, inertial
  double sun_fraction;   // shadow function (1 sunlit)
  Vec3 tau_gg_b, tau_rmd_b, tau_aero_b, tau_srp_b;  // N m, disturbance torques at t (zero when off)
  // what the flight software saw, and its mode
  Vec3 meas_s_b;         // unit (zero when not valid)
  bool sun_valid;
  Vec3 meas_w_b_bi;      // rad/s
  Vec3 meas_b_b;         // T
  int mode;              // modes.hpp legend; -1 for a controller without modes
};

/// Receives the output samples (every output_dt).
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void on_sample(const Sample& s) = 0;
  /// What the sink reads (asked once a run): the whole Sample (the default), or its light part only: every
  /// field but the orbit (r_i, v_i and the anomalies) and the two sets of Euler angles, which are NaN then.
  /// Those cost an output row the osculating elements' and the angles' transcendental functions, and the
  /// interpolated environment its orbit and frame (a campaign's envelope reads the pointing error and the
  /// wheel speeds alone). The other fields are the same bits either way.
  enum class Content { full, light };
  virtual Content content() const { return Content::full; }
};

/// Progress report (fraction done in [0, 1]); may be null.
using ProgressFunction = void (*)(double fraction, double t, void* user);

struct RunOptions {
  ProgressFunction progress = nullptr;
  void* progress_user = nullptr;
  const volatile std::sig_atomic_t* stop = nullptr;  // set non-zero to stop the run (throws Interrupted)
  /// Compute the environment ahead on a second thread (the default: a standalone run uses two cores); false
  /// computes it inline, block by block, with the same values bit for bit (a campaign's workers, one core each).
  bool environment_ahead = true;
};

/// Thrown when RunOptions::stop becomes non-zero.
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The run's Sun unit vector in ECI at the epoch: the Almanac formula (the assignment holds it constant).
Vec3 sun_direction(const Scenario& sc);
/// The environment's settings of a scenario.
EnvironmentSettings environment_settings(const Scenario& sc);

/// Runs the scenario; samples go to `sink` every output_dt (t = 0 included, t = duration included).
/// `fsw` is the flight software; null flies the scenario's SunPointingController. Whatever it commands, the
/// plant clips the wheel torque to +-tau_max, holds a wheel at its speed limit and clips each coil to +-m_max.
/// Throws NumericalError (with t and the reason) on integrator failure, NaN or quaternion-norm drift.
Summary run_simulation(const Scenario& sc, const IgrfModel& igrf, SampleSink& sink, const RunOptions& opt = {},
                       AttitudeController* fsw = nullptr);

/// The thread's treatment of subnormal numbers while it lives, the previous one restored after. flush: to zero
/// (FTZ and DAZ), the mode a run's arithmetic is defined in: run_simulation holds one, a caller of RunLoop holds
/// one around its runs. keep: the usual arithmetic, inside a flush's scope (a campaign's worker reads its cases'
/// configs and writes their results so, as outside a run).
class SubnormalMode {
 public:
  enum Mode { flush, keep };
  explicit SubnormalMode(Mode m);
  ~SubnormalMode();
  SubnormalMode(const SubnormalMode&) = delete;
  SubnormalMode& operator=(const SubnormalMode&) = delete;

 private:
  unsigned saved_ = 0;
};

/// run_simulation's loop a control step at a time, so that a campaign's worker can advance several runs in lockstep
/// (advance_lanes): `RunLoop r(...); while (r.sample()) r.advance(); return r.finish();` is run_simulation, bit
/// for bit. The caller holds a SubnormalMode(flush) over the loop's life (construction included).
class RunLoop {
 public:
  RunLoop(const Scenario& sc, const IgrfModel& igrf, SampleSink& sink, const RunOptions& opt = {},
          AttitudeController* fsw = nullptr);
  ~RunLoop();
  RunLoop(const RunLoop&) = delete;
  RunLoop& operator=(const RunLoop&) = delete;
  /// Control sample k (from 0): environment, sensors, flight software, the actuators' limits, the plant's held
  /// inputs, metrics and the output row. false at the last sample (t = duration): then finish().
  bool sample();
  /// sample() in stages, for a driver of several runs that does each stage of every run before the next stage,
  /// so that the CPU overlaps the runs' short chains of square roots and divisions (a campaign group's case:
  /// -10 % of CPU): sense() the environment sample and the state's quaternion renormalised (it may throw, as
  /// sample() does); attitude() its direction cosine matrix; sun() the true Sun direction in the body (neither
  /// throws); act() the rest, with sample()'s result. The same operations as sample(), in its order.
  void sense();
  void attitude();
  void sun();
  bool act();
  /// The plant from sample k to k + 1 (after sample() returned true).
  void advance();
  /// advance() of n runs (n <= max_plant_lanes), after sample() of each returned true: those whose plants are in
  /// their common period at the same instants (Plant::advance_lanes) have their RK4 steps run together, one run
  /// per SIMD lane, with each run's bits (advanced[i]); call advance() of each of the others (so that a failure
  /// belongs to its run). Returns how many were advanced.
  static int advance_lanes(RunLoop* const r[], int n, bool advanced[]);
  Summary finish();

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace adcs
