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
    disturbance_sum_at(u, t, x, c, b_b.data(), d);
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

void gyrostat_rhs_general_eigen(const BodyParams& p, const WheelImperfections& wi, const HeldInputs& u, double t,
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

// The right-hand side written out in scalars: the statements of body_rates and gyrostat_rhs_general_eigen above
// with Eigen's order of operations kept exactly, so the same bits (tests/test_dynamics.cpp compares them over random
// states, axes, friction, every clamp pattern, with and without disturbance torques), without Eigen's
// temporaries. Eigen 3.4's orders (SSE2 pairs), as dynamics.cpp's scalar right-hand side: a 3x3 matrix times a
// vector ((a0 + a1) + a2) in rows 0 and 1 and a0 + (a1 + a2) in row 2; the transposed matrix times a vector
// as a dot product per column, ((a0 + a1) + a2); a scalar times a product, s (A v), as (s A) v (found by
// comparing the candidates bit for bit).
namespace {
inline void mat_vec(const Mat3& M, const double* v, double* out) {
  out[0] = (M(0, 0) * v[0] + M(0, 1) * v[1]) + M(0, 2) * v[2];
  out[1] = (M(1, 0) * v[0] + M(1, 1) * v[1]) + M(1, 2) * v[2];
  out[2] = M(2, 0) * v[0] + (M(2, 1) * v[1] + M(2, 2) * v[2]);
}
inline void mat_t_vec(const Mat3& M, const double* v, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = (M(0, i) * v[0] + M(1, i) * v[1]) + M(2, i) * v[2];
}
}  // namespace

void gyrostat_rhs_general(const BodyParams& p, const WheelImperfections& wi, const HeldInputs& u, double t,
                          const double* x, double* xdot, const Mat3* M_inv) {
  if (!M_inv) return gyrostat_rhs_general_eigen(p, wi, u, t, x, xdot, M_inv);  // the inverse computed per call
  const double qw = x[0], qx = x[1], qy = x[2], qz = x[3];
  const double wx = x[4], wy = x[5], wz = x[6];
  double c[4], b_b[3];
  disturbance_frame(u, t, x, c, b_b);  // c = q.normalized().conjugate(), b_b = c * b_i(t)
  const double mx = u.m_mtq_b[0], my = u.m_mtq_b[1], mz = u.m_mtq_b[2];
  double te[3] = {my * b_b[2] - mz * b_b[1], mz * b_b[0] - mx * b_b[2], mx * b_b[1] - my * b_b[0]};  // tau_ext
  if (u.dist) {
    double d[3];
    disturbance_sum_at(u, t, x, c, b_b, d);
    for (int k = 0; k < 3; ++k) te[k] += d[k];
  }
  const Mat3& A = wi.axes;
  const double w[3] = {wx, wy, wz};
  // H = J_b w + J_rw (A Omega): Eigen takes the scalar into the matrix, (J_rw A) Omega
  Mat3 sA;
  for (int k = 0; k < 9; ++k) sA.data()[k] = p.J_rw * A.data()[k];
  double Jw[3], sAO[3];
  mat_vec(p.J_b, w, Jw);
  mat_vec(sA, x + 7, sAO);
  const double H[3] = {Jw[0] + sAO[0], Jw[1] + sAO[1], Jw[2] + sAO[2]};
  const Vec3 f = wheel_friction_torque(wi, Vec3(x[7], x[8], x[9]));
  const int mask = u.clamp_mask;
  double tn[3];  // tau_net
  for (int k = 0; k < 3; ++k) tn[k] = (mask & (1 << k)) ? 0.0 : u.tau_rw_b[k] - f[k];
  double At[3];
  mat_vec(A, tn, At);
  const double r[3] = {(te[0] - At[0]) - (wy * H[2] - wz * H[1]), (te[1] - At[1]) - (wz * H[0] - wx * H[2]),
                       (te[2] - At[2]) - (wx * H[1] - wy * H[0])};
  double wdot[3], axial[3];
  mat_vec(M_inv[mask & 7], r, wdot);
  mat_t_vec(A, wdot, axial);
  xdot[0] = 0.5 * -((qx * wx + qy * wy) + qz * wz);  // quat_derivative
  xdot[1] = 0.5 * (qw * wx + (qy * wz - qz * wy));
  xdot[2] = 0.5 * (qw * wy + (qz * wx - qx * wz));
  xdot[3] = 0.5 * (qw * wz + (qx * wy - qy * wx));
  for (int k = 0; k < 3; ++k) {
    xdot[4 + k] = wdot[k];
    xdot[7 + k] = (mask & (1 << k)) ? 0.0 : tn[k] / p.J_rw - axial[k];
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
