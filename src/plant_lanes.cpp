// plant_lanes.cpp — several runs' plants in the lanes of SIMD registers (see plant_lanes.hpp): 2 lanes in SSE2
// here, 4 in AVX in lanes/avx.cpp where the CPU has it; the dispatch.
#include "adcs/plant_lanes.hpp"

#include <emmintrin.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "lanes/inputs.hpp"

namespace adcs {
namespace {
typedef double V2 __attribute__((vector_size(16)));
inline V2 vsqrt(V2 a) { return static_cast<V2>(_mm_sqrt_pd(static_cast<__m128d>(a))); }
}  // namespace
}  // namespace adcs

#include "lanes/kernel.hpp"

namespace adcs {
namespace {

static_assert(lane_state == state_size, "lanes/inputs.hpp's state is the gyrostat's");

/// Lanes `first` .. `first + L - 1` of p into L lanes; a lane past p.n repeats lane `first` (its result unused).
template <int L>
LaneInputs<L> gather(const PlantLanes& p, int first) {
  LaneInputs<L> in;
  for (int l = 0; l < L; ++l) {
    const int s = first + l < p.n ? first + l : first;
    const HeldInputs& u = *p.u[s];
    const BodyParams& b = *p.body[s];
    in.t0[l] = u.t0;
    for (int k = 0; k < 3; ++k) {
      in.b[k][l] = u.b_i[k];
      in.b_rate[k][l] = u.b_i_rate[k];
      in.m[k][l] = u.m_mtq_b[k];
      in.tau[k][l] = u.tau_rw_b[k];
    }
    const Mat3 &J = b.J_b, &M = b.M_inv(0);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        in.J[3 * r + c][l] = J(r, c);
        in.M[3 * r + c][l] = M(r, c);
      }
    in.J_rw[l] = b.J_rw;
  }
  return in;
}

/// kernel(inputs, X) on lanes `first` ..: X holds their states, lane-minor, in; the kernel leaves its results
/// there, which go to out.
template <int L, class Kernel>
void in_lanes(const PlantLanes& p, int first, const double* const x[], double* const out[], Kernel&& kernel) {
  const LaneInputs<L> in = gather<L>(p, first);
  double X[lane_state][L];
  for (int l = 0; l < L; ++l) {
    const double* xl = x[first + l < p.n ? first + l : first];
    for (int i = 0; i < lane_state; ++i) X[i][l] = xl[i];
  }
  kernel(in, X);
  for (int l = 0; l < L && first + l < p.n; ++l) {
    double* ol = out[first + l];
    for (int i = 0; i < lane_state; ++i) ol[i] = X[i][l];
  }
}

template <class Two, class Four>
void dispatch(const PlantLanes& p, const double* const x[], double* const out[], Two&& two, Four&& four) {
  if (p.n < 1 || p.n > max_plant_lanes)
    throw std::invalid_argument("PlantLanes: n = " + std::to_string(p.n) + " lanes; must be 1 to " +
                                std::to_string(max_plant_lanes));
  if (p.n > 2 && p.allow_avx && plant_lanes_avx()) {
    in_lanes<4>(p, 0, x, out, four);
    return;
  }
  for (int first = 0; first < p.n; first += 2) in_lanes<2>(p, first, x, out, two);
}

}  // namespace

bool plant_lanes_avx() {
  // the CPU and the OS run AVX (__builtin_cpu_supports checks that the OS saves the 256-bit registers), and the
  // kernels were compiled for it
  static const bool avx = lanes_avx_compiled() && __builtin_cpu_supports("avx");
  return avx;
}

void gyrostat_rhs_lanes(const PlantLanes& p, double t, const double* const x[], double* const xdot[]) {
  dispatch(
      p, x, xdot,
      [&](const LaneInputs<2>& in, double (&X)[lane_state][2]) {
        double D[lane_state][2];
        lanes_rhs_once<V2, 2>(in, t, X, D);
        std::copy(&D[0][0], &D[0][0] + lane_state * 2, &X[0][0]);
      },
      [&](const LaneInputs<4>& in, double (&X)[lane_state][4]) {
        double D[lane_state][4];
        rhs_lanes4_avx(in, t, X, D);
        std::copy(&D[0][0], &D[0][0] + lane_state * 4, &X[0][0]);
      });
}

void rk4_lanes(const PlantLanes& p, double t, double h, long m, const double* const x[], double* const out[]) {
  dispatch(
      p, x, out, [&](const LaneInputs<2>& in, double (&X)[lane_state][2]) { lanes_rk4<V2, 2>(in, t, h, m, X); },
      [&](const LaneInputs<4>& in, double (&X)[lane_state][4]) { rk4_lanes4_avx(in, t, h, m, X); });
}

}  // namespace adcs
