// plant.hpp — the plant over one control period (STYLE.md step 5): the gyrostat and its torque models with the
// commands held (zero-order hold), integrated from t_k to t_k+1; the step stops exactly where a wheel reaches its
// speed limit, and the wheel is clamped there (it takes no torque that would push it further).
//
// References: [1] dynamics.hpp (the gyrostat, the clamp patterns); [2] NASA 42, Wheel model (a wheel at its limit
//   takes no torque that pushes it further); [3] actuators.hpp (time_to_speed_limit, the drive's speed limiter).
// Event location: a bound on every wheel's acceleration tells whether any can reach its limit before t_k+1; when
//   one can, the time to the limit is predicted from the present acceleration, the step is split there and the
//   gap closed by re-prediction (1-3 passes, the acceleration being nearly constant); the wheel is then clamped.
//   At the end of the period a rounding-sized excess over the limit is projected back (and reported).
#pragma once
#include <memory>

#include "adcs/actuators.hpp"
#include "adcs/dynamics.hpp"
#include "adcs/integrator.hpp"
#include "adcs/types.hpp"
#include "adcs/wheel_model.hpp"

namespace adcs {

/// The event location's first question: can a wheel reach its speed limit within a period of length dt, from
/// the body rate w and wheel speeds Omega with the held inputs u and the field at the period's end b_i_next?
/// reachable(): the bound the plant decides by, from the largest acceleration the inputs and the gyroscopic
/// torque allow, 2 M_inv_norm (|m| max|b| + |tau_rw| + |w| |H| + tau_ext), doubled again over the period.
/// ruled_out(): a cheaper form of it, 1-norms for 2-norms (|v|_2 <= |v|_1, |J_b w + J_rw Omega| <= J_b_norm1
/// |w|_1 + J_rw |Omega|_1), the largest wheel torque for each wheel's, 1/J_rw as a product and a factor
/// 1 + 1e-9 that covers every rounding in which the two differ (~1e-15 relative): no square root or division.
/// It is true only where reachable() is false, so the plant asks it first and reachable() where it is not.
struct WheelLimitBound {
  Mat3 J_b = Mat3::Identity();
  double J_rw = 1, inv_J_rw = 1, Omega_max = 0;
  double M_inv_norm = 0;  // bounds |dw/dt| per unit of torque: the largest Frobenius norm of the system inverses
  double J_b_norm1 = 0;   // the largest column sum of |J_b|
  bool reachable(const Vec3& w, const Vec3& Omega, const HeldInputs& u, const Vec3& b_i_next, double dt) const;
  bool ruled_out(const Vec3& w, const Vec3& Omega, const HeldInputs& u, const Vec3& b_i_next, double dt) const;
};

class Plant {
 public:
  /// `imperfect` (friction, misaligned axes: wheel_model.hpp) switches to the general gyrostat when it needs it;
  /// without it (or for ideal wheels) the plant is exactly the assignment's.
  Plant(const Mat3& J_b, const WheelParams& wheels, const IntegratorSettings& integrator,
        const WheelImperfections* imperfect = nullptr);
  Plant(const Plant&) = delete;  // the integrator keeps a pointer to the inputs
  Plant& operator=(const Plant&) = delete;

  /// Holds the inputs of the period that starts at t in state x (the commands, the field at t and at the next
  /// sample, linear in between, and the disturbance environment), and finds the wheels clamped at t.
  void hold(double t, const double* x, const HeldInputs& u, const Vec3& b_i_next);
  /// The motor torques actually applied in x at t, with the held inputs (clamped wheels: what holds them), N m.
  Vec3 applied_wheel_torque(double t, const double* x) const;
  /// Integrates x from t to t1 with the held inputs; throws NumericalError on a solver failure or a state that is
  /// not finite. Returns the largest rounding-sized excess of a wheel over its limit, projected back (rad/s).
  double advance(double t, double t1, double* x);
  /// advance() of n plants over the same period [t, t1] (those past max_plant_lanes are left to advance()),
  /// their RK4 steps together in SIMD lanes (plant_lanes.hpp), those that are in their common period: the
  /// undisturbed gyrostat with ideal wheels, no wheel clamped or able to reach its limit before t1, the
  /// fixed-step RK4 with the steps most of them take. Each plant advanced (advanced[i]) and its state end as its
  /// advance() leaves them, bit for bit, and over[i] is what advance() returns; the others (and all if fewer
  /// than two qualify, or a state that would not be finite) are untouched: advance() each. Returns how many
  /// were advanced.
  static int advance_lanes(Plant* const p[], double* const x[], int n, double t, double t1, double over[],
                           bool advanced[]);

  const BodyParams& body() const { return m_.body; }
  const HeldInputs& inputs() const { return m_.u; }
  IntegratorStats stats() const { return integ_->stats(); }

 private:
  struct Model {
    BodyParams body;
    HeldInputs u;
    const WheelImperfections* general = nullptr;  // non-null: gyrostat_rhs_general
    Mat3 general_M_inv[8];                        // its system inverses by clamp pattern (general_system_inverse)
    void rhs(const HeldInputs& in, double t, const double* x, double* xdot) const;
  };
  static void rhs(double t, const double* x, double* xdot, void* user);
  int clamp_pattern(double t, const double* x) const;
  bool limit_reachable(double tc, double t1, const double* x) const;
  double settle(double t1, double* x) const;  // advance()'s end: the finite check and the limit's projection
  double project_to_limit(double* x) const;   // the projection: a rounding-sized excess over the limit, back

  Model m_;
  WheelParams wp_;
  Vec3 b_i_next_ = Vec3::Zero();
  WheelLimitBound limit_;  // the wheel-limit prediction's bound
  std::unique_ptr<Integrator> integ_;
};

}  // namespace adcs
