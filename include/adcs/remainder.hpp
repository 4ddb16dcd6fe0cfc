// remainder.hpp — fmod_exact: std::fmod's result, bit for bit, in a few instructions where the quotient is small.
//
// The remainder x - k y (k = trunc(x / y)) of two doubles is always a double (C's fmod is exact), and so is
// x - k' y for k' = k +/- 1 (both are multiples of the finer ulp of x and y no larger than max(|x|, y)). A
// quotient below 2^40 is found by one division, off by one at most; one fused multiply-add then gives x - k' y
// exactly (one rounding of an exact result), and one addition or subtraction of y, also exact, corrects k'.
// glibc's fmod does a bit-by-bit long division instead (about 55 instructions for the run's angles); its result
// is the same (tests/test_remainder.cpp compares the bits over millions of arguments). Larger quotients,
// infinities (y = +inf too) and NaN go to std::fmod. std::fma is the hardware instruction where the CPU has one (glibc picks it
// at load time) and an exact software one elsewhere: correct on every x86-64, fast on this machine.
#pragma once
#include <cmath>

namespace adcs {

/// std::fmod(x, y) for y > 0 (the same bits, -0 included).
inline double fmod_exact(double x, double y) {
  const double ax = std::fabs(x);
  // large quotients, x inf or NaN, y NaN, and y = +inf (where the quotient 0 would meet 0 x inf in the fma)
  if (!(ax < y * 0x1p40) || std::isinf(y)) return std::fmod(x, y);
  const double k = std::trunc(ax / y);
  double r = std::fma(-k, y, ax);
  if (r < 0.0) r += y;
  else if (r >= y) r -= y;
  return std::copysign(r, x);
}

}  // namespace adcs
