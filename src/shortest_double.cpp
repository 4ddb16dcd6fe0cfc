// shortest_double.cpp — Schubfach (Giulietti 2020-2022) for binary64, and std::to_chars's plain layout.
//
// Notation of the paper: x = c 2^q with c an integer (53 bits for normal numbers). Its rounding interval R (the
// reals that round to x) has the bounds (c -/+ 1/2) 2^q, or (c - 1/4) 2^q below when c = 2^52 and x is normal
// (the binade's first value: the gap below is half the one above). The bounds are included when c is even
// (round-half-even reads them as x). With k = floor(log10 of the interval's width) the candidates are the
// integers s, s + 1 around x 10^-k and, one digit shorter, the multiples of 10 around it: R holds at most one
// of the latter (its width in units of 10^k is below 10), and if it does that is the shortest; else the
// closer of s, s + 1 that is in R (the paper proves one is), half-way to even. x 10^-k and the bounds are
// computed at 4 times their value, rounded to odd, with one 126-bit approximation g of a power of ten:
// rop(g, 4c 2^h) = round_to_odd(g 4c 2^h / 2^127), which keeps every comparison with an integer exact.
#include "adcs/shortest_double.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace adcs {
namespace {

__extension__ typedef unsigned __int128 u128;  // GCC and Clang on 64-bit targets

// floor(q log10 2), floor(log10(3/4 2^q)) and floor(e log2 10), by fixed-point products valid far beyond the
// ranges used here (the paper, section 6; the test compares them with exact integer comparisons).
constexpr int flog10pow2(int q) { return static_cast<int>((static_cast<std::int64_t>(q) * 661971961083LL) >> 41); }
constexpr int flog10_three_quarters_pow2(int q) {
  return static_cast<int>((static_cast<std::int64_t>(q) * 661971961083LL - 274743187321LL) >> 41);
}
constexpr int flog2pow10(int e) { return static_cast<int>((static_cast<std::int64_t>(e) * 913124641741LL) >> 38); }

constexpr int kEMin = -292;  // 10^e needed for e = -k, k = flog10pow2(q) over q in [-1074, 971]
constexpr int kEMax = 324;

struct Pow10 {
  std::uint64_t g1, g0;  // g = floor(10^e 2^-r) + 1 with r = flog2pow10(e) - 125: g1 its high 63 bits, g0 low 63
};

// Bits [j, j + 128) of a little-endian multi-limb integer.
u128 bit_window(const std::vector<std::uint64_t>& v, int j) {
  const auto limb = [&](std::size_t i) -> std::uint64_t { return i < v.size() ? v[i] : 0; };
  const std::size_t w = static_cast<std::size_t>(j / 64);
  const int s = j % 64;
  const std::uint64_t lo = s ? (limb(w) >> s) | (limb(w + 1) << (64 - s)) : limb(w);
  const std::uint64_t hi = s ? (limb(w + 1) >> s) | (limb(w + 2) << (64 - s)) : limb(w + 1);
  return (static_cast<u128>(hi) << 64) | lo;
}

Pow10 split(u128 g) {
  // g is in [2^125, 2^126) by the choice of r; anything else is a bug in this file, not an input error.
  if ((g >> 125) != 1) std::abort();
  const std::uint64_t mask63 = (std::uint64_t{1} << 63) - 1;
  return {static_cast<std::uint64_t>(g >> 63), static_cast<std::uint64_t>(g) & mask63};
}

// The table, exact: 10^e by repeated multiplication by 10 for e >= 0, and floor(2^L / 10^m) by repeated
// (exact, floor-of-floor) division by 10 for e = -m < 0, then shifted to 126 bits. ~50 microseconds, once.
std::array<Pow10, kEMax - kEMin + 1> make_table() {
  std::array<Pow10, kEMax - kEMin + 1> t{};
  std::vector<std::uint64_t> p{1};  // 10^e
  for (int e = 0; e <= kEMax; ++e) {
    if (e > 0) {
      std::uint64_t carry = 0;
      for (auto& l : p) {
        const u128 x = static_cast<u128>(l) * 10 + carry;
        l = static_cast<std::uint64_t>(x);
        carry = static_cast<std::uint64_t>(x >> 64);
      }
      if (carry) p.push_back(carry);
    }
    const int r = flog2pow10(e) - 125;
    u128 g;
    if (r < 0) {  // 10^e < 2^126: an exact shift left (e <= 37)
      g = (static_cast<u128>(p[0]) | (p.size() > 1 ? static_cast<u128>(p[1]) << 64 : 0)) << -r;
    } else {
      g = bit_window(p, r);
    }
    t[static_cast<std::size_t>(e - kEMin)] = split(g + 1);
  }
  constexpr int L = 1216;  // above every -r below (at most 125 + 971)
  std::vector<std::uint64_t> x(L / 64 + 1, 0);
  x.back() = std::uint64_t{1} << (L % 64);  // 2^L
  for (int m = 1; m <= -kEMin; ++m) {
    std::uint64_t rem = 0;
    for (std::size_t i = x.size(); i-- > 0;) {
      const u128 cur = (static_cast<u128>(rem) << 64) | x[i];
      x[i] = static_cast<std::uint64_t>(cur / 10);
      rem = static_cast<std::uint64_t>(cur % 10);
    }
    const int r = flog2pow10(-m) - 125;  // negative: g = floor(2^-r / 10^m) + 1 = floor(x / 2^(L + r)) + 1
    t[static_cast<std::size_t>(-m - kEMin)] = split(bit_window(x, L + r) + 1);
  }
  return t;
}

const Pow10& pow10(int e) {
  static const std::array<Pow10, kEMax - kEMin + 1> table = make_table();
  return table[static_cast<std::size_t>(e - kEMin)];
}

// round_to_odd(g cp / 2^127) for g = g1 2^63 + g0.
inline std::uint64_t rop(std::uint64_t g1, std::uint64_t g0, std::uint64_t cp) {
  const std::uint64_t mask63 = (std::uint64_t{1} << 63) - 1;
  const std::uint64_t x1 = static_cast<std::uint64_t>((static_cast<u128>(g0) * cp) >> 64);
  const u128 y = static_cast<u128>(g1) * cp;
  const std::uint64_t y0 = static_cast<std::uint64_t>(y);
  const std::uint64_t y1 = static_cast<std::uint64_t>(y >> 64);
  const std::uint64_t z = (y0 >> 1) + x1;
  const std::uint64_t vbp = y1 + (z >> 63);
  return vbp | (((z & mask63) + mask63) >> 63);
}

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr std::uint64_t kPow10u[18] = {1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL,
                                       10000000ULL, 100000000ULL, 1000000000ULL, 10000000000ULL,
                                       100000000000ULL, 1000000000000ULL, 10000000000000ULL,
                                       100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL,
                                       100000000000000000ULL};

// Exactly 8 digits of v < 10^8, all at once in one 64-bit word (SWAR): split into 4-digit halves, then into
// 2-digit and 1-digit lanes by multiplications by reciprocals (exact for every v < 10^8: checked exhaustively when
// written, and by the test through every digit position), most significant digit first in memory.
inline void write8(char* p, std::uint32_t v) {
  const std::uint64_t x = v;
  const std::uint64_t a = x + ((std::uint64_t{1} << 32) - 10000) * ((x * 109951163) >> 40);
  const std::uint64_t b = a + ((std::uint64_t{1} << 16) - 100) * (((a * 10486) >> 20) & 0x0000007F0000007FULL);
  const std::uint64_t c = b + ((std::uint64_t{1} << 8) - 10) * (((b * 103) >> 10) & 0x000F000F000F000FULL);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  const std::uint64_t text = c + 0x3030303030303030ULL;
#else
  const std::uint64_t text = __builtin_bswap64(c) + 0x3030303030303030ULL;  // first digit at the lowest address
#endif
  std::memcpy(p, &text, 8);
}

// d without its trailing decimal zeros (d > 0), and their count. Divisibility by 10^j without a division
// (Granlund and Montgomery 1994, section 9): with inv the inverse of 5^j modulo 2^64, d inv mod 2^64 is d / 5^j
// when 5^j divides d, and above (2^64 - 1) / 5^j otherwise; turned right by j bits it is then d / 10^j when 2^j
// divides d too, and above (2^64 - 1) / 10^j otherwise (a low bit turned to the top, or the bound divided).
// Two digits at a time, then one.
inline int remove_trailing_zeros(std::uint64_t& d) {
  constexpr std::uint64_t inv5 = 0xcccccccccccccccdULL;  // 5 inv5 = 1 mod 2^64
  constexpr std::uint64_t inv25 = inv5 * inv5;
  constexpr std::uint64_t max = ~std::uint64_t{0};
  int z = 0;
  for (;;) {
    const std::uint64_t m = d * inv25;
    const std::uint64_t q = (m >> 2) | (m << 62);
    if (q > max / 100) break;
    d = q;
    z += 2;
  }
  const std::uint64_t m = d * inv5;
  const std::uint64_t q = (m >> 1) | (m << 63);
  if (q <= max / 10) {
    d = q;
    ++z;
  }
  return z;
}

}  // namespace

char* write_shortest(char* out, double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int be = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t t = bits & ((std::uint64_t{1} << 52) - 1);
  if (be == 0x7ff) return std::to_chars(out, out + shortest_double_max_chars, x).ptr;  // inf, nan
  if (be == 0 && t == 0) {
    if (bits >> 63) *out++ = '-';
    *out++ = '0';
    return out;
  }
  std::uint64_t c;
  int q;
  if (be != 0) {
    c = (std::uint64_t{1} << 52) | t;
    q = be - 1075;
  } else {
    c = t;
    q = -1074;
  }

  // Schubfach: the shortest decimal d 10^k in the rounding interval, the closest to x among them.
  const std::uint64_t out_bounds = c & 1;  // 1: the interval's bounds are excluded (c odd)
  const std::uint64_t cb = c << 2;
  const std::uint64_t cbr = cb + 2;
  std::uint64_t cbl;
  int k;
  if (c != (std::uint64_t{1} << 52) || q == -1074) {
    cbl = cb - 2;
    k = flog10pow2(q);
  } else {
    cbl = cb - 1;
    k = flog10_three_quarters_pow2(q);
  }
  const int h = q + flog2pow10(-k) + 2;
  const Pow10& g = pow10(-k);
  const std::uint64_t vb = rop(g.g1, g.g0, cb << h);
  const std::uint64_t vbl = rop(g.g1, g.g0, cbl << h) + out_bounds;
  const std::uint64_t vbr = rop(g.g1, g.g0, cbr << h) - out_bounds;
  const std::uint64_t s = vb >> 2;
  std::uint64_t d;
  bool found = false;
  // s < 100 only for the smallest subnormals (below 5e-322), where the shorter candidate needs the paper's extra
  // scaling by 10: left to the library.
  if (s < 100) return std::to_chars(out, out + shortest_double_max_chars, x).ptr;
  {
    const std::uint64_t sp10 = 10 * (s / 10);
    const std::uint64_t tp10 = sp10 + 10;
    const bool upin = vbl <= (sp10 << 2);
    const bool wpin = (tp10 << 2) <= vbr;
    if (upin != wpin) {
      d = upin ? sp10 : tp10;
      found = true;
    }
  }
  if (!found) {
    const std::uint64_t s1 = s + 1;
    const bool uin = vbl <= (s << 2);
    const bool win = (s1 << 2) <= vbr;
    if (uin != win) {
      d = uin ? s : s1;
    } else {
      const std::int64_t cmp = static_cast<std::int64_t>(vb - ((s + s1) << 1));
      d = (cmp < 0 || (cmp == 0 && (s & 1) == 0)) ? s : s1;
    }
  }

  // The digits without their trailing zeros: x ~ d 10^k, n digits (d < 10^17), scientific exponent X.
  k += remove_trailing_zeros(d);
  const int t10 = ((64 - __builtin_clzll(d)) * 1233) >> 12;  // floor(log10) or one less
  const int n = t10 + (d >= kPow10u[t10] ? 1 : 0);
  const int X = k + n - 1;
  // All 17 places (leading zeros included) in a scratch buffer; the n digits are its last n. Every copy below
  // has a fixed size, within the scratch buffers, so none becomes a call.
  char scratch[48] = {};
  scratch[0] = static_cast<char>('0' + d / 10000000000000000ULL);
  write8(scratch + 1, static_cast<std::uint32_t>((d / 100000000) % 100000000));
  write8(scratch + 9, static_cast<std::uint32_t>(d % 100000000));
  const char* dig = scratch + 17 - n;

  // std::to_chars's plain form: printf's %f or %e style, whichever is shorter, %f on a tie.
  char text[64] = {};
  char* b = text;
  if (bits >> 63) *b++ = '-';
  int len;
  const int ax = X < 0 ? -X : X;
  const int sci_len = n + (n > 1 ? 1 : 0) + 2 + (ax >= 100 ? 3 : 2);
  const int fixed_len = X >= 0 ? (n <= X + 1 ? X + 1 : n + 1) : n + 1 - X;
  if (fixed_len <= sci_len) {
    if (X >= 0 && n <= X + 1) {
      // An integer: the digits then zeros. Above 2^53 the closest text of this length is the exact integer,
      // which may differ from zero padding: left to the library (values this large are not the CSV's).
      if (X >= 16) return std::to_chars(out, out + shortest_double_max_chars, x).ptr;
      std::memcpy(b, dig, 16);
      std::memcpy(b + n, "0000000000000000", 16);
      len = X + 1;
    } else if (X >= 0) {  // ddd.ddd
      std::memcpy(b, dig, 16);
      b[X + 1] = '.';
      std::memcpy(b + X + 2, dig + X + 1, 16);
      len = n + 1;
    } else {  // 0.000ddd (X >= -4 when this is the shorter style)
      std::memcpy(b, "0.0000", 6);
      std::memcpy(b + 1 - X, dig, 17);
      len = n + 1 - X;
    }
  } else {  // d.ddde+XX
    b[0] = dig[0];
    b[1] = '.';
    std::memcpy(b + 2, dig + 1, 16);
    char* p = b + (n > 1 ? n + 1 : 1);
    *p++ = 'e';
    *p++ = X < 0 ? '-' : '+';
    if (ax >= 100) *p++ = static_cast<char>('0' + ax / 100);
    std::memcpy(p, kDigitPairs + 2 * (ax % 100), 2);
    len = static_cast<int>(p + 2 - b);
  }
  len += static_cast<int>(b - text);
  std::memcpy(out, text, shortest_double_max_chars);
  return out + len;
}

}  // namespace adcs
