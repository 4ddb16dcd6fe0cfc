// lanes/inputs.hpp — what the plant's period in SIMD lanes reads (lanes/kernel.hpp), in plain doubles, lane-minor:
// no Eigen or other inline code here, so that lanes/avx.cpp (compiled for AVX) shares no inline function with
// the rest of the library (a linker could otherwise keep its AVX copy for every caller).
#pragma once

namespace adcs {

constexpr int lane_state = 10;  // state_size (dynamics.hpp): q (4), w (3), Omega (3)

/// Lane l's held inputs and body parameters (no disturbance torques, no wheel clamped).
template <int L>
struct LaneInputs {
  double t0[L], b[3][L], b_rate[3][L], m[3][L], tau[3][L], J[9][L], J_rw[L], M[9][L];
};

/// lanes_rk4 of 4 lanes, compiled for AVX (lanes/avx.cpp): call it only where plant_lanes_avx() (plant_lanes.hpp).
void rk4_lanes4_avx(const LaneInputs<4>& in, double t, double h, long m, double (&x)[lane_state][4]);
void rhs_lanes4_avx(const LaneInputs<4>& in, double t, double (&x)[lane_state][4], double (&xdot)[lane_state][4]);
/// Whether lanes/avx.cpp was compiled for AVX (false: its kernels are stubs, never to be called).
bool lanes_avx_compiled();

}  // namespace adcs
