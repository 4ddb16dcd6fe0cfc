// test_shortest_double.cpp — write_shortest (shortest_double.hpp) against the standard library's std::to_chars.
//
// The reference is libstdc++'s std::to_chars(first, last, double), whose text C++17 fixes exactly (the fewest
// digits that round-trip, the closest of them, ties to even, %f or %e whichever is shorter, %f on a tie). The
// comparison is character for character, no tolerance, over the families where a shortest-digits algorithm can
// go wrong:
// 1. random bit patterns (every exponent, subnormals, both signs);
// 2. every binade's first value and its neighbours (the asymmetric rounding interval at c = 2^52), and the
//    powers of two below the smallest normal;
// 3. doubles born from short decimals (1 to 17 digits, exponents -325 to 308), where the shorter candidate
//    (a multiple of 10) is the answer, and halfway cases between candidates;
// 4. integers and the neighbourhood of 2^53, 10^16 and 10^17 (fixed style with padding, the exact-integer rule);
// 5. every layout: n digits (1..17) at every decimal exponent from -6 to 22 (fixed, 0.000ddd, scientific);
// 6. zeros, infinities, NaN, the largest and smallest values.
#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "adcs/shortest_double.hpp"

using namespace adcs;

namespace {

struct Mismatch {
  long count = 0;
  std::string first;
};

void check(double x, Mismatch& m) {
  char ours[64], lib[64];
  std::memset(ours, 'X', sizeof ours);
  char* e = write_shortest(ours, x);
  const auto r = std::to_chars(lib, lib + sizeof lib, x);
  const std::string a(ours, e), b(lib, r.ptr);
  if (a != b || a.size() > static_cast<std::size_t>(shortest_double_max_chars)) {
    if (m.count++ == 0) {
      char bits[32];
      std::uint64_t u;
      std::memcpy(&u, &x, sizeof u);
      std::snprintf(bits, sizeof bits, "%016llx", static_cast<unsigned long long>(u));
      m.first = std::string("bits ") + bits + ": ours \"" + a + "\" std::to_chars \"" + b + "\"";
    }
  }
}

double from_bits(std::uint64_t u) {
  double x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

}  // namespace

TEST_CASE("write_shortest equals std::to_chars on random bit patterns", "[shortest]") {
  Mismatch m;
  std::mt19937_64 rng(20261215);
  for (int i = 0; i < 1000000; ++i) check(from_bits(rng()), m);
  INFO(m.first);
  CHECK(m.count == 0);
}

TEST_CASE("write_shortest equals std::to_chars at every binade boundary", "[shortest]") {
  Mismatch m;
  for (int e = -1074; e <= 1023; ++e) {
    const double x = std::ldexp(1.0, e);
    for (double y : {x, std::nextafter(x, 0.0), std::nextafter(x, 2 * x + 1), std::nextafter(std::nextafter(x, 0.0), 0.0)}) {
      check(y, m);
      check(-y, m);
    }
    // the binade's last values and a few inside, from the top of the significand down
    for (std::uint64_t t : {0xFFFFFFFFFFFFFULL, 0x8000000000000ULL, 0x0000000000001ULL, 0x5555555555555ULL}) {
      if (e < -1022) break;
      std::uint64_t u = (static_cast<std::uint64_t>(e + 1023) << 52) | t;
      check(from_bits(u), m);
    }
  }
  INFO(m.first);
  CHECK(m.count == 0);
}

TEST_CASE("write_shortest equals std::to_chars on doubles read from short decimals", "[shortest]") {
  Mismatch m;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> ndig(1, 17), exp10(-325, 308);
  char buf[64];
  for (int i = 0; i < 400000; ++i) {
    const int n = ndig(rng);
    const unsigned long long mant = rng() % 100000000000000000ULL;  // 17 digits, leading zeros kept
    char digits[32];
    std::snprintf(digits, sizeof digits, "%017llu", mant);
    digits[n] = '\0';
    std::snprintf(buf, sizeof buf, "%s%se%d", (i & 1) ? "-" : "", digits, exp10(rng));
    const double x = std::strtod(buf, nullptr);
    check(x, m);
    // the neighbours: a decimal's double and the next have interval bounds near the same short decimal
    check(std::nextafter(x, 0.0), m);
    check(std::nextafter(x, std::numeric_limits<double>::infinity()), m);
  }
  INFO(m.first);
  CHECK(m.count == 0);
}

TEST_CASE("write_shortest equals std::to_chars on integers and near 2^53 and 10^16", "[shortest]") {
  Mismatch m;
  for (int i = 0; i < 200000; ++i) {
    check(static_cast<double>(i), m);
    check(-static_cast<double>(i) * 1000, m);
  }
  for (int i = -20000; i <= 20000; ++i) {
    check(9007199254740992.0 + 2.0 * i, m);
    check(1e16 + 2.0 * i, m);
    check(1e17 + 16.0 * i, m);
    check(1e22 + 2097152.0 * i, m);
  }
  INFO(m.first);
  CHECK(m.count == 0);
}

TEST_CASE("write_shortest equals std::to_chars in every layout", "[shortest]") {
  // n significant digits at decimal exponent X: fixed with padding, ddd.ddd, 0.000ddd and scientific, at the
  // boundaries where printf's two styles have the same length.
  Mismatch m;
  std::mt19937_64 rng(11);
  char buf[64];
  for (int n = 1; n <= 17; ++n) {
    for (int X = -8; X <= 24; ++X) {
      for (int r = 0; r < 200; ++r) {
        unsigned long long d = 1 + rng() % 9;
        for (int j = 1; j < n; ++j) d = d * 10 + rng() % 10;
        std::snprintf(buf, sizeof buf, "%llue%d", d, X - n + 1);
        check(std::strtod(buf, nullptr), m);
      }
    }
  }
  INFO(m.first);
  CHECK(m.count == 0);
}

TEST_CASE("write_shortest writes zeros and the extremes as std::to_chars", "[shortest]") {
  Mismatch m;
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {0.0, -0.0, inf, -inf, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::max(),
                   -std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
                   2.2250738585072009e-308, 1e23, 5e-324, 1e-320, 0.1, 1.0 / 3.0, 123456789012345680.0, 1e15, 1e16}) {
    check(x, m);
  }
  INFO(m.first);
  CHECK(m.count == 0);
  char buf[shortest_double_max_chars];
  CHECK(std::string(buf, write_shortest(buf, -2.2250738585072014e-308)) == "-2.2250738585072014e-308");
  CHECK(std::string(buf, write_shortest(buf, 0.1)) == "0.1");
  CHECK(std::string(buf, write_shortest(buf, 1000.0)) == "1000");
  CHECK(std::string(buf, write_shortest(buf, 1e-5)) == "1e-05");
}
