// test_remainder.cpp — fmod_exact (remainder.hpp) gives std::fmod's bits.
//
// No tolerance: both are exact, so any difference is a bug. Arguments: random magnitudes over 600 binades and
// both signs, the divisors the library uses (2 pi, 86400 s) and random ones; exact multiples k y and their
// neighbours (remainders of 0 and just below y, where the quotient's estimate is off by one); quotients up to and
// beyond the fast path's 2^40; zeros, subnormals, infinities and NaN.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "adcs/remainder.hpp"
#include "adcs/units.hpp"

using namespace adcs;

namespace {
bool same_bits(double a, double b) {
  std::uint64_t ua, ub;
  std::memcpy(&ua, &a, sizeof ua);
  std::memcpy(&ub, &b, sizeof ub);
  return ua == ub || (std::isnan(a) && std::isnan(b));
}
}  // namespace

TEST_CASE("fmod_exact gives the bits of std::fmod", "[remainder]") {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> mant(0.5, 1.0);
  std::uniform_int_distribution<int> ex(-300, 300), qex(-10, 45);
  long differ = 0, n = 0;
  const auto check = [&](double x, double y) {
    ++n;
    if (!same_bits(fmod_exact(x, y), std::fmod(x, y))) ++differ;
  };
  for (double y : {units::two_pi, 86400.0, 360.0, 1.0, 0.1}) {
    for (int i = 0; i < 300000; ++i) {
      const double x = std::ldexp(mant(rng), qex(rng)) * y * ((i & 1) ? -1 : 1);  // quotients 2^-10 .. 2^45
      check(x, y);
    }
    for (long k = 0; k < 100000; k += 1 + k / 50) {  // exact multiples and their neighbours
      const double x = static_cast<double>(k) * y;
      for (double z : {x, std::nextafter(x, 0.0), std::nextafter(x, 1e300), -x}) check(z, y);
    }
  }
  for (int i = 0; i < 300000; ++i) {  // random divisors and dividends
    const double y = std::ldexp(mant(rng), ex(rng));
    const double x = std::ldexp(mant(rng), ex(rng)) * ((i & 1) ? -1 : 1);
    check(x, y);
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {0.0, -0.0, 5e-324, -5e-324, inf, -inf, std::numeric_limits<double>::quiet_NaN(), 1e300})
    for (double y : {units::two_pi, 5e-324, 1e-300, inf}) check(x, y);
  for (double x : {1.0, -1.0, 0.0, -0.0, 1e308}) check(x, inf);  // fmod(x, inf) = x (a review found NaN here)
  INFO(differ << " of " << n << " differ");
  CHECK(differ == 0);
}
