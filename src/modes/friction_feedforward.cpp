// friction_feedforward.cpp — the flight software's wheel-friction feed-forward (modes.hpp): the motor torque that
// makes the body feel the commanded torque is the command plus the bearing friction at the measured speed (the
// rotor obeys J_rw dOmega/dt = tau_motor - f, the body feels -tau_motor + f: wheel_model.hpp).
#include "adcs/actuators.hpp"
#include "adcs/wheel_model.hpp"
#include "mode_steps.hpp"

namespace adcs::modes {

Commands add_friction_feedforward(Commands c, const ModeParams& p, const WheelParams& w, const SensorReadings& y) {
  if (!p.friction_ff()) return c;
  WheelImperfections model;  // the software's belief (calibrated on the ground), not the truth's parameters
  model.coulomb = p.friction_ff_coulomb;
  model.viscous = p.friction_ff_viscous;
  model.smoothing_speed = p.friction_ff_smoothing;
  c.tau_rw_b = speed_limit_wheel_torque(w, clip_wheel_torque(w, c.tau_rw_b + wheel_friction_torque(model, y.Omega_rw)),
                                        y.Omega_rw);
  return c;
}

}  // namespace adcs::modes
