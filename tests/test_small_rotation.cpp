// test_small_rotation.cpp — the sines and cosines by table and turn (src/small_rotation.hpp, sincos_by_table).
//
// 1. Against libm's sin and cos (glibc's, within about half an ulp of the true values) at 2 million angles
//    uniform over the table's range [-6.5, 6.5] rad, every multiple k / 64 of it with its neighbours one ulp
//    away, and the midpoints (k + 1/2) / 64 where the nearest entry changes: the largest difference is below
//    2.3e-16 (tolerance: the entry's and the result's roundings, half an ulp each, and the turn's few roundings
//    of values below 1: about one ulp of 1, 2.2e-16; measured 1.1e-16, printed).
// 2. The closed form sin^2 + cos^2 = 1 within 6.7e-16, three ulps of 1 (each of s, c within 1.1e-16 of a value
//    whose squares sum to 1 within an ulp, so 2 (|s| + |c|) 1.1e-16 <= 3.1e-16 more, and the squares' and the
//    sum's own roundings; measured 4.4e-16, printed).
// 3. Odd and even exactly (sin(-x) = -sin x, cos(-x) = cos x, bit for bit: a negative angle is its magnitude's),
//    sin(-0) = -0; beyond the range and for NaN, libm's own values bit for bit.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "small_rotation.hpp"

using adcs::detail::sincos_by_table;
using adcs::detail::sincos_table_max;

TEST_CASE("sincos_by_table is libm's sin and cos within an ulp of 1 over its range", "[small_rotation]") {
  std::vector<double> xs;
  std::mt19937_64 rng(64);
  std::uniform_real_distribution<double> u(-sincos_table_max, sincos_table_max);
  for (int i = 0; i < 2000000; ++i) xs.push_back(u(rng));
  for (int k = 0; k <= static_cast<int>(sincos_table_max * 64); ++k) {
    const double g = k / 64.0, mid = (k + 0.5) / 64.0;
    for (double x : {g, std::nextafter(g, 0.0), std::nextafter(g, 10.0), mid, std::nextafter(mid, 0.0),
                     std::nextafter(mid, 10.0)}) {
      if (x > sincos_table_max) continue;
      xs.push_back(x);
      xs.push_back(-x);
    }
  }
  double max_ds = 0, max_dc = 0, max_unit = 0;
  for (const double x : xs) {
    double s, c;
    sincos_by_table(x, s, c);
    max_ds = std::max(max_ds, std::fabs(s - std::sin(x)));
    max_dc = std::max(max_dc, std::fabs(c - std::cos(x)));
    max_unit = std::max(max_unit, std::fabs((s * s + c * c) - 1.0));
  }
  WARN("sincos_by_table over " << xs.size() << " angles: max |sin - libm| " << max_ds << ", max |cos - libm| "
                               << max_dc << ", max |sin^2 + cos^2 - 1| " << max_unit);
  CHECK(max_ds < 2.3e-16);
  CHECK(max_dc < 2.3e-16);
  CHECK(max_unit < 6.7e-16);
}

TEST_CASE("sincos_by_table is odd and even exactly, and libm's beyond its range", "[small_rotation]") {
  std::mt19937_64 rng(65);
  std::uniform_real_distribution<double> u(0.0, sincos_table_max);
  for (int i = 0; i < 100000; ++i) {
    const double x = u(rng);
    double s1, c1, s2, c2;
    sincos_by_table(x, s1, c1);
    sincos_by_table(-x, s2, c2);
    CHECK(s2 == -s1);
    CHECK(c2 == c1);
  }
  double s, c;
  sincos_by_table(-0.0, s, c);
  CHECK(s == 0.0);
  CHECK(std::signbit(s));
  CHECK(c == 1.0);
  sincos_by_table(0.0, s, c);
  CHECK_FALSE(std::signbit(s));
  for (double x : {std::nextafter(sincos_table_max, 10.0), -7.0, 100.0, 1e6, -3e8}) {
    sincos_by_table(x, s, c);
    const double ls = std::sin(x), lc = std::cos(x);
    CHECK(std::memcmp(&s, &ls, sizeof s) == 0);
    CHECK(std::memcmp(&c, &lc, sizeof c) == 0);
  }
  sincos_by_table(std::numeric_limits<double>::quiet_NaN(), s, c);
  CHECK(std::isnan(s));
  CHECK(std::isnan(c));
}
