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
// Without a Sun vector (sun_valid false: in umbra) step() flies on an estimate, as flight software does: the last
//   measured s_b propagated with the gyro, ds_b/dt = -w_b_bi x s_b [4, Eq. 3.21 for a fixed inertial vector],
//   exactly for the rate held over the period (a rotation by |w| dt about -w, w the mean of the two gyro
//   readings); it keeps pointing at it and keeps unloading. With no Sun seen yet it damps the body rate
//   (w_ref = 0, u = -kd w) and keeps unloading. [4] Markley & Crassidis (2014) Sec. 3.1.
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
  Vec3 tau_rw_b = Vec3::Zero();   // N m, wheel torque command after the torque and speed limits
  Vec3 m_mtq_b = Vec3::Zero();    // A m^2, dipole command after saturation
  Vec3 tau_mtq_b = Vec3::Zero();  // N m, the torque the software expects from the coils (m x b_b measured)
  Vec3 u_b = Vec3::Zero();        // N m, the body torque the pointing law asked for
  double point_err = 0;           // rad, angle between +X and the measured (or estimated) Sun vector; -1: no Sun vector
};

/// What a momentum-managing flight software adds to the law (modes.hpp, momentum management): the momentum the
/// coils unload instead of the wheels' J_rw Omega, and a rate about the Sun line added to the rate command.
struct MomentumCommand {
  Vec3 h_unload_b = Vec3::Zero();  // N m s, body frame: the unloading law's h (m = sat(b x k h / b_avg^2))
  Vec3 w_extra_b = Vec3::Zero();   // rad/s, body frame: added to w_ref after its saturation (pointing only)
  Vec3 u_extra_b = Vec3::Zero();   // N m, body frame: added to the body torque u (pointing only)
};

/// A fixed inertial direction s_b seen from a body turning at w_mean (rad/s, held) for dt: rotated by |w| dt
/// about -w (Rodrigues), i.e. ds_b/dt = -w x s_b solved exactly; unchanged for w = 0 or dt <= 0.
Vec3 propagate_direction_b(const Vec3& s_b, const Vec3& w_mean, double dt);

/// Pointing error angle between +X and s_b (rad), accurate at 0 and pi.
double pointing_error(const Vec3& s_b);

/// The flight software's interface: one call per control sample, readings in, commands out (held until the next
/// sample). Implement it to fly another law through run_simulation(); the plant enforces the actuator limits
/// (wheel torque and speed, coil dipole) whatever a controller commands.
class AttitudeController {
 public:
  virtual ~AttitudeController() = default;
  virtual Commands step(const SensorReadings& y) = 0;
  /// The flight-software mode after the last step (the legend of modes.hpp), -1 when the software has none.
  virtual int mode() const { return -1; }
};

class SunPointingController final : public AttitudeController {
 public:
  SunPointingController(const ControllerParams& c, const WheelParams& w, const MtqParams& m);
  /// The law on the readings; through the shadow, on the propagated Sun vector (see above).
  Commands step(const SensorReadings& y) override;
  /// The law itself: a pure function of the readings (rate damping when y.sun_valid is false).
  Commands compute(const SensorReadings& y) const;
  /// The law with a momentum-managing software's additions (mm null: exactly compute(y)).
  Commands compute(const SensorReadings& y, const MomentumCommand* mm) const;
  /// The rate loop alone toward w_ref (u = kd (w_ref - w)), with the unloading and the wheel limits of the law
  /// (the flight-software modes that do not point: rate damping, Sun search).
  Commands track_rate(const SensorReadings& y, const Vec3& w_ref, const MomentumCommand* mm = nullptr) const;
  /// 2 (SUN_POINTING) on a measured Sun vector, 3 (ECLIPSE) on the propagated one or while damping (modes.hpp).
  int mode() const override { return mode_; }
  const ControllerParams& params() const { return c_; }

 private:
  // unloading (of mm->h_unload_b, else of J_rw Omega) and the wheel torques for out.u_b
  Commands finish(Commands out, const SensorReadings& y, const MomentumCommand* mm) const;
  ControllerParams c_;
  WheelParams w_;
  MtqParams m_;
  // discrete memory: the Sun vector estimate through the shadow
  bool have_sun_ = false;
  int mode_ = 2;
  Vec3 s_est_b_ = Vec3::UnitX();
  Vec3 w_prev_ = Vec3::Zero();
  double t_prev_ = 0;
};

}  // namespace adcs
