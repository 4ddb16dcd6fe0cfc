// metrics.hpp — the summary metrics of a run, accumulated from every control sample (STYLE.md step 6).
//
// References: the assignment (acquisition to 1 deg, hold below 0.01 deg, wheel speeds at 6 h and 24 h); the
//   environment issue (time in shadow, eclipses, the largest disturbance torque, pointing in sunlight).
// Conventions: SI inside (rad, rad/s, N m, A m^2, s); the JSON summary (config.hpp) converts at the edge.
//   "For good" = from that sample to the end of the run. A sample is "sunlit" when the shadow function is 1.
//   -1 marks a metric that never happened (an acquisition never reached, a time beyond the run).
#pragma once
#include <cstdint>
#include <vector>

#include "adcs/types.hpp"

namespace adcs {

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
  double wheel_speed_norm_max_after_6h = -1;  // rad/s, the largest |Omega| from t = 6 h on (-1 when shorter)
  double wheel_speed_norm_12h = -1;  // rad/s
  double wheel_speed_norm_end = 0;   // rad/s
  double wheel_saturated_time = 0;   // s, control periods that start with a wheel within 1e-6 of its speed limit
  double max_wheel_torque = 0;       // N m, max |tau_rw| per axis
  double max_dipole = 0;             // A m^2, max |m| per axis
  double h_rw_norm_end = 0;          // N m s
  double max_quat_norm_error = 0;    // | |q| - 1 | before renormalisation, max
  double max_speed_overshoot = 0;    // rad/s, largest |Omega| - Omega_max seen before projection (rounding-sized)
  double sun_i[3] = {0, 0, 0};       // the Sun vector at t = 0 (the constant one of the assignment)
  // The environment (all zero / -1 / 1 with the assignment's defaults: no eclipse, no disturbance).
  double shadow_time = 0;            // s, control periods that start with the shadow function < 1
  double umbra_time = 0;             // s, control periods that start in umbra (shadow function 0)
  long eclipses = 0;                 // entries into shadow (a run starting in shadow counts one)
  double min_sun_fraction = 1;       // smallest shadow function seen
  double t_acq_1deg_sunlit = -1;     // s, like t_acq_1deg counting sunlit samples only (shadow samples skipped)
  double t_acq_0p1deg_sunlit = -1;   // s, same for 0.1 deg
  double t_first_0p1deg_sunlit = -1; // s, the first sunlit sample below 0.1 deg
  double sunlit_above_0p1deg_time = 0;  // s, control periods from t_first_0p1deg_sunlit on that start sunlit, at
                                     //   or above 0.1 deg, and not within 600 s of an exit from shadow
  double max_point_err_sunlit = -1;  // rad, max error in sunlight from 600 s after t_first_0p1deg_sunlit on,
                                     //   leaving out the 600 s after each exit from shadow (-1: never)
  double t_detumbled = -1;           // s, the end of DETUMBLE (0: the run does not start in it; -1: never left)
  double point_err_p99_sunlit = -1;  // rad, 99th percentile of the error over the sunlit samples from
                                     //   t_acq_1deg_sunlit on (a histogram: 1e-4 relative resolution)
  double reacq_max = -1;             // s, longest time from an exit from shadow to an error below 1 deg, over the
                                     //   exits after the first sunlit sample below 1 deg (an arc that ends first
                                     //   counts its length; -1: no such exit)
  long mode_changes = 0;
  double max_dist_torque = 0;        // N m, max |tau_dist| (the sum of the disturbance torques)
  double max_dist_torque_gg = 0, max_dist_torque_rmd = 0, max_dist_torque_aero = 0, max_dist_torque_srp = 0;
  long control_steps = 0;
  long steps = 0;                    // integrator internal steps
  long rhs_evals = 0;
  long restarts = 0;
  double wall_s = 0;
};

/// What the metrics need from one control sample (truth: the plant's state and the applied commands).
struct MetricsSample {
  double t;              // s
  double point_err;      // rad, true angle between +X and the Sun
  Vec3 Omega_rw;         // rad/s
  Vec3 tau_rw_b;         // N m, applied to the wheels
  Vec3 m_mtq_b;          // A m^2, applied
  double sun_fraction;   // shadow function at t
  int mode;              // the flight software's mode after this sample's step (-1: none)
  Vec3 tau_gg_b, tau_rmd_b, tau_aero_b, tau_srp_b;  // N m, each disturbance at t
  bool disturbed = true;  // false: the four are zero (a run without disturbance torques), their maxima stay 0
};

/// Accumulates the metrics sample by sample; summary() gives them at the end.
class RunMetrics {
 public:
  RunMetrics(double control_dt, double Omega_max, const Vec3& s_i0);
  void add(const MetricsSample& s);
  /// A control period starts at t with these wheel speeds (counts the periods at the speed limit).
  void period_start(const Vec3& Omega_rw);
  void quat_norm_error(double e) { sum_.max_quat_norm_error = e > sum_.max_quat_norm_error ? e : sum_.max_quat_norm_error; }
  void speed_overshoot(double over) {
    sum_.max_speed_overshoot = over > sum_.max_speed_overshoot ? over : sum_.max_speed_overshoot;
  }
  /// The last sample (t = duration) was added: fills the end-of-run values and returns the summary.
  Summary finish(long control_steps, double J_rw);

 private:
  double dt_, Omega_max_;
  Summary sum_;
  struct Last {  // what the next sample and the end read of the last one
    double t = 0, point_err = 0, sun_fraction = 0;
    Vec3 Omega_rw = Vec3::Zero();
  } last_;
  bool have_last_ = false;
  double start_below_1_ = 0, start_below_01_ = 0;  // start of the current run below the bound (-1: above)
  double sunlit_below_1_ = -1, sunlit_below_01_ = -1;
  double max_after_ = -1, max_hold_ = -1;
  long saturated_periods_ = 0, shadow_periods_ = 0, umbra_periods_ = 0, sunlit_above_periods_ = 0;
  bool in_shadow_ = false;
  double last_exit_ = -1e300;  // s, the latest exit from shadow
  bool reached_01_ = false;
  // percentiles of the sunlit error from the last sunlit sample at or above 1 deg on: log-spaced bins
  std::vector<long> hist_;
  long hist_n_ = 0;
  // The last error binned and its bin: a held attitude repeats the error's bits for many samples in a row, and
  // the bin is a pure function of them (its log10 is the dearest part of add()).
  std::uint64_t hist_last_bits_ = 0;
  int hist_last_bin_ = -1;  // -1: none yet
  bool hist_dirty_ = false;
  // re-acquisition after an exit from shadow
  double reacq_from_ = -1;  // s, the exit being timed (-1: none)
  bool acquired_once_ = false;  // a sunlit sample below 1 deg was seen: exits from shadow count from then on
  int last_mode_ = -2;
  bool detumbling_ = false;
};

}  // namespace adcs
