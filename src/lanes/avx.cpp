// lanes/avx.cpp — the plant's period in 4 lanes of one 256-bit AVX register (lanes/kernel.hpp). Compiled with
// -mavx (no FMA: each lane's operations and roundings are the scalar code's); called only where
// plant_lanes_avx() (plant_lanes.cpp: the CPU's check and the dispatch, compiled for the baseline x86-64;
// elsewhere 4 lanes run as two SSE2 pairs). Built without AVX (another compiler or architecture), the kernels
// are stubs and lanes_avx_compiled() says so, so that they are never called.
#include "lanes/inputs.hpp"

#if defined(__AVX__)
#include <immintrin.h>

namespace adcs {
namespace {
typedef double V4 __attribute__((vector_size(32)));
inline V4 vsqrt(V4 a) { return static_cast<V4>(_mm256_sqrt_pd(static_cast<__m256d>(a))); }
}  // namespace
}  // namespace adcs

#include "lanes/kernel.hpp"

namespace adcs {
void rk4_lanes4_avx(const LaneInputs<4>& in, double t, double h, long m, double (&x)[lane_state][4]) {
  lanes_rk4<V4, 4>(in, t, h, m, x);
}
void rhs_lanes4_avx(const LaneInputs<4>& in, double t, double (&x)[lane_state][4], double (&xdot)[lane_state][4]) {
  lanes_rhs_once<V4, 4>(in, t, x, xdot);
}
bool lanes_avx_compiled() { return true; }
}  // namespace adcs

#else  // not compiled for AVX (another architecture): never available

namespace adcs {
void rk4_lanes4_avx(const LaneInputs<4>&, double, double, long, double (&)[lane_state][4]) {}
void rhs_lanes4_avx(const LaneInputs<4>&, double, double (&)[lane_state][4], double (&)[lane_state][4]) {}
bool lanes_avx_compiled() { return false; }
}  // namespace adcs
#endif
