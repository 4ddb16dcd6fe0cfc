// plant_lanes.hpp — several runs' plants over a control period at once, one run per SIMD lane.
//
// A control period of the plant is a chain: each RK4 stage needs the last one's state, through a square root and
// divisions, so a core does little else while one run's period goes on. Independent runs in the lanes of one
// register cost about what one does: two in SSE2's 128 bits (any x86-64), four in AVX's 256 where the CPU has it
// (chosen at run time; elsewhere two pairs). A campaign's worker runs its cases four at a time this way
// (run_case_group, RunLoop::advance_lanes), the plants that are in their common period: the undisturbed gyrostat
// (the assignment's and every campaign case's), no wheel at its limit or able to reach it before the period
// ends, the fixed-step RK4, the same instants.
//
// Each lane does the scalar code's operations in its order (src/lanes/kernel.hpp): gyrostat_rhs's plain form
// (dynamics.cpp) with no wheel clamped, and Rk4Integrator's step (integrator.cpp); no multiply-add is fused
// (-ffp-contract=off on these files). So each run gets the bits it gets alone (tests/test_plant_lanes.cpp:
// random states and inputs lane by lane, and whole campaign cases against the cases run alone).
#pragma once
#include "adcs/dynamics.hpp"

namespace adcs {

constexpr int max_plant_lanes = 4;

/// Lanes 0 .. n-1 (1 <= n <= max_plant_lanes, else std::invalid_argument): run l's parameters and held inputs
/// (no disturbance torques, no wheel clamped).
struct PlantLanes {
  int n = 0;
  const BodyParams* body[max_plant_lanes] = {};
  const HeldInputs* u[max_plant_lanes] = {};
  bool allow_avx = true;  // false: SSE2 pairs even where AVX runs (the tests hold both paths to the same bits)
};

/// gyrostat_rhs(*p.body[l], *p.u[l], t, x[l], xdot[l]) of each lane, bit for bit, for their common case (above).
void gyrostat_rhs_lanes(const PlantLanes& p, double t, const double* const x[], double* const xdot[]);

/// m equal RK4 steps of h from t of each lane's state x[l] (state_size each) into out[l]: what
/// Rk4Integrator::advance does from t to t + m h with gyrostat_rhs, bit for bit per lane.
void rk4_lanes(const PlantLanes& p, double t, double h, long m, const double* const x[], double* const out[]);

/// Whether 4 lanes run in one AVX register here (else as two SSE2 pairs); the same bits either way.
bool plant_lanes_avx();

}  // namespace adcs
