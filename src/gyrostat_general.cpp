// gyrostat_general.cpp — the gyrostat with real wheel axes and friction (see gyrostat_general.hpp).
#include "adcs/gyrostat_general.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "adcs/attitude.hpp"
#include "adcs/error.hpp"

namespace adcs {
namespace {
struct Rates {
  Vec3 wdot;
  Vec3 tau_net;  // tau - f of the free wheels; 0 for the clamped ones (their net torque is J_rw a_k . wdot)
  Vec3 f;        // friction torques
};

Mat3 system_matrix(const BodyParams& p, const Mat3& A, int clamp_mask) {
  Mat3 free = Mat3::Identity();
  for (int k = 0; k < 3; ++k)
    if (clamp_mask & (1 << k)) free(k, k) = 0;
  return p.J_b - p.J_rw * (A * free * A.transpose());
}

Rates body_rates(const BodyParams& p, const WheelImperfections& wi, const HeldInputs& u, double t, const double* x,
                 const Mat3* M_inv) {
  const Quat q(x[0], x[1], x[2], x[3]);  // Eigen's (w, x, y, z) constructor
  const Vec3 w(x[4], x[5], x[6]);
  const Vec3 Omega(x[7], x[8], x[9]);
  const Quat q_to_b = q.normalized().conjugate();
  const Vec3 b_b = q_to_b * u.b_i_at(t);  // D_b_i b_i
  Vec3 tau_ext = u.m_mtq_b.cross(b_b);
  if (u.dist) {  // disturbance_torques(u.dist->params, *u.J_b, q.normalized(), b_b, u.dist_env, t - u.t0).sum()
    const double c[4] = {q_to_b.w(), q_to_b.x(), q_to_b.y(), q_to_b.z()};
    double d[3];
    if (held_disturbance_applies(u, t, x)) {  // RK4's first stage: the loop's own evaluation, the same bits
      d[0] = u.dist0[0];
      d[1] = u.dist0[1];
      d[2] = u.dist0[2];
    } else {
      disturbance_torque_sum(*u.dist, *u.J_b, c, b_b.data(), u.dist_env, t - u.t0, d);
    }
    tau_ext += Vec3(d[0], d[1], d[2]);
  }
  const Mat3& A = wi.axes;
  const Vec3 H = p.J_b * w + p.J_rw * (A * Omega);  // [1, Eq. 3.147]
  const Vec3 f = wheel_friction_torque(wi, Omega);  // [3]
  Vec3 tau_net = u.tau_rw_b - f;
  for (int k = 0; k < 3; ++k)
    if (u.clamp_mask & (1 << k)) tau_net[k] = 0;
  Mat3 computed;  // only without the cached inverses
  const Mat3& Mi = M_inv ? M_inv[u.clamp_mask & 7] : (computed = system_matrix(p, A, u.clamp_mask).inverse());
  return {Mi * (tau_ext - A * tau_net - w.cross(H)), tau_net, f};
}
}  // namespace

Mat3 general_system_inverse(const BodyParams& p, const Mat3& axes, int clamp_mask) {
  return system_matrix(p, axes, clamp_mask).inverse();
}

void gyrostat_rhs_general(const BodyParams& p, const WheelImperfections& wi, const HeldInputs& u, double t,
                          const double* x, double* xdot, const Mat3* M_inv) {
  const Rates r = body_rates(p, wi, u, t, x, M_inv);
  const Vec4 qdot = quat_derivative(Vec4(x[0], x[1], x[2], x[3]), Vec3(x[4], x[5], x[6]));
  for (int k = 0; k < 4; ++k) xdot[k] = qdot[k];
  const Vec3 axial = wi.axes.transpose() * r.wdot;  // a_k . dw/dt
  for (int k = 0; k < 3; ++k) {
    xdot[4 + k] = r.wdot[k];
    xdot[7 + k] = (u.clamp_mask & (1 << k)) ? 0.0 : r.tau_net[k] / p.J_rw - axial[k];
  }
}

Vec3 applied_wheel_torque_general(const BodyParams& p, const WheelImperfections& wi, const HeldInputs& u, double t,
                                  const double* x, const Mat3* M_inv) {
  if (!u.clamp_mask) return u.tau_rw_b;  // every wheel free: the motor torques as commanded (no rates needed)
  const Rates r = body_rates(p, wi, u, t, x, M_inv);
  const Vec3 axial = wi.axes.transpose() * r.wdot;
  Vec3 tau = u.tau_rw_b;
  for (int k = 0; k < 3; ++k)
    if (u.clamp_mask & (1 << k)) tau[k] = p.J_rw * axial[k] + r.f[k];
  return tau;
}

void check_general_inertia(const BodyParams& p, const Mat3& axes) {
  for (int mask = 0; mask < 8; ++mask)
    if (Eigen::LLT<Mat3>(system_matrix(p, axes, mask)).info() != Eigen::Success)
      throw ConfigError("spacecraft inertia minus the rotors' axial inertia along the real wheel axes "
                        "(J_b - J_rw A A^T) must be positive definite");
}

Vec3 inertial_momentum_general(const BodyParams& p, const Mat3& axes, const double* x) {
  const Quat q(x[0], x[1], x[2], x[3]);
  const Vec3 w(x[4], x[5], x[6]);
  const Vec3 Omega(x[7], x[8], x[9]);
  return q.normalized() * (p.J_b * w + p.J_rw * (axes * Omega));  // D_i_b H_b
}

double kinetic_energy_general(const BodyParams& p, const Mat3& axes, const double* x) {
  const Vec3 w(x[4], x[5], x[6]);
  const Vec3 Omega(x[7], x[8], x[9]);
  return 0.5 * w.dot(p.J_b * w) + p.J_rw * w.dot(axes * Omega) + 0.5 * p.J_rw * Omega.squaredNorm();
}

}  // namespace adcs
