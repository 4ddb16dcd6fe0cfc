// plant_pair.cpp — two runs' plants in the two lanes of a SIMD register (see plant_pair.hpp).
#include "adcs/plant_pair.hpp"

#include <emmintrin.h>

namespace adcs {
namespace {

// Two doubles, lane 0 and lane 1 (GCC's vector extension: + - * / are the lanes' IEEE operations).
typedef double v2 __attribute__((vector_size(16)));

inline v2 both(double a) { return v2{a, a}; }
inline v2 lanes(double a, double b) { return v2{a, b}; }
inline v2 vsqrt(v2 a) { return static_cast<v2>(_mm_sqrt_pd(static_cast<__m128d>(a))); }

/// The loop-invariant inputs of a period, lane by lane.
struct Inputs {
  v2 t0, b[3], b_rate[3], m[3], tau[3], J[9], J_rw, M[9];
};

Inputs gather(const PlantLanes& p) {
  Inputs in;
  const HeldInputs &ua = *p.u[0], &ub = *p.u[1];
  in.t0 = lanes(ua.t0, ub.t0);
  for (int k = 0; k < 3; ++k) {
    in.b[k] = lanes(ua.b_i[k], ub.b_i[k]);
    in.b_rate[k] = lanes(ua.b_i_rate[k], ub.b_i_rate[k]);
    in.m[k] = lanes(ua.m_mtq_b[k], ub.m_mtq_b[k]);
    in.tau[k] = lanes(ua.tau_rw_b[k], ub.tau_rw_b[k]);
  }
  const Mat3 &Ja = p.body[0]->J_b, &Jb = p.body[1]->J_b, &Ma = p.body[0]->M_inv(0), &Mb = p.body[1]->M_inv(0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      in.J[3 * r + c] = lanes(Ja(r, c), Jb(r, c));
      in.M[3 * r + c] = lanes(Ma(r, c), Mb(r, c));
    }
  in.J_rw = lanes(p.body[0]->J_rw, p.body[1]->J_rw);
  return in;
}

/// gyrostat_rhs_plain (dynamics.cpp) with clamp_mask 0, statement for statement: keep the two in step.
inline void rhs(const Inputs& in, v2 t, const v2* x, v2* xdot) {
  const v2 qw = x[0], qx = x[1], qy = x[2], qz = x[3];
  const v2 qn = vsqrt((qx * qx + qz * qz) + (qy * qy + qw * qw));
  const v2 cw = qw / qn, cx = -(qx / qn), cy = -(qy / qn), cz = -(qz / qn);  // the normalised conjugate
  const v2 dt = t - in.t0;
  const v2 vx = in.b[0] + dt * in.b_rate[0], vy = in.b[1] + dt * in.b_rate[1], vz = in.b[2] + dt * in.b_rate[2];
  v2 ux = cy * vz - cz * vy, uy = cz * vx - cx * vz, uz = cx * vy - cy * vx;
  ux += ux;
  uy += uy;
  uz += uz;
  const v2 bx = (vx + cw * ux) + (cy * uz - cz * uy), by = (vy + cw * uy) + (cz * ux - cx * uz),
           bz = (vz + cw * uz) + (cx * uy - cy * ux);  // b_b = D_b_i b_i
  const v2 mx = in.m[0], my = in.m[1], mz = in.m[2];
  const v2 tx = my * bz - mz * by, ty = mz * bx - mx * bz, tz = mx * by - my * bx;  // m x b_b
  const v2 wx = x[4], wy = x[5], wz = x[6];
  const v2* J = in.J;
  const v2 Hx = ((J[0] * wx + J[1] * wy) + J[2] * wz) + in.J_rw * x[7];
  const v2 Hy = ((J[3] * wx + J[4] * wy) + J[5] * wz) + in.J_rw * x[8];
  const v2 Hz = (J[6] * wx + (J[7] * wy + J[8] * wz)) + in.J_rw * x[9];
  const v2 fx = in.tau[0], fy = in.tau[1], fz = in.tau[2];
  const v2 rx = (tx - fx) - (wy * Hz - wz * Hy), ry = (ty - fy) - (wz * Hx - wx * Hz), rz = (tz - fz) - (wx * Hy - wy * Hx);
  const v2* M = in.M;
  const v2 ax = (M[0] * rx + M[1] * ry) + M[2] * rz;
  const v2 ay = (M[3] * rx + M[4] * ry) + M[5] * rz;
  const v2 az = M[6] * rx + (M[7] * ry + M[8] * rz);
  const v2 half = both(0.5);
  xdot[0] = half * -((qx * wx + qy * wy) + qz * wz);
  xdot[1] = half * (qw * wx + (qy * wz - qz * wy));
  xdot[2] = half * (qw * wy + (qz * wx - qx * wz));
  xdot[3] = half * (qw * wz + (qx * wy - qy * wx));
  xdot[4] = ax;
  xdot[5] = ay;
  xdot[6] = az;
  xdot[7] = fx / in.J_rw - ax;
  xdot[8] = fy / in.J_rw - ay;
  xdot[9] = fz / in.J_rw - az;
}

}  // namespace

void gyrostat_rhs_lanes(const PlantLanes& p, double t, const double* const x[2], double* const xdot[2]) {
  const Inputs in = gather(p);
  v2 X[state_size], D[state_size];
  for (int i = 0; i < state_size; ++i) X[i] = lanes(x[0][i], x[1][i]);
  rhs(in, both(t), X, D);
  for (int i = 0; i < state_size; ++i) {
    xdot[0][i] = D[i][0];
    xdot[1][i] = D[i][1];
  }
}

void rk4_lanes(const PlantLanes& p, double t, double h, long m, double* xa, double* xb) {
  const Inputs in = gather(p);
  constexpr int n = state_size;
  v2 x[n], k1[n], k2[n], k3[n], k4[n], tmp[n];
  for (int i = 0; i < n; ++i) x[i] = lanes(xa[i], xb[i]);
  // Rk4Integrator::step(t + h j, h), its statements in their order: x + 0.5 * h * k is x + (0.5 h) k, and
  // h / 6.0 * (k1 + 2 k2 + 2 k3 + k4) sums from the left
  const v2 half_h = both(0.5 * h), h_v = both(h), sixth = both(h / 6.0), two = both(2.0);
  for (long j = 0; j < m; ++j) {
    const double tj = t + h * static_cast<double>(j);
    rhs(in, both(tj), x, k1);
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + half_h * k1[i];
    rhs(in, both(tj + 0.5 * h), tmp, k2);
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + half_h * k2[i];
    rhs(in, both(tj + 0.5 * h), tmp, k3);
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + h_v * k3[i];
    rhs(in, both(tj + h), tmp, k4);
    for (int i = 0; i < n; ++i) x[i] += sixth * (((k1[i] + two * k2[i]) + two * k3[i]) + k4[i]);
  }
  for (int i = 0; i < n; ++i) {
    xa[i] = x[i][0];
    xb[i] = x[i][1];
  }
}

}  // namespace adcs
