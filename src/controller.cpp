// controller.cpp — Sun-pointing law and unloading (see controller.hpp for the law and references).
#include "adcs/controller.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "adcs/error.hpp"

namespace adcs {

void ControllerParams::validate() const {
  auto bad = [](const char* n, double v, const char* allowed) {
    std::ostringstream os;
    os << n << " = " << v << " is not allowed: " << allowed;
    throw ConfigError(os.str());
  };
  if (!(std::isfinite(kp) && kp > 0)) bad("controller.kp", kp, "must be finite and > 0");
  if (!(std::isfinite(kd) && kd > 0)) bad("controller.kd", kd, "must be finite and > 0");
  if (!(std::isfinite(w_max) && w_max > 0)) bad("controller.w_max", w_max, "must be finite and > 0");
}

Vec3 propagate_direction_b(const Vec3& s, const Vec3& w_mean, double dt) {
  const double wn = w_mean.norm(), phi = wn * dt;
  if (!(wn > 0 && dt > 0)) return s;
  const Vec3 n = w_mean / wn;
  return (s * std::cos(phi) - n.cross(s) * std::sin(phi) + n * (n.dot(s) * (1 - std::cos(phi)))).normalized();
}

double pointing_error(const Vec3& s_b) {
  // A one-entry memo per thread, keyed on the vector's bits: a run asks for the angle of the same vector twice a
  // step when the sensors are ideal (the law, then the metrics with the truth), and atan2 is the dearest part.
  // The function is pure, so a hit returns exactly what the computation would.
  // (`have`: no bit pattern may serve as "nothing yet", since any can be an input: (NaN, 0, 0) was one.)
  thread_local bool have = false;
  thread_local double last_in[3];
  thread_local double last_out;
  if (have && std::memcmp(last_in, s_b.data(), sizeof last_in) == 0) return last_out;
  const Vec3 c = Vec3::UnitX().cross(s_b);
  const double theta = std::atan2(c.norm(), s_b.x());
  std::memcpy(last_in, s_b.data(), sizeof last_in);
  last_out = theta;
  have = true;
  return theta;
}

SunPointingController::SunPointingController(const ControllerParams& c, const WheelParams& w,
                                             const MtqParams& m)
    : c_(c), w_(w), m_(m) {
  c_.validate();
  w_.validate();
  m_.validate();
}

Commands SunPointingController::step(const SensorReadings& y) {
  const double dt = y.t - t_prev_;
  const Vec3 w_mean = 0.5 * (w_prev_ + y.w_b_bi);
  t_prev_ = y.t;
  w_prev_ = y.w_b_bi;
  if (y.sun_valid) {
    have_sun_ = true;
    s_est_b_ = y.s_b;
    mode_ = 2;
    return compute(y);
  }
  mode_ = 3;
  if (!have_sun_) return compute(y);  // nothing seen yet: rate damping
  s_est_b_ = propagate_direction_b(s_est_b_, w_mean, dt);
  SensorReadings z = y;
  z.s_b = s_est_b_;
  z.sun_valid = true;
  return compute(z);
}

Commands SunPointingController::compute(const SensorReadings& y) const { return compute(y, nullptr); }

Commands SunPointingController::compute(const SensorReadings& y, const MomentumCommand* mm) const {
  Commands out;
  if (!y.sun_valid) {  // no Sun vector: damp the rate, keep unloading
    out.point_err = -1;
    out.u_b = -c_.kd * y.w_b_bi;
    return finish(out, y, mm);
  }
  // Pointing error as a rotation vector: the axis x_hat x s_b turns +X toward the Sun.
  const Vec3 c = Vec3::UnitX().cross(y.s_b);
  const double sin_t = c.norm();
  const double theta = pointing_error(y.s_b);  // atan2(sin_t, s_x)
  out.point_err = theta;
  Vec3 e = Vec3::Zero();
  if (sin_t > 1e-12) {
    e = c * (theta / sin_t);
  } else if (y.s_b.x() < 0) {
    e = Vec3::UnitZ() * theta;  // Sun exactly behind: any perpendicular axis turns +X toward it
  }
  // Rate command from a saturated proportional loop, then a rate loop: a PD near the target.
  Vec3 w_ref = (c_.kp / c_.kd) * e;
  const double n = w_ref.norm();
  if (n > c_.w_max) w_ref *= c_.w_max / n;
  if (mm) w_ref += mm->w_extra_b;
  out.u_b = c_.kd * (w_ref - y.w_b_bi);
  if (mm) out.u_b += mm->u_extra_b;
  return finish(out, y, mm);
}

Commands SunPointingController::track_rate(const SensorReadings& y, const Vec3& w_ref,
                                           const MomentumCommand* mm) const {
  Commands out;
  out.point_err = -1;
  out.u_b = c_.kd * (w_ref - y.w_b_bi);
  return finish(out, y, mm);
}

Commands SunPointingController::finish(Commands out, const SensorReadings& y, const MomentumCommand* mm) const {
  // Unloading: the assignment's law on the measured wheel momentum and field (or on the momentum a managing
  // software chose).
  if (c_.unloading) {
    out.m_mtq_b = mm ? mtq_dipole(m_, mm->h_unload_b, y.b_b) : mtq_dipole(m_, w_.J_rw * y.Omega_rw, y.b_b);
  } else {
    out.m_mtq_b.setZero();
  }
  out.tau_mtq_b = mtq_torque(out.m_mtq_b, y.b_b);

  // Wheel torque: the body feels tau_mtq - tau_rw = u.
  Vec3 tau = -out.u_b;
  if (c_.compensate_mtq) tau += out.tau_mtq_b;
  const double peak = tau.cwiseAbs().maxCoeff();
  if (peak > w_.tau_max) tau *= w_.tau_max / peak;  // one factor: the direction is kept
  out.tau_rw_b = speed_limit_wheel_torque(w_, clip_wheel_torque(w_, tau), y.Omega_rw);
  return out;
}

}  // namespace adcs
