// plant_pair.hpp — two runs' plants over a control period at once, one run per SIMD lane.
//
// A control period of the plant is a chain: each RK4 stage needs the last one's state, through a square root and
// divisions, so a core does little else while one run's period goes on. Two independent runs in the two lanes of
// one SSE2 register cost about what one does. A campaign's worker runs its cases two at a time this way
// (RunLoop::advance_pair), where both plants are in their common period: the undisturbed gyrostat (the
// assignment's and every campaign case's), no wheel at its limit or able to reach it before the period ends,
// the fixed-step RK4, the same instants.
//
// Each lane does the scalar code's operations in its order: gyrostat_rhs's plain form (dynamics.cpp) with no
// wheel clamped, and Rk4Integrator's step (integrator.cpp); no multiply-add is fused (-ffp-contract=off on these
// files). So each run gets the bits it gets alone (tests/test_plant_pair.cpp: random states and inputs lane by
// lane, and whole campaigns against their cases run alone).
#pragma once
#include "adcs/dynamics.hpp"

namespace adcs {

/// Lane l: run l's parameters and held inputs (no disturbance torques, no wheel clamped).
struct PlantLanes {
  const BodyParams* body[2];
  const HeldInputs* u[2];
};

/// gyrostat_rhs(*p.body[l], *p.u[l], t, x[l], xdot[l]) of both lanes, bit for bit, for their common case (above).
void gyrostat_rhs_lanes(const PlantLanes& p, double t, const double* const x[2], double* const xdot[2]);

/// m equal RK4 steps of h from t of both states (state_size each), in place: what Rk4Integrator::advance does
/// from t to t + m h with gyrostat_rhs, bit for bit per lane.
void rk4_lanes(const PlantLanes& p, double t, double h, long m, double* xa, double* xb);

}  // namespace adcs
