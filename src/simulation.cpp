// simulation.cpp — the run loop (see simulation.hpp and STYLE.md "One simulation step"): each stage is a piece
// of its own file; this file wires them.
#include "adcs/simulation.hpp"

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include <Eigen/Eigenvalues>
#include <sstream>

#include "adcs/attitude.hpp"
#include "adcs/bdot.hpp"
#include "adcs/error.hpp"
#include "adcs/flight_software.hpp"
#include "adcs/igrf.hpp"
#include "adcs/plant.hpp"
#include "adcs/plant_lanes.hpp"
#include "adcs/random.hpp"
#include "adcs/atmosphere.hpp"
#include "adcs/sensor_suite.hpp"
#include "adcs/sensors.hpp"
#include "adcs/srp.hpp"
#include "adcs/sun.hpp"

namespace adcs {
namespace {

std::string at(double t) {
  std::ostringstream os;
  os.precision(10);
  os << "t = " << t << " s";
  return os.str();
}

void check_scenario(const Scenario& sc, const IgrfModel& igrf) {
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
  // the field model must cover the run (the CLI checks this too, with the config's key names)
  const JulianDate j0 = utc_to_jd(sc.epoch_utc);
  const double y0 = decimal_year(j0), y1 = decimal_year(jd_add_seconds(j0, sc.duration));
  if (y0 < igrf.first_epoch() || y1 > igrf.max_date())
    bad("the run spans decimal years " + std::to_string(y0) + " to " + std::to_string(y1) +
        ", outside the field model's range " + std::to_string(igrf.first_epoch()) + " to " +
        std::to_string(igrf.max_date()));
  sc.wheels.validate();
  sc.mtq.validate();
}

/// The initial state: q_b_i, w_b_bi, Omega_rw.
void initial_state(const Scenario& sc, double* x) {
  const Vec4 q0 = quat_to_wxyz(quat_from_euler_zyx(sc.attitude0));
  for (int k = 0; k < 4; ++k) x[k] = q0[k];
  for (int k = 0; k < 3; ++k) {
    x[4 + k] = sc.w0_b_bi[k];
    x[7 + k] = sc.Omega0_rw[k];
    if (std::fabs(x[7 + k]) > sc.wheels.Omega_max)
      throw ConfigError("initial wheel speed " + std::to_string(x[7 + k]) + " rad/s exceeds the speed limit");
  }
}

/// Renormalises the quaternion of x (after checking its drift) and returns it.
Vec4 renormalise(double* x, double t, RunMetrics& metrics) {
  Vec4 qv(x[0], x[1], x[2], x[3]);
  const double qn = qv.norm();
  metrics.quat_norm_error(std::fabs(qn - 1));
  if (!(std::fabs(qn - 1) < 1e-6)) throw NumericalError("quaternion norm drifted to " + std::to_string(qn) + " at " + at(t));
  qv /= qn;
  for (int j = 0; j < 4; ++j) x[j] = qv[j];
  return qv;
}

/// The modes' parameters with the B-dot gain resolved: 0 asks for the rule of bdot.hpp, k_w = 2 n (1 + sin xi_m)
/// J_min, with n the orbit's mean motion at t = 0 (from the state: sqrt(mu / a^3)), xi_m taken as the orbit's
/// inclination (the geomagnetic equator is tilted ~10 deg from the geographic one: the rule's gain is a
/// quasi-minimum-time criterion, not a sharp optimum), J_min the smallest principal moment.
ModeParams resolved_modes(const Scenario& sc, const Environment& env) {
  ModeParams m = sc.modes;
  m.inertia = sc.J_b;  // the software's inertia: the spacecraft's (no error modelled)
  if (m.bdot_gain > 0) return m;
  const EnvironmentSample e0 = env.at(0);
  const KeplerElements el = kepler_from_rv(e0.orbit.r_i, e0.orbit.v_i);
  const double n = std::sqrt(earth::mu / (el.a * el.a * el.a));
  const double J_min = Eigen::SelfAdjointEigenSolver<Mat3>(sc.J_b).eigenvalues().minCoeff();
  m.bdot_gain = bdot_gain_avanzini(n, el.i, J_min);
  return m;
}

/// What reaches the actuators' limits: the commands, through the hardware's quantisation and noise when the
/// scenario has them (wheel_model.hpp, coil_model.hpp; `wheels`, `coils`: whether it has, asked once a run),
/// else exactly the commands.
ActuatorCommands actuator_inputs(const Scenario& sc, bool wheels, bool coils, const Commands& cmd,
                                 RandomStream& wheel_noise) {
  ActuatorCommands a{cmd.tau_rw_b, cmd.m_mtq_b};
  if (wheels) a.tau_rw_b = wheel_command(sc.wheel_imperfections, a.tau_rw_b, wheel_noise);
  if (coils) a.m_mtq_b = coil_command(sc.coil_imperfections, a.m_mtq_b);
  // A magnetometer duty cycle switches the coils off for the first fraction f of each period: the plant gets the
  // period's mean dipole (1 - f) m (the torque's time profile inside the 0.1-s period is not resolved).
  const double f = sc.sensors.model == SensorModel::realistic ? sc.sensors.magnetometer.duty_off_fraction : 0.0;
  if (f > 0) a.m_mtq_b *= 1 - f;
  return a;
}

/// The disturbances' environment over the period from sample `e0` to `e1` (rate = 1 / control period).
DisturbanceEnvironment disturbance_environment(const EnvironmentSample& e0, const EnvironmentSample& e1, double rate) {
  DisturbanceEnvironment d;
  d.r_i = e0.orbit.r_i;
  d.r_i_rate = (e1.orbit.r_i - e0.orbit.r_i) * rate;
  d.v_rel_i = velocity_relative_to_atmosphere(e0.orbit.r_i, e0.orbit.v_i);
  d.density = e0.density;
  d.s_i = e0.s_i;
  d.pressure = solar_pressure(e0.sun_distance, e0.sun_fraction);
  return d;
}

/// The output row of control sample t (every output_dt).
Sample make_sample(const Environment& environment, double t, const EnvironmentSample& env, const Vec4& q,
                   const Mat3& D_b_i, const double* x, const Vec3& s_b, const Vec3& b_b, const Vec3& tau_applied,
                   const ActuatorCommands& act, const MetricsSample& m, const SensorReadings& y, const Scenario& sc, bool light) {
  Sample s;
  s.t = t;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (light) {
    s.orbit.r_i.setConstant(nan);
    s.orbit.v_i.setConstant(nan);
    s.orbit.nu = s.orbit.M = s.orbit.E = nan;
  } else {
    s.orbit = environment.orbit_with_anomalies(env);  // the stream leaves them to the output rows
  }
  s.q_b_i = q;
  s.w_b_bi = Vec3(x[4], x[5], x[6]);
  s.s_b = s_b;
  s.point_err = m.point_err;
  s.tau_rw_b = tau_applied;
  s.Omega_rw = Vec3(x[7], x[8], x[9]);
  s.h_rw_norm = sc.wheels.J_rw * s.Omega_rw.norm();
  s.b_b = b_b;
  s.tau_mtq_b = mtq_torque(act.m_mtq_b, b_b);
  s.m_mtq_b = act.m_mtq_b;
  if (light) {
    s.euler_b_i = s.euler_b_e = EulerZYX{nan, nan, nan};
  } else {
    s.euler_b_i = euler_zyx_from_dcm(D_b_i);
    s.euler_b_e = euler_zyx_from_dcm(D_b_i * env.D_e_i.transpose());
  }
  s.s_i = env.s_i;
  s.sun_fraction = env.sun_fraction;
  s.tau_gg_b = m.tau_gg_b;
  s.tau_rmd_b = m.tau_rmd_b;
  s.tau_aero_b = m.tau_aero_b;
  s.tau_srp_b = m.tau_srp_b;
  s.meas_s_b = y.s_b;
  s.sun_valid = y.sun_valid;
  s.meas_w_b_bi = y.w_b_bi;
  s.meas_b_b = y.b_b;
  s.mode = m.mode;
  return s;
}

}  // namespace

Vec3 sun_direction(const Scenario& sc) { return sun_vector(utc_to_jd(sc.epoch_utc)).s_i; }

EnvironmentSettings environment_settings(const Scenario& sc) {
  EnvironmentSettings e;
  e.epoch_utc = sc.epoch_utc;
  e.duration = sc.duration;
  e.orbit_model = sc.orbit_model;
  e.elements = sc.orbit;
  e.tle = sc.tle;
  e.sun_model = sc.sun_model;
  e.eclipse_model = sc.eclipse_model;
  e.density = sc.disturbances.aero.enabled;
  return e;
}

// Flush subnormal numbers to zero in this thread while a run lasts. The unloading makes the wheel speeds decay
// exponentially for ever (1e-27 RPM after a day); after a few days they would reach the subnormal range, where
// x86 arithmetic is ~100x slower (a 30-day run took 110 s instead of 27 s). A value below 2.2e-308 is zero for
// any physical purpose here. The previous mode is restored when the run ends.
#if defined(__SSE2__)
SubnormalMode::SubnormalMode(Mode m) : saved_(_mm_getcsr()) {
  _mm_setcsr(m == flush ? saved_ | 0x8040u : saved_ & ~0x8040u);  // FTZ (bit 15), DAZ (bit 6)
}
SubnormalMode::~SubnormalMode() { _mm_setcsr(saved_); }
#else
SubnormalMode::SubnormalMode(Mode) {}
SubnormalMode::~SubnormalMode() = default;
#endif

/// The run's state between its control samples: run_simulation's locals, in their order.
struct RunLoop::State {
  State(const Scenario& sc_, const IgrfModel& igrf, SampleSink& sink_, const RunOptions& opt_,
        AttitudeController* fsw)
      : sc(sc_),
        sink(sink_),
        opt(opt_),
        checked((check_scenario(sc, igrf), sc.disturbances.validate(), true)),
        environment(environment_settings(sc), igrf),
        default_fsw(sc.controller, sc.wheels, sc.mtq),
        moded(sc.modes.enabled && !fsw ? std::make_unique<ModedFlightSoftware>(resolved_modes(sc, environment),
                                                                                 sc.controller, sc.wheels, sc.mtq)
                                       : nullptr),
        ctrl(fsw ? fsw : moded ? static_cast<AttitudeController*>(moded.get()) : &default_fsw),
        plant(sc.J_b, sc.wheels, sc.integrator, &sc.wheel_imperfections),
        wheel_noise(sc.seed, "wheel_torque_noise"),
        // null: the ideal sensors of the assignment
        sensors(sc.sensors.model == SensorModel::realistic
                    ? std::make_unique<SensorSuite>(sc.sensors, sc.seed, sc.control_dt)
                    : nullptr),
        x_set((initial_state(sc, x), true)),  // before the environment stream, as the loop always did
        n_steps(std::lround(sc.duration / sc.control_dt)),
        out_every(std::lround(sc.output_dt / sc.control_dt)),
        progress_every(std::max(1L, n_steps / 200)),
        rate(1.0 / sc.control_dt),  // t = k / rate: 2477.6 rather than 24776 * 0.1 = 2477.6000000000004
        env_every(sc.env_interval > 0 ? std::lround(sc.env_interval / sc.control_dt) : 1),
        wheel_model(sc.wheel_imperfections.any()),
        coil_model(sc.coil_imperfections.any()),
        disturbed(sc.disturbances.any()),
        light(sink.content() == SampleSink::Content::light),
        dist_terms(sc.disturbances),
        env_stream(environment, sc.control_dt, n_steps, opt.environment_ahead, env_every, reads_of(disturbed, light, out_every)),
        metrics(sc.control_dt, sc.wheels.Omega_max, env_stream.at(0).s_i) {}
  /// What the loop reads of every sample: the orbit and the density for the disturbances; D_e_i in output rows.
  static EnvironmentStream::Reads reads_of(bool disturbed, bool light, long out_every) {
    EnvironmentStream::Reads r;
    r.orbit = r.density = disturbed;
    r.frame = false;
    r.full_every = light ? 0 : out_every;
    return r;
  }
  double t() const { return static_cast<double>(k) / rate; }

  const std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  const Scenario& sc;
  SampleSink& sink;
  const RunOptions opt;
  const bool checked;
  const Environment environment;
  SunPointingController default_fsw;
  std::unique_ptr<ModedFlightSoftware> moded;
  AttitudeController* ctrl;
  Plant plant;
  RandomStream wheel_noise;
  std::unique_ptr<SensorSuite> sensors;
  Vec3 m_held = Vec3::Zero();  // the coils' dipole held over the last period
  double x[state_size];
  const bool x_set;
  const long n_steps, out_every, progress_every;
  const double rate;
  const long env_every;
  const bool wheel_model, coil_model, disturbed, light;
  const DisturbanceTerms dist_terms;  // sc.disturbances as the scalar torques read them
  EnvironmentStream env_stream;
  RunMetrics metrics;
  HeldInputs held;  // the inputs sample() hands the plant (kept: built anew, its disturbance part cost a step)
  long k = 0;  // the control sample sample() does next, advance() starts from
  // What sense() hands act() at sample k.
  struct Sensed {
    const EnvironmentSample* env = nullptr;       // this sample (in the stream, or `copy`)
    const EnvironmentSample* env_next = nullptr;  // the next (in the stream)
    EnvironmentSample copy;  // this sample where the next one moves the stream to its next block
    Vec4 q;                  // the state's quaternion, renormalised
    Mat3 D_b_i;
    Vec3 s_b;  // the true Sun direction in the body
    // The last sample's inputs of q, D_b_i and s_b, which are pure functions of them: a held attitude repeats the
    // state's quaternion bit for bit for many samples in a row (its rates' increments round away), and then
    // renormalising it, its DCM and (with the same s_i) the Sun in the body give the last sample's bits again.
    bool have_last = false, same_q = false;
    double last_x_q[4];  // the state's quaternion before renormalising
    double last_s_i[3];
  } sensed;
};

RunLoop::RunLoop(const Scenario& sc, const IgrfModel& igrf, SampleSink& sink, const RunOptions& opt,
                 AttitudeController* fsw)
    : s_(std::make_unique<State>(sc, igrf, sink, opt, fsw)) {}

RunLoop::~RunLoop() = default;

bool RunLoop::sample() {
  sense();
  attitude();
  sun();
  return act();
}

namespace {
/// How many samples ahead the loop asks the stream to prefetch (EnvironmentStream::prefetch): a step takes
/// longer than a read from memory; 1, 2 and 8 ran within this machine's noise of 4 (a campaign group's cases).
constexpr long prefetch_ahead = 4;
}  // namespace

void RunLoop::sense() {
  State& r = *s_;
  State::Sensed& p = r.sensed;
  const long k = r.k, n_steps = r.n_steps;
  const double t = r.t();
  double* x = r.x;
  if (r.opt.stop && *r.opt.stop) throw Interrupted("interrupted at " + at(t));
  // 1. environment (this sample copied where the next one moves the stream to its next block)
  p.env = &r.env_stream.at(k);
  if (k < n_steps && !r.env_stream.holds(k + 1)) {
    p.copy = *p.env;
    p.env = &p.copy;
  }
  p.env_next = k < n_steps ? &r.env_stream.at(k + 1) : p.env;
  r.env_stream.prefetch(k + prefetch_ahead);
  // 2. the true attitude: the quaternion renormalised (attitude(): its DCM; sun(): the true Sun direction, which
  // the sensors may see less of)
  p.same_q = p.have_last && std::memcmp(p.last_x_q, x, sizeof p.last_x_q) == 0;
  if (p.same_q) {  // renormalise() would give p.q again (its norm check passed on these bits)
    for (int j = 0; j < 4; ++j) x[j] = p.q[j];
  } else {
    std::memcpy(p.last_x_q, x, sizeof p.last_x_q);
    p.q = renormalise(x, t, r.metrics);
  }
}

void RunLoop::attitude() {
  State::Sensed& p = s_->sensed;
  if (!p.same_q) p.D_b_i = dcm_from_quat(quat_from_wxyz(p.q));
}

void RunLoop::sun() {
  State::Sensed& p = s_->sensed;
  const Vec3& s_i = p.env->s_i;
  if (p.same_q && std::memcmp(p.last_s_i, s_i.data(), sizeof p.last_s_i) == 0) return;  // p.s_b holds
  std::memcpy(p.last_s_i, s_i.data(), sizeof p.last_s_i);
  p.s_b = (p.D_b_i * s_i).normalized();
  p.have_last = true;
}

bool RunLoop::act() {
  State& r = *s_;
  const State::Sensed& p = r.sensed;
  const Scenario& sc = r.sc;
  const long k = r.k, n_steps = r.n_steps;
  const double rate = r.rate;
  const double t = r.t();
  double* x = r.x;
  const EnvironmentSample& env = *p.env;
  const Vec3& b_i_next = p.env_next->b_i;
  const Mat3& D_b_i = p.D_b_i;
  const Vec3 w(x[4], x[5], x[6]), Omega(x[7], x[8], x[9]);
  const Vec3& s_b = p.s_b;
  const SensorReadings y =
      r.sensors ? r.sensors->read({t, s_b, env.sun_fraction, w, D_b_i * env.b_i, Omega, r.m_held})
                : ideal_sensors_given_sun(s_b, D_b_i, env.b_i, w, Omega, env.sun_fraction, t);
  // 3. flight software, held to the next sample; 4. the actuators' own limits, whatever it asked for
  const Commands cmd = r.ctrl->step(y);
  const ActuatorCommands act = apply_actuator_limits(
      sc.wheels, sc.mtq, actuator_inputs(sc, r.wheel_model, r.coil_model, cmd, r.wheel_noise), Omega, sc.control_dt);
  HeldInputs& u = r.held;  // every field a period reads is set here or by hold(); the disturbances' only with them
  u.tau_rw_b = act.tau_rw_b;
  u.m_mtq_b = act.m_mtq_b;
  u.b_i = env.b_i;
  u.b_i_rate = (b_i_next - env.b_i) * rate;  // the field follows the orbit inside the period
  DisturbanceTorques dist;
  if (r.disturbed) {
    u.dist = &r.dist_terms;
    u.J_b = &sc.J_b;
    u.dist_env = disturbance_environment(env, *p.env_next, rate);
    // disturbance_torques(sc.disturbances, sc.J_b, q_b_i, D_b_i b_i, u.dist_env, 0), in scalars, with the inputs
    // the plant's right-hand side forms from the state at t (disturbance_frame): their sum is then the one RK4's
    // first stage needs, and it is handed over (dist0) rather than evaluated again
    u.t0 = t;  // (hold() sets it too)
    double c[4], b_b[3];
    disturbance_frame(u, t, x, c, b_b);
    DisturbanceParts parts;
    disturbance_torque_parts(r.dist_terms, sc.J_b, c, b_b, u.dist_env, 0, parts);
    dist.gg = Vec3(parts.gg[0], parts.gg[1], parts.gg[2]);
    dist.rmd = Vec3(parts.rmd[0], parts.rmd[1], parts.rmd[2]);
    dist.aero = Vec3(parts.aero[0], parts.aero[1], parts.aero[2]);
    dist.srp = Vec3(parts.srp[0], parts.srp[1], parts.srp[2]);
    parts.sum(u.dist0);  // disturbance_torque_sum's
    std::memcpy(u.dist0_q, x, sizeof u.dist0_q);
    u.dist0_valid = true;
    u.tau_ext_bound = dist.sum().norm();
  }
  r.plant.hold(t, x, u, b_i_next);
  r.m_held = act.m_mtq_b;
  // 6. record: metrics at every sample, an output row every output_dt
  const Vec3 tau_applied = r.plant.applied_wheel_torque(t, x);
  const MetricsSample ms{t, pointing_error(s_b), Omega, tau_applied, act.m_mtq_b, env.sun_fraction, r.ctrl->mode(),
                         dist.gg, dist.rmd, dist.aero, dist.srp, r.disturbed};
  r.metrics.add(ms);
  if (k % r.out_every == 0 || k == n_steps)
    r.sink.on_sample(make_sample(r.environment, t, env, p.q, D_b_i, x, s_b, D_b_i * env.b_i, tau_applied, act, ms, y,
                                 sc, r.light));
  if (r.opt.progress && k % r.progress_every == 0)
    r.opt.progress(n_steps ? static_cast<double>(k) / n_steps : 1.0, t, r.opt.progress_user);
  return k != n_steps;
}

void RunLoop::advance() {
  State& r = *s_;
  // 5. plant: integrate to the next sample, stopping exactly where a wheel reaches its speed limit
  r.metrics.period_start(Vec3(r.x[7], r.x[8], r.x[9]));
  r.metrics.speed_overshoot(r.plant.advance(r.t(), static_cast<double>(r.k + 1) / r.rate, r.x));
  ++r.k;
}

int RunLoop::advance_lanes(RunLoop* const r[], int n, bool advanced[]) {
  n = std::min(n, max_plant_lanes);
  for (int i = 0; i < n; ++i) advanced[i] = false;
  if (n < 2) return 0;
  // the runs at the first one's instants
  const State& first = *r[0]->s_;
  const double t = first.t(), t1 = static_cast<double>(first.k + 1) / first.rate;
  // a run at the same sample k of the same rate has the same t and t1, bit for bit
  Plant* plants[max_plant_lanes];
  double* xs[max_plant_lanes];
  Vec3 Omega[max_plant_lanes];
  int run_of[max_plant_lanes], m = 0;
  for (int i = 0; i < n; ++i) {
    State& s = *r[i]->s_;
    if ((s.k != first.k || s.rate != first.rate) && (s.t() != t || static_cast<double>(s.k + 1) / s.rate != t1))
      continue;
    run_of[m] = i;
    plants[m] = &s.plant;
    xs[m] = s.x;
    Omega[m] = Vec3(s.x[7], s.x[8], s.x[9]);
    ++m;
  }
  double over[max_plant_lanes];
  bool done[max_plant_lanes];
  if (m < 2 || Plant::advance_lanes(plants, xs, m, t, t1, over, done) == 0) return 0;
  int count = 0;
  for (int j = 0; j < m; ++j) {
    if (!done[j]) continue;
    State& s = *r[run_of[j]]->s_;
    s.metrics.period_start(Omega[j]);
    s.metrics.speed_overshoot(over[j]);
    ++s.k;
    advanced[run_of[j]] = true;
    ++count;
  }
  return count;
}

Summary RunLoop::finish() {
  State& r = *s_;
  Summary sum = r.metrics.finish(r.n_steps, r.sc.wheels.J_rw);
  const IntegratorStats st = r.plant.stats();
  sum.steps = st.steps;
  sum.rhs_evals = st.rhs_evals;
  sum.restarts = st.restarts;
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.wall0).count();
  return sum;
}

Summary run_simulation(const Scenario& sc, const IgrfModel& igrf, SampleSink& sink, const RunOptions& opt,
                       AttitudeController* fsw) {
  const SubnormalMode ftz(SubnormalMode::flush);
  RunLoop run(sc, igrf, sink, opt, fsw);
  while (run.sample()) run.advance();
  return run.finish();
}

}  // namespace adcs
