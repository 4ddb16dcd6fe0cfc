// metrics.cpp — the summary metrics, sample by sample (see metrics.hpp).
#include "adcs/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "adcs/units.hpp"

namespace adcs {
namespace {
constexpr double hold_settle = 600;  // s after the first sample below 0.01 deg: the start of the "hold" metric
constexpr double exit_settle = 600;  // s after an exit from shadow left out of the sunlit pointing metric
const double deg1 = units::deg_to_rad(1.0), deg01 = units::deg_to_rad(0.1), deg001 = units::deg_to_rad(0.01);
// The percentile histogram: bins of 1e-4 in log10 from 1e-12 rad to 1 deg (every sample counted lies below 1 deg).
constexpr double hist_lo = 1e-12;
constexpr double hist_per_decade = 1e4;
const int hist_bins = static_cast<int>(std::ceil(std::log10(units::deg_to_rad(1.0) / hist_lo) * hist_per_decade)) + 1;
int hist_bin(double err) {
  if (!(err > hist_lo)) return 0;
  return std::min(hist_bins - 1, static_cast<int>(std::log10(err / hist_lo) * hist_per_decade));
}

/// The run of samples below `bound` that is still going on starts at `start` (-1: the last sample was above).
void track_below(double& start, double err, double bound, double t) {
  if (err >= bound) start = -1; else if (start < 0) start = t;
}
}  // namespace

RunMetrics::RunMetrics(double control_dt, double Omega_max, const Vec3& s_i0) : dt_(control_dt), Omega_max_(Omega_max) {
  for (int k = 0; k < 3; ++k) sum_.sun_i[k] = s_i0[k];
}

void RunMetrics::period_start(const Vec3& Omega_rw) {
  if (Omega_rw.cwiseAbs().maxCoeff() >= Omega_max_ * (1 - 1e-6)) ++saturated_periods_;
  if (last_.sun_fraction < 1) ++shadow_periods_;
  if (last_.sun_fraction <= 0) ++umbra_periods_;
}

void RunMetrics::add(const MetricsSample& s) {
  const double t = s.t, err = s.point_err;
  // pointing, every sample (the assignment's metrics)
  track_below(start_below_1_, err, deg1, t);
  track_below(start_below_01_, err, deg01, t);
  if (sum_.t_first_0p01deg < 0 && err < deg001) sum_.t_first_0p01deg = t;
  if (sum_.t_first_0p01deg >= 0) max_after_ = std::max(max_after_, err);
  if (sum_.t_first_0p01deg >= 0 && t >= sum_.t_first_0p01deg + hold_settle) max_hold_ = std::max(max_hold_, err);
  // pointing in sunlight
  const bool sunlit = s.sun_fraction >= 1;
  if (!sunlit && !in_shadow_) ++sum_.eclipses;
  if (sunlit && in_shadow_) last_exit_ = t;
  in_shadow_ = !sunlit;
  sum_.min_sun_fraction = std::min(sum_.min_sun_fraction, s.sun_fraction);
  if (sunlit && err < deg1) acquired_once_ = true;
  if (acquired_once_ && sunlit && last_.sun_fraction < 1 && have_last_) reacq_from_ = t;  // an exit from shadow
  if (sunlit && reacq_from_ >= 0 && err < deg1) {
    sum_.reacq_max = std::max(sum_.reacq_max, t - reacq_from_);
    reacq_from_ = -1;
  }
  if (!sunlit && reacq_from_ >= 0) {  // the arc ended first
    sum_.reacq_max = std::max(sum_.reacq_max, t - reacq_from_);
    reacq_from_ = -1;
  }
  if (sunlit) {
    if (err >= deg1) {
      hist_dirty_ = true;
    } else {
      if (hist_dirty_ || hist_.empty()) {
        hist_.assign(static_cast<std::size_t>(hist_bins), 0);
        hist_n_ = 0;
        hist_dirty_ = false;
      }
      std::uint64_t bits;
      std::memcpy(&bits, &err, sizeof bits);
      if (hist_last_bin_ < 0 || bits != hist_last_bits_) {
        hist_last_bits_ = bits;
        hist_last_bin_ = hist_bin(err);
      }
      ++hist_[static_cast<std::size_t>(hist_last_bin_)];
      ++hist_n_;
    }
    track_below(sunlit_below_1_, err, deg1, t);
    track_below(sunlit_below_01_, err, deg01, t);
    if (!reached_01_ && err < deg01) {
      reached_01_ = true;
      sum_.t_first_0p1deg_sunlit = t;
    }
    if (reached_01_ && t >= last_exit_ + exit_settle) {
      if (err >= deg01) sunlit_above_periods_ += 1;
      if (t >= sum_.t_first_0p1deg_sunlit + hold_settle)
        sum_.max_point_err_sunlit = std::max(sum_.max_point_err_sunlit, err);
    }
  }
  // actuators
  sum_.max_wheel_speed = std::max(sum_.max_wheel_speed, s.Omega_rw.cwiseAbs().maxCoeff());
  sum_.max_wheel_torque = std::max(sum_.max_wheel_torque, s.tau_rw_b.cwiseAbs().maxCoeff());
  sum_.max_dipole = std::max(sum_.max_dipole, s.m_mtq_b.cwiseAbs().maxCoeff());
  if (std::fabs(t - 6 * 3600.0) < 0.5 * dt_) sum_.wheel_speed_norm_6h = s.Omega_rw.norm();
  if (t > 6 * 3600.0 - 0.5 * dt_) sum_.wheel_speed_norm_max_after_6h = std::max(sum_.wheel_speed_norm_max_after_6h, s.Omega_rw.norm());
  if (std::fabs(t - 12 * 3600.0) < 0.5 * dt_) sum_.wheel_speed_norm_12h = s.Omega_rw.norm();
  // disturbances (none: their norms are 0 and the maxima, at least 0, stay what they are)
  if (s.disturbed) {
    sum_.max_dist_torque_gg = std::max(sum_.max_dist_torque_gg, s.tau_gg_b.norm());
    sum_.max_dist_torque_rmd = std::max(sum_.max_dist_torque_rmd, s.tau_rmd_b.norm());
    sum_.max_dist_torque_aero = std::max(sum_.max_dist_torque_aero, s.tau_aero_b.norm());
    sum_.max_dist_torque_srp = std::max(sum_.max_dist_torque_srp, s.tau_srp_b.norm());
    sum_.max_dist_torque =
        std::max(sum_.max_dist_torque, (s.tau_gg_b + s.tau_rmd_b + s.tau_aero_b + s.tau_srp_b).norm());
  }
  // modes
  if (have_last_ && s.mode != last_mode_) ++sum_.mode_changes;
  if (!have_last_) {
    detumbling_ = s.mode == 0;
    sum_.t_detumbled = detumbling_ ? -1 : 0;
  } else if (detumbling_ && s.mode != 0) {
    detumbling_ = false;
    sum_.t_detumbled = t;
  }
  last_mode_ = s.mode;
  last_.t = s.t;
  last_.point_err = s.point_err;
  last_.sun_fraction = s.sun_fraction;
  last_.Omega_rw = s.Omega_rw;
  have_last_ = true;
}

Summary RunMetrics::finish(long control_steps, double J_rw) {
  if (have_last_) {
    sum_.final_point_err = last_.point_err;
    sum_.wheel_speed_norm_end = last_.Omega_rw.norm();
    sum_.h_rw_norm_end = J_rw * last_.Omega_rw.norm();
  }
  if (reacq_from_ >= 0 && have_last_) sum_.reacq_max = std::max(sum_.reacq_max, last_.t - reacq_from_);
  if (!hist_dirty_ && hist_n_ > 0) {  // the 99th percentile: the upper edge of the bin that holds it
    const long rank = static_cast<long>(std::ceil(0.99 * static_cast<double>(hist_n_)));
    long seen = 0;
    for (int b = 0; b < hist_bins; ++b) {
      seen += hist_[static_cast<std::size_t>(b)];
      if (seen >= rank) {
        sum_.point_err_p99_sunlit = hist_lo * std::pow(10.0, (b + 1) / hist_per_decade);
        break;
      }
    }
  }
  sum_.t_acq_1deg = start_below_1_;
  sum_.t_acq_0p1deg = start_below_01_;
  sum_.t_acq_1deg_sunlit = sunlit_below_1_;
  sum_.t_acq_0p1deg_sunlit = sunlit_below_01_;
  sum_.max_point_err_after_acq = max_after_;
  sum_.max_point_err_hold = max_hold_;
  sum_.wheel_saturated_time = static_cast<double>(saturated_periods_) * dt_;
  sum_.shadow_time = static_cast<double>(shadow_periods_) * dt_;
  sum_.umbra_time = static_cast<double>(umbra_periods_) * dt_;
  sum_.sunlit_above_0p1deg_time = static_cast<double>(sunlit_above_periods_) * dt_;
  sum_.control_steps = control_steps;
  return sum_;
}

}  // namespace adcs
