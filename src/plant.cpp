// plant.cpp — one control period of the plant, with the wheels' speed limit located exactly (see plant.hpp).
#include "adcs/plant.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/LU>

#include "adcs/error.hpp"
#include "adcs/gyrostat_general.hpp"
#include "adcs/plant_lanes.hpp"

namespace adcs {

Plant::Plant(const Mat3& J_b, const WheelParams& wheels, const IntegratorSettings& integrator,
             const WheelImperfections* imperfect)
    : m_{BodyParams(J_b, wheels.J_rw), HeldInputs{}, nullptr, {}}, wp_(wheels) {
  wp_.validate();
  if (imperfect && imperfect->needs_general_rhs()) {
    imperfect->validate();
    check_general_inertia(m_.body, imperfect->axes);
    if (integrator.method == IntegratorMethod::rk4 || integrator.method == IntegratorMethod::arkode_rk4)
      check_friction_stiffness(*imperfect, wheels.J_rw, integrator.rk4_step);
    m_.general = imperfect;
    for (int mask = 0; mask < 8; ++mask) m_.general_M_inv[mask] = general_system_inverse(m_.body, imperfect->axes, mask);
  }
  integ_ = make_integrator(integrator, state_size, &Plant::rhs, &m_);
  limit_.J_b = m_.body.J_b;
  limit_.J_rw = wp_.J_rw;
  limit_.inv_J_rw = 1.0 / wp_.J_rw;
  limit_.Omega_max = wp_.Omega_max;
  for (int mask = 0; mask < 8; ++mask)  // the system inverses of every clamp pattern (the general ones: above)
    limit_.M_inv_norm =
        std::max(limit_.M_inv_norm, (m_.general ? m_.general_M_inv[mask] : m_.body.M_inv(mask)).norm());
  limit_.J_b_norm1 = m_.body.J_b.cwiseAbs().colwise().sum().maxCoeff();
}

void Plant::Model::rhs(const HeldInputs& in, double t, const double* x, double* xdot) const {
  if (general) gyrostat_rhs_general(body, *general, in, t, x, xdot, general_M_inv);
  else gyrostat_rhs(body, in, t, x, xdot);
}

void Plant::rhs(double t, const double* x, double* xdot, void* user) {
  const auto* m = static_cast<const Model*>(user);
  m->rhs(m->u, t, x, xdot);
}

/// Wheels at their limit whose acceleration (with the other clamps in place) would push them further.
int Plant::clamp_pattern(double t, const double* x) const {
  bool any_at_limit = false;
  for (int k = 0; k < 3; ++k) any_at_limit |= std::fabs(x[7 + k]) >= wp_.Omega_max;
  if (!any_at_limit) return 0;  // the common case costs no right-hand side
  HeldInputs u = m_.u;
  u.clamp_mask = 0;
  for (int pass = 0; pass < 3; ++pass) {
    double xdot[state_size];
    m_.rhs(u, t, x, xdot);
    int mask = u.clamp_mask;
    for (int k = 0; k < 3; ++k) {
      const double Om = x[7 + k];
      if ((Om >= wp_.Omega_max && xdot[7 + k] > 0) || (Om <= -wp_.Omega_max && xdot[7 + k] < 0)) mask |= 1 << k;
    }
    if (mask == u.clamp_mask) break;
    u.clamp_mask = mask;
  }
  return u.clamp_mask;
}

void Plant::hold(double t, const double* x, const HeldInputs& u, const Vec3& b_i_next) {
  if (u.dist) {
    m_.u = u;
  } else {  // every field but the disturbances' environment, read only with them (t0 and the clamps: below)
    m_.u.tau_rw_b = u.tau_rw_b;
    m_.u.m_mtq_b = u.m_mtq_b;
    m_.u.b_i = u.b_i;
    m_.u.b_i_rate = u.b_i_rate;
    m_.u.tau_ext_bound = u.tau_ext_bound;
    m_.u.dist = nullptr;
    m_.u.J_b = u.J_b;
  }
  for (int k = 0; k < 3; ++k) m_.u.wheel_accel[k] = u.tau_rw_b[k] / m_.body.J_rw;  // (the right-hand side's fx / J_rw)
  m_.u.wheel_accel_valid = true;
  m_.u.t0 = t;
  b_i_next_ = b_i_next;
  m_.u.clamp_mask = clamp_pattern(t, x);
}

Vec3 Plant::applied_wheel_torque(double t, const double* x) const {
  if (m_.general) return applied_wheel_torque_general(m_.body, *m_.general, m_.u, t, x, m_.general_M_inv);
  return m_.u.clamp_mask ? adcs::applied_wheel_torque(m_.body, m_.u, t, x) : m_.u.tau_rw_b;
}

/// Whether a wheel could reach its limit before t1, even at a bound of its acceleration:
/// |dOmega_k/dt| <= |tau_k| / J_rw + |dw/dt|, |dw/dt| <= |M^-1| (|m| |b| + |tau| + |w| |H|) (2x margin).
/// (The disturbance torques are far below the wheels' torque and are covered by the margin's factor 2.)
bool WheelLimitBound::reachable(const Vec3& w, const Vec3& Omega, const HeldInputs& u, const Vec3& b_i_next,
                                double dt) const {
  const double H = (J_b * w + J_rw * Omega).norm();
  const double b_max = std::max(u.b_i.norm(), b_i_next.norm());
  const double wdot_max = 2 * M_inv_norm * (u.m_mtq_b.norm() * b_max + u.tau_rw_b.norm() + w.norm() * H + u.tau_ext_bound);
  bool any = false;
  for (int j = 0; j < 3; ++j)
    any |= Omega_max - std::fabs(Omega[j]) <= (std::fabs(u.tau_rw_b[j]) / J_rw + wdot_max) * dt * 2;
  return any;
}

bool WheelLimitBound::ruled_out(const Vec3& w, const Vec3& Omega, const HeldInputs& u, const Vec3& b_i_next,
                                double dt) const {
  const double w1 = w.cwiseAbs().sum(), om1 = Omega.cwiseAbs().sum();
  const double b1 = std::max(u.b_i.cwiseAbs().sum(), b_i_next.cwiseAbs().sum());
  const double H1 = J_b_norm1 * w1 + J_rw * om1;
  const double wdot1 =
      2 * M_inv_norm * (u.m_mtq_b.cwiseAbs().sum() * b1 + u.tau_rw_b.cwiseAbs().sum() + w1 * H1 + u.tau_ext_bound);
  const double bound = (u.tau_rw_b.cwiseAbs().maxCoeff() * inv_J_rw + wdot1) * dt * 2 * (1 + 1e-9);
  return Omega_max - Omega.cwiseAbs().maxCoeff() > bound;
}

bool Plant::limit_reachable(double tc, double t1, const double* x) const {
  const Vec3 w(x[4], x[5], x[6]), Omega(x[7], x[8], x[9]);
  return !limit_.ruled_out(w, Omega, m_.u, b_i_next_, t1 - tc) && limit_.reachable(w, Omega, m_.u, b_i_next_, t1 - tc);
}

double Plant::advance(double t, double t1, double* x) {
  double tc = t;
  integ_->reset(tc, x);
  for (int guard = 0;; ++guard) {
    if (guard > 8 || !limit_reachable(tc, t1, x)) {
      integ_->advance(t1, x);
      break;
    }
    double xdot[state_size];
    m_.rhs(m_.u, tc, x, xdot);
    const WheelLimitHit hit = time_to_speed_limit(wp_, Vec3(x[7], x[8], x[9]), Vec3(xdot[7], xdot[8], xdot[9]));
    if (hit.axis < 0 || tc + hit.dt >= t1) {
      integ_->advance(t1, x);
      break;
    }
    // Close the gap toward the limit the wheel was heading for: re-predict from the new state (the acceleration
    // is nearly constant, so 1-3 passes). If the wheel turns back or the gap would close only after t1, go on
    // without touching it: the next guard pass predicts again from where it is.
    const int j = hit.axis;
    const double dir = xdot[7 + j] > 0 ? 1.0 : -1.0;
    const double target = dir * wp_.Omega_max;
    tc += hit.dt;
    integ_->advance(tc, x);
    bool reached = false;
    for (int pass = 0; pass < 4; ++pass) {
      const double gap = target - x[7 + j];
      if (std::fabs(gap) <= 1e-12 * wp_.Omega_max) {
        reached = true;
        break;
      }
      m_.rhs(m_.u, tc, x, xdot);
      if (!(dir * xdot[7 + j] > 0)) break;  // turned back before the limit
      const double dt = gap / xdot[7 + j];
      if (!(dt > 0) || tc + dt >= t1) break;
      tc += dt;
      integ_->advance(tc, x);
    }
    if (reached) x[7 + j] = target;  // rounding-sized: the wheel is at its limit
    m_.u.clamp_mask = clamp_pattern(tc, x);
    integ_->reset(tc, x);
  }
  return settle(t1, x);
}

double Plant::settle(double t1, double* x) const {
  for (int j = 0; j < state_size; ++j)
    if (!std::isfinite(x[j])) {
      std::ostringstream os;
      os.precision(10);
      os << "state is not finite (NaN or Inf) at t = " << t1 << " s";
      throw NumericalError(os.str());
    }
  return project_to_limit(x);
}

double Plant::project_to_limit(double* x) const {
  double overshoot = 0;
  for (int j = 0; j < 3; ++j) {
    // A clamped wheel is held exactly; any residue of the prediction is rounding-sized. Project it back.
    const double over = std::fabs(x[7 + j]) - wp_.Omega_max;
    if (over > 0) {
      overshoot = std::max(overshoot, over);
      x[7 + j] = std::copysign(wp_.Omega_max, x[7 + j]);
    }
  }
  return overshoot;
}

int Plant::advance_lanes(Plant* const p[], double* const x[], int n, double t, double t1, double over[],
                         bool advanced[]) {
  // advance(): the integrator reset at t, and with no wheel able to reach its limit (the guard's first pass),
  // RK4 to t1 in one go; the plants that can take that path, with the number of steps most of them take
  for (int i = 0; i < n; ++i) advanced[i] = false;
  n = std::min(n, max_plant_lanes);  // those past the lanes: their advance()
  long steps[max_plant_lanes];
  for (int i = 0; i < n; ++i) {
    const Plant& a = *p[i];
    steps[i] = a.m_.general || a.m_.u.dist || a.m_.u.clamp_mask ? 0 : a.integ_->rk4_steps(t1 - t);
    if (steps[i] != 0 && a.limit_reachable(t, t1, x[i])) steps[i] = 0;
  }
  // (a campaign's plants take the same; else the most common number, the first of equals)
  long m = 0;
  for (int i = 0, best = 0; i < n; ++i) {
    int count = 0;
    for (int j = i; j < n; ++j) count += steps[j] == steps[i];
    if (steps[i] != 0 && count > best) {
      best = count;
      m = steps[i];
    }
  }
  int lane_of[max_plant_lanes];
  PlantLanes lanes;
  double y[max_plant_lanes][state_size];
  const double* xs[max_plant_lanes];
  double* ys[max_plant_lanes];
  for (int i = 0; i < n; ++i) {
    if (m == 0 || steps[i] != m) continue;
    lane_of[lanes.n] = i;
    lanes.body[lanes.n] = &p[i]->m_.body;
    lanes.u[lanes.n] = &p[i]->m_.u;
    xs[lanes.n] = x[i];
    ys[lanes.n] = y[lanes.n];
    ++lanes.n;
  }
  if (lanes.n < 2) return 0;  // one alone: its advance()
  rk4_lanes(lanes, t, (t1 - t) / static_cast<double>(m), m, xs, ys);
  int done = 0;
  for (int l = 0; l < lanes.n; ++l) {
    const int i = lane_of[l];
    bool finite = true;
    for (int j = 0; j < state_size; ++j) finite &= std::isfinite(y[l][j]);
    if (!finite) continue;  // its advance() reports it
    Plant& a = *p[i];
    a.integ_->rk4_done_outside(t1, y[l], m);
    for (int j = 0; j < state_size; ++j) x[i][j] = y[l][j];
    over[i] = a.project_to_limit(x[i]);  // settle() but its finite check, done above
    advanced[i] = true;
    ++done;
  }
  return done;
}

}  // namespace adcs
