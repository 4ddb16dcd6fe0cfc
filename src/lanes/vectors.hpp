// lanes/vectors.hpp — the vector types of the environment's SIMD lanes (GCC/Clang vector extensions): W doubles
// in one register (type) and the W 64-bit lanes a comparison of two of them gives (mask: -1 true, 0 false).
// From one source they compile to SSE2, AVX2 or AVX-512 instructions, whichever target the function that uses
// them has (igrf.cpp's batched and single-point kernels, sgp4.cpp's near-Earth kernel, the Newton steps of
// orbit.cpp's Kepler equation and geodesy.cpp's geodetic point). Besides the types, only always-inlined operations
// of internal linkage (LaneOps) and the CPU check that chooses the lanes, so that nothing here is compiled for
// another target than its caller's.
#pragma once

#if defined(__GNUC__)
namespace adcs {
namespace detail {

template <int W>
struct LanesOf;
template <>
struct LanesOf<2> {
  typedef double type __attribute__((vector_size(16)));
  typedef long long mask __attribute__((vector_size(16)));
};
template <>
struct LanesOf<4> {
  typedef double type __attribute__((vector_size(32)));
  typedef long long mask __attribute__((vector_size(32)));
};
template <>
struct LanesOf<8> {
  typedef double type __attribute__((vector_size(64)));
  typedef long long mask __attribute__((vector_size(64)));
};

}  // namespace detail

namespace {
/// A few lane-wise operations the vector extensions lack, always inlined into their caller (so compiled for its
/// target; internal linkage, so no copy of them is shared with another file): each lane's result is the scalar
/// function's. The reductions are a bitwise AND or OR of the lanes, not a branch a lane.
template <int W>
struct LaneOps {
  using V = typename detail::LanesOf<W>::type;
  using M = typename detail::LanesOf<W>::mask;  // a comparison's lanes: -1 true, 0 false
  static inline __attribute__((always_inline)) void load(const double* p, V& v) { __builtin_memcpy(&v, p, sizeof v); }
  static inline __attribute__((always_inline)) void store(const V& v, double* p) { __builtin_memcpy(p, &v, sizeof v); }
  static inline __attribute__((always_inline)) bool all(const M& m) {
    long long r = -1;
    for (int l = 0; l < W; ++l) r &= m[l];
    return r != 0;
  }
  static inline __attribute__((always_inline)) bool any(const M& m) {
    long long r = 0;
    for (int l = 0; l < W; ++l) r |= m[l];
    return r != 0;
  }
  static inline __attribute__((always_inline)) void abs(const V& x, V& out) {  // std::fabs: the sign bit cleared
    M b;
    __builtin_memcpy(&b, &x, sizeof b);
    b &= static_cast<long long>(0x7fffffffffffffffULL);
    __builtin_memcpy(&out, &b, sizeof out);
  }
  static inline __attribute__((always_inline)) void sqrt(const V& x, V& out) {  // (one instruction with
    for (int l = 0; l < W; ++l) out[l] = __builtin_sqrt(x[l]);                // -fno-math-errno)
  }
};

#if defined(__x86_64__)
/// Whether this CPU runs the environment's W-lane kernels: 8 with AVX-512F, 4 with AVX2 and FMA (0: the scalar
/// code, always). Each file that has such kernels reads it once at start-up.
inline bool cpu_runs_lanes(int w) {
  __builtin_cpu_init();
  if (w == 8) return __builtin_cpu_supports("avx512f") != 0;
  if (w == 4) return __builtin_cpu_supports("avx2") != 0 && __builtin_cpu_supports("fma") != 0;
  return w == 0;
}
/// The widest of them: 8, 4 or 0.
inline int cpu_lanes() { return cpu_runs_lanes(8) ? 8 : cpu_runs_lanes(4) ? 4 : 0; }
#endif
}  // namespace
}  // namespace adcs
#endif
