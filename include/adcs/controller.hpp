// controller.hpp — the flight software of Sun-acquisition mode: Sun-pointing law on the wheels, momentum
// unloading on the magnetorquers. Sees only sensor readings and its own commands (never the true state).
//
// References: [1] Markley & Crassidis (2014) Sec. 7.2 (PD attitude control, rate-limited slews);
//   [2] Wie, B. (2008) Space Vehicle Dynamics and Control, Sec. 7.3 (saturated eigenaxis slews: rate command
//   from a saturated proportional loop); [3] the assignment (unloading law, references s_b = [1,0,0], w = 0).
// The law (all SI):
//   axis error   e = theta * unit(x_hat x s_b), theta = atan2(|x_hat x s_b|, x_hat . s_b)   (x_hat x s_b turns
//                +X toward the Sun; at theta = pi, where the axis is undefined, body Z is used)
//   rate command w_ref = sat_|.|<=w_max( (kp / kd) e )
//   body torque  u = kd (w_ref - w_b_bi)            (near the target: u = kp e - kd w, a PD)
//   dipole       m = mtq_dipole(h_rw = J_rw Omega, b_b), its torque tau_mtq = m x b_b is known to the software
//   wheel torque tau_rw = tau_mtq - u  (the body feels tau_mtq - tau_rw = u: the coils' torque is compensated)
//   limits       tau_rw scaled by one factor so that no axis exceeds tau_max (direction kept, no wind-up: the law
//                has no integrator), then the speed limit of a saturated wheel.
#pragma once
#include "adcs/actuators.hpp"
#include "adcs/sensors.hpp"
#include "adcs/types.hpp"

namespace adcs {

struct ControllerParams {
  double kp = 0.3;             // N m / rad, proportional gain on the pointing error
  double kd = 20.0;            // N m s / rad, rate gain
  double w_max = 0.01;         // rad/s, largest commanded slew rate
  bool compensate_mtq = true;  // feed the known magnetorquer torque forward to the wheels
  bool unloading = true;       // magnetorquers on
  void validate() const;       // throws ConfigError
};

struct Commands {
  Vec3 tau_rw_b;     // N m, wheel torque command after the torque and speed limits
  Vec3 m_mtq_b;      // A m^2, dipole command after saturation
  Vec3 tau_mtq_b;    // N m, the torque the software expects from the coils (m x b_b measured)
  Vec3 u_b;          // N m, the body torque the pointing law asked for
  double point_err;  // rad, angle between +X and the measured Sun vector
};

/// Pointing error angle between +X and s_b (rad), accurate at 0 and pi.
double pointing_error(const Vec3& s_b);

/// The flight software's interface: one call per control sample, readings in, commands out (held until the next
/// sample). Implement it to fly another law through run_simulation(); the plant enforces the actuator limits
/// (wheel torque and speed, coil dipole) whatever a controller commands.
class AttitudeController {
 public:
  virtual ~AttitudeController() = default;
  virtual Commands step(const SensorReadings& y) = 0;
};

class SunPointingController final : public AttitudeController {
 public:
  SunPointingController(const ControllerParams& c, const WheelParams& w, const MtqParams& m);
  Commands step(const SensorReadings& y) override { return compute(y); }
  /// The law itself: a pure function of the readings (the law keeps no memory).
  Commands compute(const SensorReadings& y) const;
  const ControllerParams& params() const { return c_; }

 private:
  ControllerParams c_;
  WheelParams w_;
  MtqParams m_;
};

}  // namespace adcs
