// actuators.cpp — wheel limits and the magnetorquer law (see actuators.hpp for references).
#include "adcs/actuators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "adcs/error.hpp"

namespace adcs {
namespace {
void require_positive(const char* name, double v) {
  if (!(std::isfinite(v) && v > 0)) {
    std::ostringstream os;
    os << name << " = " << v << " is not allowed: must be finite and > 0";
    throw ConfigError(os.str());
  }
}
}  // namespace

void WheelParams::validate() const {
  require_positive("wheels.J_rw [kg m^2]", J_rw);
  require_positive("wheels.tau_max [N m]", tau_max);
  require_positive("wheels.Omega_max [rad/s]", Omega_max);
}

void MtqParams::validate() const {
  require_positive("magnetorquers.m_max [A m^2]", m_max);
  require_positive("magnetorquers.b_avg [T]", b_avg);
  if (!std::isfinite(k_mtr)) throw ConfigError("magnetorquers.k_mtr must be finite");
}

Vec3 clip_wheel_torque(const WheelParams& p, const Vec3& tau_cmd) {
  return tau_cmd.cwiseMax(-p.tau_max).cwiseMin(p.tau_max);
}

Vec3 speed_limit_wheel_torque(const WheelParams& p, const Vec3& tau, const Vec3& Omega, double dt) {
  Vec3 out = tau;
  for (int k = 0; k < 3; ++k) {
    const bool outward = (tau[k] > 0 && Omega[k] >= 0) || (tau[k] < 0 && Omega[k] <= 0);
    if (!outward) continue;  // toward zero speed: always allowed
    const double room = p.Omega_max - std::fabs(Omega[k]);  // rad/s left before the limit
    if (room <= 0) {
      out[k] = 0;
    } else if (dt > 0) {
      const double room_h = p.J_rw * room;
      // |tau| dt below half of J_rw room: |tau| is below `most` whatever the roundings, so the test below would
      // leave tau as it is (the division skipped: a wheel far from its limit)
      if (std::fabs(tau[k]) * dt < 0.5 * room_h) continue;
      const double most = room_h / dt;  // reaches the limit at the end of dt
      if (std::fabs(tau[k]) > most) out[k] = std::copysign(most, tau[k]);
    }
  }
  return out;
}

WheelLimitHit time_to_speed_limit(const WheelParams& p, const Vec3& Omega, const Vec3& Omega_dot) {
  WheelLimitHit hit{std::numeric_limits<double>::infinity(), -1};
  for (int k = 0; k < 3; ++k) {
    if (Omega_dot[k] == 0) continue;
    const double target = Omega_dot[k] > 0 ? p.Omega_max : -p.Omega_max;
    const double dt = std::max(0.0, (target - Omega[k]) / Omega_dot[k]);
    if (dt < hit.dt) hit = {dt, k};
  }
  return hit;
}

Vec3 mtq_dipole(const MtqParams& p, const Vec3& h_rw_b, const Vec3& b_b) {
  const Vec3 t_hat = p.k_mtr * h_rw_b;                      // N m
  const Vec3 d = b_b.cross(t_hat) / (p.b_avg * p.b_avg);   // T N m / T^2 = A m^2
  return d.cwiseMax(-p.m_max).cwiseMin(p.m_max);
}

ActuatorCommands apply_actuator_limits(const WheelParams& wheels, const MtqParams& mtq, const ActuatorCommands& cmd,
                                       const Vec3& Omega_rw, double dt) {
  ActuatorCommands out;
  out.tau_rw_b = speed_limit_wheel_torque(wheels, clip_wheel_torque(wheels, cmd.tau_rw_b), Omega_rw, dt);
  out.m_mtq_b = cmd.m_mtq_b.cwiseMax(-mtq.m_max).cwiseMin(mtq.m_max);
  return out;
}

}  // namespace adcs
