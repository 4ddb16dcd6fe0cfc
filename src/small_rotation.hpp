// small_rotation.hpp — the sine and cosine of an angle carried through a Newton iteration's small steps.
//
// A Newton iteration on an angle x (Kepler's E, the geodetic foot point's beta) needs sin x and cos x at every
// iterate; its steps shrink quadratically (1e-3, 1e-7, 1e-14 rad). Rather than a libm sincos per iterate, the
// pair is turned by each step d by the angle-addition formulas, with sin d and cos d - 1 by their Taylor series
// (closed forms: sin d = d - d^3/3! + ..., cos d - 1 = -d^2/2! + ...). For |d| <= 1/64 the first omitted terms,
// d^9/9! and d^10/10!, are below 1.6e-22 and 2.5e-25, far below the 1.1e-16 ulp of the pair's values, so a turn
// adds the roundings of its few operations only (about 1 ulp each; tests/test_orbit.cpp and test_geodesy.cpp
// measure the pair against libm's sin and cos of the converged angle). Beyond 1/64 the caller takes libm's.
#pragma once
#include <cmath>

namespace adcs {
namespace detail {

inline constexpr double small_turn_max = 1.0 / 64.0;  // rad: the largest step turned by series

// (s, c) = (sin x, cos x) becomes (sin(x + d), cos(x + d)) for |d| <= small_turn_max. T: double, or a vector
// of doubles (GCC/Clang vector extensions: sgp4.cpp's lanes turn W angles at once with the same operations).
template <class T>
inline __attribute__((always_inline)) void turn_by_small_angle(T& s, T& c, const T& d) {
  constexpr double i6 = 1.0 / 6.0, i20 = 1.0 / 20.0, i42 = 1.0 / 42.0;  // 3!, 5!/3!, 7!/5!
  constexpr double i12 = 1.0 / 12.0, i30 = 1.0 / 30.0, i56 = 1.0 / 56.0;  // 4!/2!, 6!/4!, 8!/6!
  const T d2 = d * d;
  const T sd = d * (1.0 - d2 * i6 * (1.0 - d2 * i20 * (1.0 - d2 * i42)));            // sin d
  const T cm = -0.5 * d2 * (1.0 - d2 * i12 * (1.0 - d2 * i30 * (1.0 - d2 * i56)));   // cos d - 1
  const T s1 = s + (s * cm + c * sd);
  const T c1 = c + (c * cm - s * sd);
  s = s1;
  c = c1;
}

/// The sine and cosine of an angle in [-sincos_table_max, sincos_table_max] (beyond: libm's), from a table of
/// libm's sin and cos at the multiples k / 64 of [0, sincos_table_max + 1/64] turned by the rest d = |x| - k / 64
/// (exact: the two are within a factor of two; |d| <= 1/128, to the rounding of |x| 64 + 1/2), the sign of a
/// negative x's sine restored after (sin is odd, cos even). A pure function of x: the same bits wherever and in
/// whatever order it is called (its callers' files are compiled with -ffp-contract=off). Its error against the
/// true values is libm's at k / 64 (about half an ulp) plus the turn's few roundings: absolute, within 1.1e-16
/// of libm's at 2 million angles (tests/test_small_rotation.cpp); near a zero of sin or cos that is many ulps of
/// the small value itself.
inline constexpr double sincos_table_max = 6.5;  // rad: 2 pi and a little, the reduced angles of SGP4 and the Sun
inline constexpr int sincos_table_size = static_cast<int>(sincos_table_max * 64) + 2;

struct SinCosTable {
  double s[sincos_table_size], c[sincos_table_size];
  SinCosTable() {
    for (int k = 0; k < sincos_table_size; ++k) {
      s[k] = std::sin(k / 64.0);
      c[k] = std::cos(k / 64.0);
    }
  }
};

inline void sincos_by_table(double x, double& s, double& c) {
  const double ax = std::fabs(x);
  if (!(ax <= sincos_table_max)) {  // and NaN
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  static const SinCosTable table;
  const int k = static_cast<int>(ax * 64.0 + 0.5);  // the nearest multiple of 1/64 (ax >= 0)
  double sk = table.s[k], ck = table.c[k];
  turn_by_small_angle(sk, ck, ax - k / 64.0);
  s = std::signbit(x) ? -sk : sk;
  c = ck;
}

}  // namespace detail
}  // namespace adcs
