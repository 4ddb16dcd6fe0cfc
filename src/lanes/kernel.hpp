// lanes/kernel.hpp — the plant's control period in SIMD lanes, one run per lane (plant_lanes.hpp), as a template
// over the vector type V of L doubles (GCC's vector extension: + - * / are each lane's IEEE operations). Included
// by plant_lanes.cpp (V of 2 doubles, SSE2) and lanes/avx.cpp (4 doubles, compiled for AVX and called only where
// the CPU has it); everything here has internal linkage, so the two instantiations never meet at link time. The
// including file declares `V vsqrt(V)` first.
//
// Each lane does the scalar code's operations in its order: gyrostat_rhs_plain (dynamics.cpp) with no wheel
// clamped, and Rk4Integrator::step (integrator.cpp); no multiply-add is fused (-ffp-contract=off on these files).
#pragma once
#include <cstring>

#include "lanes/inputs.hpp"

namespace adcs {
namespace {

template <class V>
inline V splat(double a) {
  return V{} + a;
}
template <class V, int L>
inline V load(const double (&a)[L]) {
  static_assert(sizeof(V) == sizeof a, "one double per lane");
  V v;
  std::memcpy(&v, a, sizeof v);
  return v;
}

/// The loop-invariant inputs of a period, in registers' shape.
template <class V, int L>
struct VInputs {
  explicit VInputs(const LaneInputs<L>& in) : t0(load<V, L>(in.t0)), J_rw(load<V, L>(in.J_rw)) {
    for (int k = 0; k < 3; ++k) {
      b[k] = load<V, L>(in.b[k]);
      b_rate[k] = load<V, L>(in.b_rate[k]);
      m[k] = load<V, L>(in.m[k]);
      tau[k] = load<V, L>(in.tau[k]);
    }
    for (int k = 0; k < 9; ++k) {
      J[k] = load<V, L>(in.J[k]);
      M[k] = load<V, L>(in.M[k]);
    }
  }
  V t0, J_rw, b[3], b_rate[3], m[3], tau[3], J[9], M[9];
};

/// gyrostat_rhs_plain (dynamics.cpp) with clamp_mask 0, statement for statement: keep the two in step.
template <class V, int L>
inline void lanes_rhs(const VInputs<V, L>& in, V t, const V* x, V* xdot) {
  const V qw = x[0], qx = x[1], qy = x[2], qz = x[3];
  const V qn = vsqrt((qx * qx + qz * qz) + (qy * qy + qw * qw));
  const V cw = qw / qn, cx = -(qx / qn), cy = -(qy / qn), cz = -(qz / qn);  // the normalised conjugate
  const V dt = t - in.t0;
  const V vx = in.b[0] + dt * in.b_rate[0], vy = in.b[1] + dt * in.b_rate[1], vz = in.b[2] + dt * in.b_rate[2];
  V ux = cy * vz - cz * vy, uy = cz * vx - cx * vz, uz = cx * vy - cy * vx;
  ux += ux;
  uy += uy;
  uz += uz;
  const V bx = (vx + cw * ux) + (cy * uz - cz * uy), by = (vy + cw * uy) + (cz * ux - cx * uz),
          bz = (vz + cw * uz) + (cx * uy - cy * ux);  // b_b = D_b_i b_i
  const V mx = in.m[0], my = in.m[1], mz = in.m[2];
  const V tx = my * bz - mz * by, ty = mz * bx - mx * bz, tz = mx * by - my * bx;  // m x b_b
  const V wx = x[4], wy = x[5], wz = x[6];
  const V* J = in.J;
  const V Hx = ((J[0] * wx + J[1] * wy) + J[2] * wz) + in.J_rw * x[7];
  const V Hy = ((J[3] * wx + J[4] * wy) + J[5] * wz) + in.J_rw * x[8];
  const V Hz = (J[6] * wx + (J[7] * wy + J[8] * wz)) + in.J_rw * x[9];
  const V fx = in.tau[0], fy = in.tau[1], fz = in.tau[2];
  const V rx = (tx - fx) - (wy * Hz - wz * Hy), ry = (ty - fy) - (wz * Hx - wx * Hz), rz = (tz - fz) - (wx * Hy - wy * Hx);
  const V* M = in.M;
  const V ax = (M[0] * rx + M[1] * ry) + M[2] * rz;
  const V ay = (M[3] * rx + M[4] * ry) + M[5] * rz;
  const V az = M[6] * rx + (M[7] * ry + M[8] * rz);
  const V half = splat<V>(0.5);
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

template <class V, int L>
inline void lanes_rhs_once(const LaneInputs<L>& raw, double t, double (&x)[lane_state][L],
                           double (&xdot)[lane_state][L]) {
  const VInputs<V, L> in(raw);
  V X[lane_state], D[lane_state];
  for (int i = 0; i < lane_state; ++i) X[i] = load<V, L>(x[i]);
  lanes_rhs<V, L>(in, splat<V>(t), X, D);
  for (int i = 0; i < lane_state; ++i) std::memcpy(xdot[i], &D[i], sizeof D[i]);
}

/// m equal RK4 steps of h from t, in place: Rk4Integrator::step(t + h j, h)'s statements in their order
/// (x + 0.5 * h * k is x + (0.5 h) k; h / 6.0 * (k1 + 2 k2 + 2 k3 + k4) sums from the left).
template <class V, int L>
inline void lanes_rk4(const LaneInputs<L>& raw, double t, double h, long m, double (&xs)[lane_state][L]) {
  const VInputs<V, L> in(raw);
  constexpr int n = lane_state;
  V x[n], k1[n], k2[n], k3[n], k4[n], tmp[n];
  for (int i = 0; i < n; ++i) x[i] = load<V, L>(xs[i]);
  const V half_h = splat<V>(0.5 * h), h_v = splat<V>(h), sixth = splat<V>(h / 6.0), two = splat<V>(2.0);
  for (long j = 0; j < m; ++j) {
    const double tj = t + h * static_cast<double>(j);
    lanes_rhs<V, L>(in, splat<V>(tj), x, k1);
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + half_h * k1[i];
    lanes_rhs<V, L>(in, splat<V>(tj + 0.5 * h), tmp, k2);
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + half_h * k2[i];
    lanes_rhs<V, L>(in, splat<V>(tj + 0.5 * h), tmp, k3);
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + h_v * k3[i];
    lanes_rhs<V, L>(in, splat<V>(tj + h), tmp, k4);
    for (int i = 0; i < n; ++i) x[i] += sixth * (((k1[i] + two * k2[i]) + two * k3[i]) + k4[i]);
  }
  for (int i = 0; i < n; ++i) std::memcpy(xs[i], &x[i], sizeof x[i]);
}

}  // namespace
}  // namespace adcs
