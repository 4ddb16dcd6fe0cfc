// gyrostat_general.hpp — the gyrostat of dynamics.hpp generalised to wheels on real (misaligned) spin axes with
// bearing friction. A separate right-hand side, used only when WheelImperfections::needs_general_rhs(): the ideal
// wheels keep gyrostat_rhs (dynamics.cpp), untouched, so the assignment's runs stay bit-identical.
//
// References: [1] Markley & Crassidis (2014) Sec. 3.3.5 (Eq. 3.147-3.150: H = J w + sum_k h_k a_k for wheels on
//   general axes a_k; dH/dt|_b = L - w x H; each wheel's axial equation); [2] Hughes (1986) Ch. 3 (gyrostat);
//   [3] wheel_model.hpp (the friction torques f_k).
// State x (10), as dynamics.hpp: q_b_i (w, x, y, z) | w_b_bi [rad/s] | Omega [rad/s], each wheel's speed relative
// to the body about its own real axis a_k (A = [a_1 a_2 a_3], columns unit vectors in body components).
// J_b is the whole spacecraft's inertia, rotors included (as if locked); J_rw each rotor's axial inertia.
// Derivation:
//   total momentum   H_b = J_b w + J_rw A Omega                                                     [1, Eq. 3.147]
//   body             dH_b/dt = tau_ext - w x H_b      (friction and motor torques are internal)     [1, Eq. 3.148]
//   rotor k (axisymmetric, axial component of its own Euler equation; a_k fixed in the body, so
//   d/dt(a_k . w) = a_k . dw/dt):      J_rw (dOmega_k/dt + a_k . dw/dt) = tau_k - f_k                 [1, Eq. 3.150]
//   so dOmega/dt = (tau - f)/J_rw - A^T dw/dt, and J_b dw/dt + J_rw A dOmega/dt = tau_ext - w x H gives
//     (J_b - J_rw A A^T) dw/dt = tau_ext - A (tau - f) - w x H_b.
//   With A = I and f = 0 this is dynamics.hpp's (J_b - J_rw I) dw/dt = tau_ext - tau - w x H_b.
// Speed limit (plant.hpp): the clamp is in each wheel's own coordinate Omega_k, which these equations give
//   directly. A clamped wheel k keeps dOmega_k/dt = 0, so its net axial torque is tau_k - f_k = J_rw a_k . dw/dt;
//   with P = diag(clamped) the system becomes
//     (J_b - J_rw A (I - P) A^T) dw/dt = tau_ext - A (I - P)(tau - f) - w x H_b,
//   and the motor torque that holds the clamped wheel is tau_k = J_rw a_k . dw/dt + f_k (applied_wheel_torque_
//   general). With A = I, P the clamp mask, f = 0 this is BodyParams::M_inv(mask) of dynamics.hpp.
// Invariants (tau_ext = 0): D_i_b H_b always (friction is internal); with the motors off and no friction also
//   T = 1/2 w.J_b w + J_rw w.(A Omega) + 1/2 J_rw |Omega|^2 (each rotor's kinetic energy 1/2 (w + Omega_k a_k).
//   I_k (w + Omega_k a_k) with I_k a_k = J_rw a_k, its rest counted in J_b); with friction dT/dt = -f . Omega <= 0
//   (for motors off: the bearings dissipate). External torques as in dynamics.cpp: the coils' m x D_b_i b_i(t)
//   plus the disturbance torques when HeldInputs::dist is set.
#pragma once
#include "adcs/dynamics.hpp"
#include "adcs/types.hpp"
#include "adcs/wheel_model.hpp"

namespace adcs {

/// The right-hand side with real axes and friction (see the header). Assumes a finite state, valid parameters and
/// J_b - J_rw A (I - P) A^T positive definite (check_general_inertia); q need not be exactly unit.
/// `M_inv` (optional): the 8 inverses general_system_inverse(p, w.axes, mask), mask = 0..7, computed once (the
/// same bits as computing them at each call, which is what a null does).
void gyrostat_rhs_general(const BodyParams& p, const WheelImperfections& w, const HeldInputs& u, double t,
                          const double* x, double* xdot, const Mat3* M_inv = nullptr);
/// The same in Eigen's vector statements (the reference that tests hold gyrostat_rhs_general to, bit for bit;
/// gyrostat_rhs_general is its statements written out in scalars, and takes it when M_inv is null).
void gyrostat_rhs_general_eigen(const BodyParams& p, const WheelImperfections& w, const HeldInputs& u, double t,
                                const double* x, double* xdot, const Mat3* M_inv = nullptr);
/// The motor torques actually applied in state x (clamped wheels: J_rw a_k . dw/dt + f_k), N m.
Vec3 applied_wheel_torque_general(const BodyParams& p, const WheelImperfections& w, const HeldInputs& u, double t,
                                  const double* x, const Mat3* M_inv = nullptr);
/// (J_b - J_rw A (I - P) A^T)^-1 for the clamp pattern P of clamp_mask (bit k: wheel k clamped).
Mat3 general_system_inverse(const BodyParams& p, const Mat3& axes, int clamp_mask);
/// Throws ConfigError unless J_b - J_rw A (I - P) A^T is positive definite for every clamp pattern P.
void check_general_inertia(const BodyParams& p, const Mat3& axes);

/// The wheels' momentum in body components, J_rw A Omega (N m s).
inline Vec3 wheel_momentum_b(double J_rw, const Mat3& axes, const Vec3& Omega) { return J_rw * (axes * Omega); }
/// Inertial angular momentum D_i_b H_b (N m s) and kinetic energy T (J) with real axes.
Vec3 inertial_momentum_general(const BodyParams& p, const Mat3& axes, const double* x);
double kinetic_energy_general(const BodyParams& p, const Mat3& axes, const double* x);

}  // namespace adcs
