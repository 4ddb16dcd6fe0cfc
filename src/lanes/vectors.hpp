// lanes/vectors.hpp — the vector types of the environment's SIMD lanes (GCC/Clang vector extensions): W doubles
// in one register (type) and the W 64-bit lanes a comparison of two of them gives (mask: -1 true, 0 false).
// From one source they compile to SSE2, AVX2 or AVX-512 instructions, whichever target the function that uses
// them has (igrf.cpp's batched and single-point kernels, sgp4.cpp's near-Earth kernel). Types only: no inline
// code, so nothing here can be compiled for another target than its caller's.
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
}  // namespace adcs
#endif
