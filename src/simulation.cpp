// simulation.cpp — the run loop (see simulation.hpp and STYLE.md "One simulation step").
#include "adcs/simulation.hpp"

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include <algorithm>
#include <chrono>
#include <future>
#include <vector>
#include <cmath>
#include <limits>
#include <sstream>

#include "adcs/attitude.hpp"
#include "adcs/dynamics.hpp"
#include "adcs/error.hpp"
#include "adcs/frames.hpp"
#include "adcs/geodesy.hpp"
#include "adcs/igrf.hpp"
#include "adcs/sensors.hpp"
#include "adcs/sun.hpp"
#include "adcs/units.hpp"

namespace adcs {
namespace {

constexpr double hold_settle = 600;  // s after the first sample below 0.01 deg: the start of the "hold" metric

/// Flush subnormal numbers to zero in this thread while a run lasts. The unloading makes the wheel speeds decay
/// exponentially for ever (1e-27 RPM after a day); after a few days they would reach the subnormal range, where
/// x86 arithmetic is ~100x slower (a 30-day run took 110 s instead of 27 s). A value below 2.2e-308 is zero for
/// any physical purpose here. The previous mode is restored when the run ends.
class FlushSubnormals {
 public:
#if defined(__SSE2__)
  FlushSubnormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040); }  // FTZ (bit 15) and DAZ (bit 6)
  ~FlushSubnormals() { _mm_setcsr(saved_); }

 private:
  unsigned saved_;
#endif
};

struct Plant {
  BodyParams body;
  HeldInputs u;
};

void plant_rhs(double t, const double* x, double* xdot, void* user) {
  const auto* p = static_cast<const Plant*>(user);
  gyrostat_rhs(p->body, p->u, t, x, xdot);
}

std::string at(double t) {
  std::ostringstream os;
  os.precision(10);
  os << "t = " << t << " s";
  return os.str();
}

/// Environment at one instant: orbit, Earth rotation, field (SI, inertial) [STYLE.md step 1].
struct Environment {
  OrbitState orbit;
  Mat3 D_e_i;
  Vec3 b_i;  // T
};

Environment environment_at(double t, const TwoBodyOrbit& orbit, const JulianDate& jd0, const IgrfModel& igrf) {
  Environment env;
  env.orbit = orbit.at(t);
  const JulianDate jd = jd_add_seconds(jd0, t);
  env.D_e_i = dcm_pef_from_teme(jd_to_gmst(jd));
  const Vec3 r_e = env.D_e_i * env.orbit.r_i;
  const Geodetic g = ecef_to_geodetic(r_e);
  // The sines and cosines once for IGRF and D_n_e; the longitude's straight from r_e (no trigonometry).
  const double sl = std::sin(g.lat), cl = std::cos(g.lat);
  const double p = std::hypot(r_e.x(), r_e.y());
  const double so = p > 0 ? r_e.y() / p : 0.0, co = p > 0 ? r_e.x() / p : 1.0;
  const Vec3 b_n_nT = igrf.field_ned_nT(decimal_year(jd), sl, cl, so, co, g.h);
  const Mat3 D_n_e = dcm_ned_from_ecef(sl, cl, so, co);
  env.b_i = env.D_e_i.transpose() * (D_n_e.transpose() * (b_n_nT * units::nT));
  return env;
}

/// The environment at every control sample, computed ahead, a block at a time, on a second thread. It depends on
/// t only (the orbit is analytic and the field is taken in the inertial frame), never on the attitude, so it can
/// run ahead of the integration; the values are those of environment_at(), bit for bit.
class EnvironmentStream {
 public:
  static constexpr long block = 4096;
  EnvironmentStream(const TwoBodyOrbit& orbit, const JulianDate& jd0, const IgrfModel& igrf, double dt, long n)
      : orbit_(orbit), jd0_(jd0), igrf_(igrf), dt_(dt), n_(n) {
    cur_ = compute(0);
    if (n_ >= block) next_ = std::async(std::launch::async, &EnvironmentStream::compute, this, 1);
  }
  ~EnvironmentStream() {
    if (next_.valid()) next_.wait();
  }
  /// Sample k; k must not decrease between calls.
  const Environment& at(long k) {
    const long b = k / block;
    while (b > cur_block_) {
      cur_ = next_.get();  // rethrows what the worker threw
      ++cur_block_;
      if ((cur_block_ + 1) * block <= n_)
        next_ = std::async(std::launch::async, &EnvironmentStream::compute, this, cur_block_ + 1);
    }
    return cur_[static_cast<std::size_t>(k - b * block)];
  }

 private:
  std::vector<Environment> compute(long b) const {
    std::vector<Environment> out;
    const long k0 = b * block, k1 = std::min(n_ + 1, k0 + block);
    out.reserve(static_cast<std::size_t>(k1 - k0));
    for (long k = k0; k < k1; ++k) out.push_back(environment_at(static_cast<double>(k) * dt_, orbit_, jd0_, igrf_));
    return out;
  }
  const TwoBodyOrbit& orbit_;
  JulianDate jd0_;
  const IgrfModel& igrf_;
  double dt_;
  long n_;
  long cur_block_ = 0;
  std::vector<Environment> cur_;
  std::future<std::vector<Environment>> next_;
};

/// Wheels at their limit whose acceleration (with the other clamps in place) would push them further.
int clamp_pattern(const Plant& plant, const WheelParams& wp, double t, const double* x) {
  bool any_at_limit = false;
  for (int k = 0; k < 3; ++k) any_at_limit |= std::fabs(x[7 + k]) >= wp.Omega_max;
  if (!any_at_limit) return 0;  // the common case costs no right-hand side
  HeldInputs u = plant.u;
  u.clamp_mask = 0;
  for (int pass = 0; pass < 3; ++pass) {
    double xdot[state_size];
    gyrostat_rhs(plant.body, u, t, x, xdot);
    int mask = u.clamp_mask;
    for (int k = 0; k < 3; ++k) {
      const double Om = x[7 + k];
      if ((Om >= wp.Omega_max && xdot[7 + k] > 0) || (Om <= -wp.Omega_max && xdot[7 + k] < 0)) mask |= 1 << k;
    }
    if (mask == u.clamp_mask) break;
    u.clamp_mask = mask;
  }
  return u.clamp_mask;
}

void check_scenario(const Scenario& sc) {
  auto bad = [](const std::string& what) { throw ConfigError(what); };
  if (!(std::isfinite(sc.control_dt) && sc.control_dt > 0 && sc.control_dt <= 10))
    bad("control period " + std::to_string(sc.control_dt) + " s is not allowed: must be in (0, 10] s");
  if (!(std::isfinite(sc.duration) && sc.duration >= 0 && sc.duration <= 366 * 86400.0))
    bad("duration " + std::to_string(sc.duration) + " s is not allowed: must be in [0, 366 days]");
  const double ratio = sc.output_dt / sc.control_dt;
  if (!(std::isfinite(ratio) && ratio >= 1 - 1e-9 && std::fabs(ratio - std::round(ratio)) < 1e-6))
    bad("output interval " + std::to_string(sc.output_dt) +
        " s is not allowed: must be a whole multiple (>= 1) of the control period " +
        std::to_string(sc.control_dt) + " s");
  const double steps = sc.duration / sc.control_dt;
  if (std::fabs(steps - std::round(steps)) > 1e-6)
    bad("duration " + std::to_string(sc.duration) + " s is not allowed: must be a whole multiple of the control period");
}

}  // namespace

Vec3 sun_direction(const Scenario& sc) { return sun_vector(utc_to_jd(sc.epoch_utc)).s_i; }

Summary run_simulation(const Scenario& sc, const IgrfModel& igrf, SampleSink& sink, const RunOptions& opt,
                       AttitudeController* fsw) {
  const auto wall0 = std::chrono::steady_clock::now();
  const FlushSubnormals ftz;
  check_scenario(sc);
  {  // the field model must cover the run (the CLI checks this too, with the config's key names)
    const JulianDate j0 = utc_to_jd(sc.epoch_utc);
    const double y0 = decimal_year(j0), y1 = decimal_year(jd_add_seconds(j0, sc.duration));
    if (y0 < igrf.first_epoch() || y1 > igrf.max_date())
      throw ConfigError("the run spans decimal years " + std::to_string(y0) + " to " + std::to_string(y1) +
                        ", outside the field model's range " + std::to_string(igrf.first_epoch()) + " to " +
                        std::to_string(igrf.max_date()));
  }
  sc.wheels.validate();
  sc.mtq.validate();
  const TwoBodyOrbit orbit(sc.orbit);
  const JulianDate jd0 = utc_to_jd(sc.epoch_utc);
  const Vec3 s_i = sun_direction(sc);
  SunPointingController default_fsw(sc.controller, sc.wheels, sc.mtq);
  AttitudeController& ctrl = fsw ? *fsw : default_fsw;
  Plant plant{BodyParams(sc.J_b, sc.wheels.J_rw), HeldInputs{}};
  const WheelParams& wp = sc.wheels;

  double x[state_size];
  {
    const Vec4 q0 = quat_to_wxyz(quat_from_euler_zyx(sc.attitude0));
    for (int k = 0; k < 4; ++k) x[k] = q0[k];
    for (int k = 0; k < 3; ++k) {
      x[4 + k] = sc.w0_b_bi[k];
      x[7 + k] = sc.Omega0_rw[k];
      if (std::fabs(x[7 + k]) > wp.Omega_max)
        throw ConfigError("initial wheel speed " + std::to_string(x[7 + k]) + " rad/s exceeds the speed limit");
    }
  }
  auto integ = make_integrator(sc.integrator, state_size, plant_rhs, &plant);
  double M_inv_norm = 0;  // bounds |dw/dt| for the wheel-limit prediction (Frobenius >= 2-norm)
  for (int mask = 0; mask < 8; ++mask) M_inv_norm = std::max(M_inv_norm, plant.body.M_inv(mask).norm());

  const long n_steps = std::lround(sc.duration / sc.control_dt);
  const long out_every = std::lround(sc.output_dt / sc.control_dt);
  const long progress_every = std::max(1L, n_steps / 200);
  EnvironmentStream env_stream(orbit, jd0, igrf, sc.control_dt, n_steps);
  Summary sum;
  for (int k = 0; k < 3; ++k) sum.sun_i[k] = s_i[k];
  const double deg1 = units::deg_to_rad(1.0), deg01 = units::deg_to_rad(0.1), deg001 = units::deg_to_rad(0.01);
  double start_below_1 = 0, start_below_01 = 0;  // start of the current run of samples below the bound (-1: above)
  double max_after = -1, max_hold = -1;
  long saturated_periods = 0;
  const double rate = 1.0 / sc.control_dt;  // t = k / rate: 2477.6 rather than 24776 * 0.1 = 2477.6000000000004

  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) / rate;
    if (opt.stop && *opt.stop) throw Interrupted("interrupted at " + at(t));

    // 1. environment (a copy: the next sample's may move the stream to its next block)
    const Environment env = env_stream.at(k);
    const Vec3 b_i_next = k < n_steps ? env_stream.at(k + 1).b_i : env.b_i;
    // 2. sensors (ideal), from the normalised quaternion
    Vec4 qv(x[0], x[1], x[2], x[3]);
    const double qn = qv.norm();
    sum.max_quat_norm_error = std::max(sum.max_quat_norm_error, std::fabs(qn - 1));
    if (!(std::fabs(qn - 1) < 1e-6))
      throw NumericalError("quaternion norm drifted to " + std::to_string(qn) + " at " + at(t));
    qv /= qn;
    for (int j = 0; j < 4; ++j) x[j] = qv[j];
    const Quat q = quat_from_wxyz(qv);
    const Mat3 D_b_i = dcm_from_quat(q);
    const Vec3 w(x[4], x[5], x[6]);
    const Vec3 Omega(x[7], x[8], x[9]);
    const SensorReadings y = ideal_sensors(D_b_i, s_i, env.b_i, w, Omega);
    // 3. flight software, held to the next sample
    Commands cmd = ctrl.step(y);
    // the actuators' own limits, whatever the software asked for; the wheel drive's speed limiter gives a wheel
    // no more torque toward its limit than reaches it by the next sample
    cmd.tau_rw_b = speed_limit_wheel_torque(wp, clip_wheel_torque(wp, cmd.tau_rw_b), Omega, sc.control_dt);
    cmd.m_mtq_b = cmd.m_mtq_b.cwiseMax(-sc.mtq.m_max).cwiseMin(sc.mtq.m_max);
    plant.u.tau_rw_b = cmd.tau_rw_b;
    plant.u.m_mtq_b = cmd.m_mtq_b;
    plant.u.b_i = env.b_i;
    plant.u.b_i_rate = (b_i_next - env.b_i) * rate;  // the field follows the orbit inside the period
    plant.u.t0 = t;
    plant.u.clamp_mask = clamp_pattern(plant, wp, t, x);

    // metrics, from every control sample
    const double err = pointing_error(y.s_b);
    if (err >= deg1) start_below_1 = -1; else if (start_below_1 < 0) start_below_1 = t;
    if (err >= deg01) start_below_01 = -1; else if (start_below_01 < 0) start_below_01 = t;
    if (sum.t_first_0p01deg < 0 && err < deg001) sum.t_first_0p01deg = t;
    if (sum.t_first_0p01deg >= 0) max_after = std::max(max_after, err);
    if (sum.t_first_0p01deg >= 0 && t >= sum.t_first_0p01deg + hold_settle) max_hold = std::max(max_hold, err);
    const Vec3 tau_applied =
        plant.u.clamp_mask ? applied_wheel_torque(plant.body, plant.u, t, x) : plant.u.tau_rw_b;
    sum.max_wheel_speed = std::max(sum.max_wheel_speed, Omega.cwiseAbs().maxCoeff());
    sum.max_wheel_torque = std::max(sum.max_wheel_torque, tau_applied.cwiseAbs().maxCoeff());
    sum.max_dipole = std::max(sum.max_dipole, cmd.m_mtq_b.cwiseAbs().maxCoeff());
    if (std::fabs(t - 6 * 3600.0) < 0.5 * sc.control_dt) sum.wheel_speed_norm_6h = Omega.norm();
    if (std::fabs(t - 12 * 3600.0) < 0.5 * sc.control_dt) sum.wheel_speed_norm_12h = Omega.norm();

    if (k % out_every == 0 || k == n_steps) {
      Sample s;
      s.t = t;
      s.orbit = env.orbit;
      s.q_b_i = qv;
      s.w_b_bi = w;
      s.s_b = y.s_b;
      s.point_err = err;
      s.tau_rw_b = tau_applied;
      s.Omega_rw = Omega;
      s.h_rw_norm = wp.J_rw * Omega.norm();
      s.b_b = y.b_b;
      s.tau_mtq_b = mtq_torque(cmd.m_mtq_b, y.b_b);
      s.m_mtq_b = cmd.m_mtq_b;
      s.euler_b_i = euler_zyx_from_dcm(D_b_i);
      s.euler_b_e = euler_zyx_from_dcm(D_b_i * env.D_e_i.transpose());
      sink.on_sample(s);
    }
    if (opt.progress && k % progress_every == 0)
      opt.progress(n_steps ? static_cast<double>(k) / n_steps : 1.0, t, opt.progress_user);
    if (k == n_steps) {
      sum.final_point_err = err;
      sum.wheel_speed_norm_end = Omega.norm();
      sum.h_rw_norm_end = wp.J_rw * Omega.norm();
      break;
    }

    // 4. integrate to the next sample, stopping exactly where a wheel reaches its speed limit
    const double t1 = static_cast<double>(k + 1) / rate;
    double tc = t;
    integ->reset(tc, x);
    if (Omega.cwiseAbs().maxCoeff() >= wp.Omega_max * (1 - 1e-6)) ++saturated_periods;
    for (int guard = 0;; ++guard) {
      // Skip the prediction when no wheel can reach its limit before t1, even at a bound of its acceleration:
      // |dOmega_k/dt| <= |tau_k| / J_rw + |dw/dt|, |dw/dt| <= |M^-1| (|m| |b| + |tau| + |w| |H|) (2x margin).
      {
        const Vec3 w_now(x[4], x[5], x[6]), Om_now(x[7], x[8], x[9]);
        const double H = (plant.body.J_b * w_now + wp.J_rw * Om_now).norm();
        const double b_max = std::max(plant.u.b_i.norm(), b_i_next.norm());
        const double wdot_max =
            2 * M_inv_norm * (plant.u.m_mtq_b.norm() * b_max + plant.u.tau_rw_b.norm() + w_now.norm() * H);
        bool reachable = false;
        for (int j = 0; j < 3; ++j)
          reachable |= wp.Omega_max - std::fabs(Om_now[j]) <=
                       (std::fabs(plant.u.tau_rw_b[j]) / wp.J_rw + wdot_max) * (t1 - tc) * 2;
        if (!reachable || guard > 8) {
          integ->advance(t1, x);
          break;
        }
      }
      double xdot[state_size];
      gyrostat_rhs(plant.body, plant.u, tc, x, xdot);
      const WheelLimitHit hit = time_to_speed_limit(wp, Vec3(x[7], x[8], x[9]), Vec3(xdot[7], xdot[8], xdot[9]));
      if (hit.axis < 0 || tc + hit.dt >= t1) {
        integ->advance(t1, x);
        break;
      }
      // Close the gap toward the limit the wheel was heading for: re-predict from the new state (the acceleration
      // is nearly constant, so 1-3 passes). If the wheel turns back or the gap would close only after t1, go on
      // without touching it: the next guard pass predicts again from where it is.
      const int j = hit.axis;
      const double dir = xdot[7 + j] > 0 ? 1.0 : -1.0;
      const double target = dir * wp.Omega_max;
      tc += hit.dt;
      integ->advance(tc, x);
      bool reached = false;
      for (int pass = 0; pass < 4; ++pass) {
        const double gap = target - x[7 + j];
        if (std::fabs(gap) <= 1e-12 * wp.Omega_max) {
          reached = true;
          break;
        }
        gyrostat_rhs(plant.body, plant.u, tc, x, xdot);
        if (!(dir * xdot[7 + j] > 0)) break;  // turned back before the limit
        const double dt = gap / xdot[7 + j];
        if (!(dt > 0) || tc + dt >= t1) break;
        tc += dt;
        integ->advance(tc, x);
      }
      if (reached) x[7 + j] = target;  // rounding-sized: the wheel is at its limit
      plant.u.clamp_mask = clamp_pattern(plant, wp, tc, x);
      integ->reset(tc, x);
    }
    for (int j = 0; j < state_size; ++j)
      if (!std::isfinite(x[j])) throw NumericalError("state is not finite (NaN or Inf) at " + at(t1));
    for (int j = 0; j < 3; ++j) {
      // A clamped wheel is held exactly; any residue of the prediction is rounding-sized. Project it back.
      const double over = std::fabs(x[7 + j]) - wp.Omega_max;
      if (over > 0) {
        sum.max_speed_overshoot = std::max(sum.max_speed_overshoot, over);
        x[7 + j] = std::copysign(wp.Omega_max, x[7 + j]);
      }
    }
  }

  sum.t_acq_1deg = start_below_1;
  sum.max_point_err_hold = max_hold;
  sum.wheel_saturated_time = static_cast<double>(saturated_periods) * sc.control_dt;
  sum.t_acq_0p1deg = start_below_01;
  sum.max_point_err_after_acq = max_after;
  sum.control_steps = n_steps;
  const IntegratorStats st = integ->stats();
  sum.steps = st.steps;
  sum.rhs_evals = st.rhs_evals;
  sum.restarts = st.restarts;
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return sum;
}

}  // namespace adcs
