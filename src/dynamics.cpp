// dynamics.cpp — gyrostat equations (see dynamics.hpp for the equations and references).
#include "adcs/dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <cstring>

#include "adcs/attitude.hpp"
#include "adcs/error.hpp"

namespace adcs {

BodyParams::BodyParams(const Mat3& J, double J_rw_) : J_b(J), J_rw(J_rw_) {
  if (!J.allFinite() || (J - J.transpose()).cwiseAbs().maxCoeff() > 1e-12 * J.cwiseAbs().maxCoeff())
    throw ConfigError("spacecraft inertia must be finite and symmetric");
  if (Eigen::LLT<Mat3>(J).info() != Eigen::Success)
    throw ConfigError("spacecraft inertia must be positive definite");
  if (!(std::isfinite(J_rw) && J_rw > 0)) throw ConfigError("wheel inertia must be finite and > 0");
  for (int mask = 0; mask < 8; ++mask) {
    Mat3 M = J;
    for (int k = 0; k < 3; ++k)
      if (!(mask & (1 << k))) M(k, k) -= J_rw;
    if (Eigen::LLT<Mat3>(M).info() != Eigen::Success)
      throw ConfigError("spacecraft inertia minus the rotors' axial inertia must be positive definite");
    M_inv_[mask] = M.inverse();
  }
}

namespace {
struct Rates {
  Vec3 wdot;
  Vec3 tau_free;  // motor torques with the clamped entries zeroed
};

Rates body_rates(const BodyParams& p, const HeldInputs& u, double t, const double* x) {
  const Quat q(x[0], x[1], x[2], x[3]);  // Eigen's (w, x, y, z) constructor; q_b_i rotates body -> inertial
  const Vec3 w(x[4], x[5], x[6]);
  const Vec3 Omega(x[7], x[8], x[9]);
  const Vec3 b_b = q.normalized().conjugate() * u.b_i_at(t);  // D_b_i b_i
  Vec3 tau_mtq = u.m_mtq_b.cross(b_b);
  if (u.dist)
    tau_mtq += disturbance_torques(u.dist->params, *u.J_b, q.normalized(), b_b, u.dist_env, t - u.t0).sum();
  const Vec3 H = p.J_b * w + p.J_rw * Omega;
  Vec3 tau_free = u.tau_rw_b;
  for (int k = 0; k < 3; ++k)
    if (u.clamp_mask & (1 << k)) tau_free[k] = 0;
  return {p.M_inv(u.clamp_mask) * (tau_mtq - tau_free - w.cross(H)), tau_free};
}
}  // namespace

// The right-hand side written out in scalars: the statements of body_rates and quat_derivative above with Eigen's
// operation order kept exactly, so the results are the same bits (test_dynamics compares them over random states,
// every clamp pattern, with and without disturbance torques), at about a third of the instructions (the Eigen
// version's temporaries, Rates and loops cost ~400 per call). The disturbance torques, when any is on, come from
// disturbance_torque_sum (disturbances.cpp), written by the same rule.
// Eigen's order (3.4, SSE2 pairs): |q|^2 of the coefficients (x, y, z, w) as (x^2 + z^2) + (y^2 + w^2); a 3x3
// matrix times a vector as ((a0 + a1) + a2) in rows 0 and 1 (one pair) and a0 + (a1 + a2) in row 2 (the scalar
// tail's halving reduction); a dot product of 3-vectors ((a0 + a1) + a2); q* v as v + w uv + u x uv, uv = 2 u x v.
namespace {
// c = the normalised conjugate of x's quaternion and b_b = D_b_i b_i(t), as body_rates forms them.
inline void frame(const HeldInputs& u, double t, const double* x, double c[4], double b_b[3]) {
  // The normalised conjugate, from a one-entry memo per thread keyed on the quaternion's bits: a held attitude
  // gives RK4's stages the same bits, stage after stage and period after period (their increments round away),
  // and then the square root and the four divisions, on every stage's chain, would give the memo's bits again.
  // A pure function's memo: a hit returns exactly what the computation would. (`memo_valid`: no bit pattern may
  // serve as "nothing yet", since any can be an input.)
  thread_local bool memo_valid = false;
  thread_local double memo_q[4], memo_c[4];
  double cw, cx, cy, cz;
  if (memo_valid && std::memcmp(x, memo_q, sizeof memo_q) == 0) {
    cw = memo_c[0];
    cx = memo_c[1];
    cy = memo_c[2];
    cz = memo_c[3];
  } else {
    const double qw = x[0], qx = x[1], qy = x[2], qz = x[3];
    const double qn = std::sqrt((qx * qx + qz * qz) + (qy * qy + qw * qw));
    cw = qw / qn, cx = -(qx / qn), cy = -(qy / qn), cz = -(qz / qn);
    std::memcpy(memo_q, x, sizeof memo_q);
    memo_c[0] = cw;
    memo_c[1] = cx;
    memo_c[2] = cy;
    memo_c[3] = cz;
    memo_valid = true;
  }
  const double dt = t - u.t0;
  const double vx = u.b_i[0] + dt * u.b_i_rate[0], vy = u.b_i[1] + dt * u.b_i_rate[1],
               vz = u.b_i[2] + dt * u.b_i_rate[2];  // b_i(t)
  double ux = cy * vz - cz * vy, uy = cz * vx - cx * vz, uz = cx * vy - cy * vx;
  ux += ux;
  uy += uy;
  uz += uz;
  b_b[0] = (vx + cw * ux) + (cy * uz - cz * uy);  // b_b = D_b_i b_i
  b_b[1] = (vy + cw * uy) + (cz * ux - cx * uz);
  b_b[2] = (vz + cw * uz) + (cx * uy - cy * ux);
  c[0] = cw;
  c[1] = cx;
  c[2] = cy;
  c[3] = cz;
}

void gyrostat_rhs_plain(const BodyParams& p, const HeldInputs& u, double t, const double* x, double* xdot) {
  const double qw = x[0], qx = x[1], qy = x[2], qz = x[3];
  double c[4], b_b[3];
  frame(u, t, x, c, b_b);
  const double bx = b_b[0], by = b_b[1], bz = b_b[2];
  const double mx = u.m_mtq_b[0], my = u.m_mtq_b[1], mz = u.m_mtq_b[2];
  double tx = my * bz - mz * by, ty = mz * bx - mx * bz, tz = mx * by - my * bx;  // m x b_b
  if (u.dist) {  // + the disturbance torques (body_rates' tau_mtq += disturbance_torques(...).sum())
    double d[3];
    disturbance_sum_at(u, t, x, c, b_b, d);
    tx += d[0];
    ty += d[1];
    tz += d[2];
  }
  const double wx = x[4], wy = x[5], wz = x[6];
  const Mat3& J = p.J_b;
  const double Hx = ((J(0, 0) * wx + J(0, 1) * wy) + J(0, 2) * wz) + p.J_rw * x[7];
  const double Hy = ((J(1, 0) * wx + J(1, 1) * wy) + J(1, 2) * wz) + p.J_rw * x[8];
  const double Hz = (J(2, 0) * wx + (J(2, 1) * wy + J(2, 2) * wz)) + p.J_rw * x[9];
  const int mask = u.clamp_mask;
  const double fx = (mask & 1) ? 0.0 : u.tau_rw_b[0], fy = (mask & 2) ? 0.0 : u.tau_rw_b[1],
               fz = (mask & 4) ? 0.0 : u.tau_rw_b[2];
  const double rx = (tx - fx) - (wy * Hz - wz * Hy), ry = (ty - fy) - (wz * Hx - wx * Hz),
               rz = (tz - fz) - (wx * Hy - wy * Hx);
  const Mat3& M = p.M_inv(mask);
  const double ax = (M(0, 0) * rx + M(0, 1) * ry) + M(0, 2) * rz;
  const double ay = (M(1, 0) * rx + M(1, 1) * ry) + M(1, 2) * rz;
  const double az = M(2, 0) * rx + (M(2, 1) * ry + M(2, 2) * rz);
  xdot[0] = 0.5 * -((qx * wx + qy * wy) + qz * wz);
  xdot[1] = 0.5 * (qw * wx + (qy * wz - qz * wy));
  xdot[2] = 0.5 * (qw * wy + (qz * wx - qx * wz));
  xdot[3] = 0.5 * (qw * wz + (qx * wy - qy * wx));
  xdot[4] = ax;
  xdot[5] = ay;
  xdot[6] = az;
  if (u.wheel_accel_valid) {
    xdot[7] = (mask & 1) ? 0.0 : u.wheel_accel[0] - ax;
    xdot[8] = (mask & 2) ? 0.0 : u.wheel_accel[1] - ay;
    xdot[9] = (mask & 4) ? 0.0 : u.wheel_accel[2] - az;
  } else {
    xdot[7] = (mask & 1) ? 0.0 : fx / p.J_rw - ax;
    xdot[8] = (mask & 2) ? 0.0 : fy / p.J_rw - ay;
    xdot[9] = (mask & 4) ? 0.0 : fz / p.J_rw - az;
  }
}
}  // namespace

void disturbance_frame(const HeldInputs& u, double t, const double* x, double c[4], double b_b[3]) {
  frame(u, t, x, c, b_b);
}

bool held_disturbance_applies(const HeldInputs& u, double t, const double* x) {
  return u.dist0_valid && t == u.t0 && std::memcmp(x, u.dist0_q, sizeof u.dist0_q) == 0;
}

void disturbance_sum_at(const HeldInputs& u, double t, const double* x, const double c[4], const double b_b[3],
                        double sum_b[3]) {
  if (held_disturbance_applies(u, t, x)) {
    for (int k = 0; k < 3; ++k) sum_b[k] = u.dist0[k];
  } else {
    disturbance_torque_sum(*u.dist, *u.J_b, c, b_b, u.dist_env, t - u.t0, sum_b);
  }
}

void gyrostat_rhs_eigen(const BodyParams& p, const HeldInputs& u, double t, const double* x, double* xdot) {
  const Rates r = body_rates(p, u, t, x);
  const Vec4 qdot = quat_derivative(Vec4(x[0], x[1], x[2], x[3]), Vec3(x[4], x[5], x[6]));
  for (int k = 0; k < 4; ++k) xdot[k] = qdot[k];
  for (int k = 0; k < 3; ++k) {
    xdot[4 + k] = r.wdot[k];
    xdot[7 + k] = (u.clamp_mask & (1 << k)) ? 0.0 : r.tau_free[k] / p.J_rw - r.wdot[k];
  }
}

void gyrostat_rhs(const BodyParams& p, const HeldInputs& u, double t, const double* x, double* xdot) {
  gyrostat_rhs_plain(p, u, t, x, xdot);
}

Vec3 applied_wheel_torque(const BodyParams& p, const HeldInputs& u, double t, const double* x) {
  const Rates r = body_rates(p, u, t, x);
  Vec3 tau = r.tau_free;
  for (int k = 0; k < 3; ++k)
    if (u.clamp_mask & (1 << k)) tau[k] = p.J_rw * r.wdot[k];
  return tau;
}

Vec3 inertial_momentum(const BodyParams& p, const double* x) {
  const Quat q(x[0], x[1], x[2], x[3]);
  const Vec3 w(x[4], x[5], x[6]);
  const Vec3 Omega(x[7], x[8], x[9]);
  return q.normalized() * (p.J_b * w + p.J_rw * Omega);  // D_i_b H_b
}

double kinetic_energy(const BodyParams& p, const double* x) {
  const Vec3 w(x[4], x[5], x[6]);
  const Vec3 Omega(x[7], x[8], x[9]);
  return 0.5 * w.dot(p.J_b * w) + p.J_rw * w.dot(Omega) + 0.5 * p.J_rw * Omega.squaredNorm();
}

}  // namespace adcs
