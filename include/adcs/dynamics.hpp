// dynamics.hpp — rigid spacecraft with three reaction wheels on its body axes (a gyrostat).
//
// References: [1] Markley & Crassidis (2014) Sec. 3.3.5 (Eq. 3.147-3.150: H = J w + h, dH/dt|_b = L - w x H);
//   [2] Hughes, P. C. (1986) Spacecraft Attitude Dynamics, Ch. 3 (gyrostat).
// State x (10): q_b_i (w, x, y, z) | w_b_bi [rad/s] | Omega_rw [rad/s], wheel speeds relative to the body.
// J_b is the whole spacecraft's inertia, rotors included; J_rw the axial inertia of each rotor; wheel k spins
// about body axis k. H_b = J_b w + h_rw_b with h_rw_b = J_rw Omega_rw (the wheels' momentum relative to the body).
// tau_rw_b is the motor torque on the rotors; the body feels -tau_rw_b [1, Eq. 3.150]. Exact gyrostat:
//   dq/dt                    = 1/2 q (x) (0, w)
//   dH_b/dt                  = tau_mtq_b - w x H_b                       (Euler, in the body frame)
//   J_rw (dOmega_k/dt + dw_k/dt) = tau_rw_k                             (each rotor's absolute axial spin)
// which gives (J_b - J_rw I) dw/dt = tau_mtq_b - tau_rw_b - w x H_b and dOmega/dt = tau_rw/J_rw - dw/dt.
// Disturbance torques (disturbances.hpp), when any is on, add to tau_mtq_b as external torques on the body.
// tau_mtq_b = m_mtq_b x (D_b_i(q) b_i(t)): the field follows the attitude inside the step, and the orbit too:
// b_i(t) is linear between the values at the segment's ends (the environment of consecutive control samples).
// Speed limit: a wheel "clamped" at its limit keeps dOmega_k/dt = 0 exactly; its motor torque is then whatever
// that takes, tau_rw_k = J_rw dw_k/dt, found by solving the coupled linear system with the clamp pattern.
// Invariants without external torque and with the motors off: D_i_b H_b and the kinetic energy
//   T = 1/2 w.J_b w + J_rw w.Omega + 1/2 J_rw |Omega|^2.
#pragma once
#include "adcs/actuators.hpp"
#include "adcs/disturbances.hpp"
#include "adcs/types.hpp"

namespace adcs {

inline constexpr int state_size = 10;

struct BodyParams {
  Mat3 J_b = Mat3::Identity();  // kg m^2, symmetric positive definite, rotors included
  double J_rw = 0;              // kg m^2, wheel rotor axial inertia
  BodyParams() = default;
  BodyParams(const Mat3& J, double J_rw_);  // validates; caches the inverses of the 8 clamp patterns
  /// Inverse of J_b - J_rw (I - P) with P = diag(clamped wheels): the system matrix for dw/dt.
  const Mat3& M_inv(int clamp_mask) const { return M_inv_[clamp_mask & 7]; }

 private:
  Mat3 M_inv_[8];
};

/// Inputs held constant over one integration segment (zero-order hold).
struct HeldInputs {
  Vec3 tau_rw_b = Vec3::Zero();  // N m, motor torques on the rotors (entries of clamped wheels unused)
  Vec3 m_mtq_b = Vec3::Zero();   // A m^2
  Vec3 b_i = Vec3::Zero();       // T, field in inertial frame at t0
  Vec3 b_i_rate = Vec3::Zero();  // T/s, its rate over the segment: b_i(t) = b_i + (t - t0) b_i_rate
  double t0 = 0;                 // s, start of the segment
  int clamp_mask = 0;            // bit k set: wheel k held at its speed limit (dOmega_k/dt = 0)
  double tau_ext_bound = 0;      // N m, a bound of |the disturbance torques| over the segment (event location)
  const DisturbanceTerms* dist = nullptr;  // the disturbance torques (null: none, the assignment)
  const Mat3* J_b = nullptr;                // the inertia they need (gravity gradient)
  DisturbanceEnvironment dist_env;          // their environment over the segment
  // Their sum at t0 for the state whose quaternion has the bits of dist0_q, as the right-hand side computes it
  // (disturbance_frame, then disturbance_torque_sum's arithmetic): the run loop evaluates them there anyway (its
  // record and the event bound), and RK4's first stage, at the same instant and state, takes them from here, the
  // same bits. The right-hand side uses it only at t == t0 and a quaternion of those bits.
  bool dist0_valid = false;
  double dist0_q[4] = {0, 0, 0, 0};
  double dist0[3] = {0, 0, 0};
  // tau_rw_b[k] / J_rw, the rotors' acceleration by their motors, as the right-hand side divides it, when
  // wheel_accel_valid: Plant::hold divides once a period what each of RK4's stages would (the same division of
  // the same numbers, the same bits). Whoever sets tau_rw_b otherwise leaves it false; a copy of
  // Plant::inputs() carries it set: clear it (or divide again) before changing tau_rw_b.
  bool wheel_accel_valid = false;
  double wheel_accel[3] = {0, 0, 0};  // rad/s^2
  Vec3 b_i_at(double t) const { return b_i + (t - t0) * b_i_rate; }
};

/// The disturbance torques' inputs as the right-hand side forms them from the state x at time t: c, the state's
/// quaternion normalised and conjugated (it rotates inertial components into body ones), and b_b = D_b_i b_i(t).
void disturbance_frame(const HeldInputs& u, double t, const double* x, double c[4], double b_b[3]);
/// Whether u's held disturbance sum (dist0) applies to (t, x): t == t0 and x's quaternion has dist0_q's bits.
bool held_disturbance_applies(const HeldInputs& u, double t, const double* x);
/// The disturbance torques' sum at (t, x) from the frame (c, b_b) of disturbance_frame (u.dist set): the held sum
/// where it applies (RK4's first stage: the loop's own evaluation, the same bits), else disturbance_torque_sum.
void disturbance_sum_at(const HeldInputs& u, double t, const double* x, const double c[4], const double b_b[3],
                        double sum_b[3]);

/// The right-hand side at time t. Assumes a finite state; q need not be exactly unit (it is normalised). It keeps
/// the last normalised quaternion in a one-entry memo per thread, keyed on its bits (a held attitude's RK4 stages
/// repeat them): the same results, and callers on several threads may share their inputs.
void gyrostat_rhs(const BodyParams& p, const HeldInputs& u, double t, const double* x, double* xdot);
/// The same in Eigen's vector statements (the disturbance torques' path, and the reference that tests hold the
/// scalar fast path of gyrostat_rhs to, bit for bit).
void gyrostat_rhs_eigen(const BodyParams& p, const HeldInputs& u, double t, const double* x, double* xdot);
/// The motor torques actually applied in state x at time t (clamped wheels: J_rw dw_k/dt), N m.
Vec3 applied_wheel_torque(const BodyParams& p, const HeldInputs& u, double t, const double* x);

/// Inertial angular momentum D_i_b H_b (N m s) and kinetic energy T (J) of a state.
Vec3 inertial_momentum(const BodyParams& p, const double* x);
double kinetic_energy(const BodyParams& p, const double* x);

}  // namespace adcs
