// igrf.cpp — IGRF synthesis (a double-precision port of igrf13syn) and the reader of its coefficient table.
//
// References: see igrf.hpp ([1] Alken et al. 2021, [2] igrf13syn in igrf13.f, [3] Langel 1987, [4] Winch et al.
// 2005, [5] NIMA TR8350.2). The algorithm, per evaluation:
//   1. Interval: the epochs bracketing the date, found by exact comparison; each coefficient is then
//      base + (date - start) * rate (one multiply-add; the rates are precomputed at load) [1, Eq. 2], [2].
//   2. Geodetic -> geocentric (itype 1) in closed form [2]: rho^2 = a^2 sin^2 th + b^2 cos^2 th,
//      r^2 = h (h + 2 rho) + (a^4 sin^2 th + b^4 cos^2 th) / rho^2, cos d = (h + rho) / r,
//      sin d = (a^2 - b^2) cos th sin th / (rho r), and the colatitude turned by d.
//   3. Schmidt semi-normalised P_n^m(cos th) by the recurrences of [2] ([3], [4]), per column m:
//      P_n^m = (2n-1)/sqrt(n^2-m^2) cos th P_{n-1}^m - sqrt(((n-1)^2-m^2)/(n^2-m^2)) P_{n-2}^m  (m < n),
//      P_n^n = sqrt(1 - 1/(2n)) sin th P_{n-1}^{n-1} (n >= 2), P_1^1 = sin th.
//      Each column is linear in P, so for m >= 1 the port carries P~_n^m = P_n^m / sin th (the same recurrence,
//      P~_1^1 = 1): this is what the east component needs, and it holds at the poles with no division.
//      cos(m phi), sin(m phi) by the angle-addition recurrence (two trig calls per evaluation).
//   4. Sum [2]: x = sum (a/r)^(n+2) (g cos + h sin) dP/dth, y = sum (a/r)^(n+2) m (g sin - h cos) P / sin th,
//      z = -sum (a/r)^(n+2) (n+1) (g cos + h sin) P, with the derivative from the identities [3], [4]
//        sin th dP_n^m/dth = n cos th P_n^m - sqrt(n^2 - m^2) P_{n-1}^m, i.e. dP_n^m/dth = n cos th P~_n^m -
//        sqrt(n^2 - m^2) P~_{n-1}^m (m >= 1), and dP_n^0/dth = -sqrt(n(n+1)/2) sin th P~_n^1,
//      so that per row x_n = n cos th S - W - g_n^0 sqrt(n(n+1)/2) sin th P~_n^1 with S = sum_m>=1 (g cos +
//      h sin) P~_n^m and W = sum_m>=1 (g cos + h sin) sqrt(n^2-m^2) P~_{n-1}^m; z_n = g_n^0 P_n^0 + sin th S.
//      At a pole (sin th = 0) P~_n^1 stays finite and P~_n^m = 0 for m >= 2, so y = sum (g sin - h cos) P~_n^1:
//      the limit igrf13syn takes in its branch `q(k)*ct` (there q = dP/dth = cos th P~, q ct = P~), at both
//      poles, without a special case.
//   5. Geodetic output: rotate (x, z) back by d [2].
#include "adcs/igrf.hpp"
#include "adcs/text.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string_view>

#include <Eigen/Core>

#include "adcs/error.hpp"
#include "adcs/units.hpp"
#include "lanes/vectors.hpp"
#include "small_rotation.hpp"

namespace adcs {
namespace {

constexpr double reference_radius_km = 6371.2;  // [1, Eq. 1], [2]
constexpr double a_km = units::m_to_km(wgs84::a);  // WGS84 semi-major axis [5]
constexpr double b_km = units::m_to_km(wgs84::b);  // WGS84 semi-minor axis, a (1 - f) [5]
constexpr double a2 = a_km * a_km;
constexpr double b2 = b_km * b_km;

/// Geodetic (height above WGS84 in km, sin and cos of the geodetic colatitude) -> geocentric radius and
/// colatitude, and the rotation (cd, sd) back to the geodetic frame: the closed form of [2], shared by the
/// reference and the vectorised single point (the same operations, so the same bits).
struct Geocentric {
  double r, st, ct, cd, sd;
};
inline __attribute__((always_inline)) Geocentric to_geocentric(double alt_km, double st, double ct) {
  const double one = a2 * st * st;
  const double two = b2 * ct * ct;
  const double three = one + two;
  const double rho = std::sqrt(three);
  const double r = std::sqrt(alt_km * (alt_km + 2.0 * rho) + (a2 * one + b2 * two) / three);
  const double cd = (alt_km + rho) / r;
  const double sd = (a2 - b2) / rho * ct * st / r;
  return Geocentric{r, st * cd + ct * sd, ct * cd - st * sd, cd, sd};
}

/// (cos m phi, sin m phi) by angle addition and (m sin m phi, -m cos m phi), m = 0 .. nmax, interleaved.
inline __attribute__((always_inline)) void longitude_table(int nmax, double cl, double sl, double* cs, double* mcs) {
  cs[0] = 1.0;
  cs[1] = 0.0;
  mcs[0] = mcs[1] = 0.0;
  for (int m = 1; m <= nmax; ++m) {
    cs[2 * m] = cs[2 * m - 2] * cl - cs[2 * m - 1] * sl;
    cs[2 * m + 1] = cs[2 * m - 1] * cl + cs[2 * m - 2] * sl;
    mcs[2 * m] = m * cs[2 * m + 1];
    mcs[2 * m + 1] = -m * cs[2 * m];
  }
}
constexpr int slots = IgrfModel::degree_capacity + 1;  // orders m = 0 .. capacity

constexpr int slot(int n, int m) { return n * (n + 1) / 2 + m; }

// Complete unrolling of the synthesis loops (compile-time bounds): a hint, without effect on the results. Not
// in GCC's sanitizer build (-O1), which does not unroll the outer loops and so warns that it cannot follow the
// hint on the inner ones whose bounds come from them.
#if defined(__clang__)
#define SUNSIM_IGRF_UNROLL _Pragma("unroll")
#elif defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define SUNSIM_IGRF_UNROLL _Pragma("GCC unroll 16")
#else
#define SUNSIM_IGRF_UNROLL
#endif

/// The whole token as a finite decimal number (locale-independent).
bool parse_number(std::string_view tok, double& v) { return parse_double(tok, v) && std::isfinite(v); }

bool parse_int(std::string_view tok, int& v) {
  const char* last = tok.data() + tok.size();
  const auto [ptr, ec] = std::from_chars(tok.data(), last, v);
  return !tok.empty() && ec == std::errc() && ptr == last;
}

/// Shortest round-trip decimal of v.
std::string fmt(double v) {
  char buf[40];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

/// A year as written in the table's header: at least one decimal ("1900.0", "2022.5").
std::string fmt_year(double v) {
  std::string s = fmt(v);
  if (std::isfinite(v) && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

[[noreturn]] void fail(const std::string& path, long line, const std::string& what) {
  throw DataError("igrf: " + path + ":" + std::to_string(line) + ": " + what);
}

/// The SV column label "YYYY-YY" (or "YYYY-YYYY"): its start and end years. False if it is not one.
bool parse_sv_label(std::string_view tok, double& start, double& end) {
  const std::size_t dash = tok.find('-', 1);
  if (dash == std::string_view::npos) return false;
  int tail = 0;
  const std::string_view tail_tok = tok.substr(dash + 1);
  if (!parse_number(tok.substr(0, dash), start) || !parse_int(tail_tok, tail) || tail < 0) return false;
  if (tail_tok.size() == 2) {
    end = std::floor(start / 100.0) * 100.0 + tail;
    if (end <= start) end += 100.0;
  } else if (tail_tok.size() == 4) {
    end = tail;
  } else {
    return false;
  }
  return end > start;
}

/// Highest degree with a non-zero coefficient in one column (0 if none).
int column_degree(const std::vector<double>& col_g, const std::vector<double>& col_h, int nmax) {
  for (int n = nmax; n >= 1; --n)
    for (int m = 0; m <= n; ++m)
      if (col_g[slot(n, m)] != 0.0 || col_h[slot(n, m)] != 0.0) return n;
  return 0;
}

}  // namespace

IgrfModel IgrfModel::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError("igrf: cannot open coefficient table '" + path + "'");
  std::string table;
  try {
    table.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::exception& e) {  // libstdc++ throws from underflow, e.g. on a folder
    throw DataError("igrf: cannot read coefficient table '" + path + "': " + e.what());
  }
  if (in.bad()) throw DataError("igrf: cannot read coefficient table '" + path + "'");
  return parse(table, path);
}

IgrfModel IgrfModel::parse(const std::string& table, const std::string& path) {
  IgrfModel model;
  model.source_ = path;
  const std::string layout = "'g/h n m <epoch> ... <epoch> <SV label YYYY-YY>'";
  bool have_header = false;
  std::size_t n_epochs = 0;
  // Raw columns (epochs, then SV) of g and h per slot, and the line where each (type, n, m) was read.
  std::vector<std::vector<double>> col_g, col_h;
  std::vector<long> line_g(slot_count, 0), line_h(slot_count, 0);
  int nmax = 0;

  std::string text;
  long line = 0;
  for (std::size_t pos = 0; pos < table.size();) {  // the lines of std::getline
    const std::size_t eol = table.find('\n', pos);
    text.assign(table, pos, eol == std::string::npos ? std::string::npos : eol - pos);
    pos = eol == std::string::npos ? table.size() : eol + 1;
    ++line;
    const auto tok = split_blanks(text);
    if (tok.empty() || tok[0].front() == '#') continue;

    if (tok[0] == "g/h") {  // the header [2]: epochs and the SV label
      if (have_header) fail(path, line, "a second header line");
      if (tok.size() < 5 || tok[1] != "n" || tok[2] != "m")
        fail(path, line, "header must read " + layout + ", got '" + text + "'");
      for (std::size_t i = 3; i + 1 < tok.size(); ++i) {
        double e = 0;
        if (!parse_number(tok[i], e))
          fail(path, line, "header column " + std::to_string(i + 1) + ": epoch '" + std::string(tok[i]) +
                               "' is not a number (layout " + layout + ")");
        if (model.epochs_.size() == std::size_t(max_epochs))
          fail(path, line, "more than " + std::to_string(max_epochs) + " epochs in the header");
        if (!model.epochs_.empty() && !(e > model.epochs_.back()))
          fail(path, line, "epoch " + fmt_year(e) + " does not follow " + fmt_year(model.epochs_.back()));
        model.epochs_.push_back(e);
      }
      double sv_start = 0, sv_end = 0;
      if (!parse_sv_label(tok.back(), sv_start, sv_end))
        fail(path, line, "last header column '" + std::string(tok.back()) +
                             "' is not an SV label 'YYYY-YY' (layout " + layout + ")");
      if (sv_start != model.epochs_.back())
        fail(path, line, "SV column '" + std::string(tok.back()) + "' does not start at the last epoch " +
                             fmt_year(model.epochs_.back()));
      model.sv_end_ = sv_end;
      model.max_date_ = sv_end + (sv_end - sv_start);
      n_epochs = model.epochs_.size();
      col_g.assign(n_epochs + 1, std::vector<double>(slot_count, 0.0));
      col_h = col_g;
      have_header = true;
      continue;
    }

    const bool is_g = tok[0] == "g";
    if (!is_g && tok[0] != "h") {
      if (!have_header) continue;  // descriptive line before the header ("c/s deg ord IGRF ...")
      fail(path, line, "expected a coefficient row 'g|h n m' and " + std::to_string(n_epochs + 1) +
                           " values, got '" + text + "'");
    }
    if (!have_header) fail(path, line, "coefficient row before the header line " + layout + " (wrong layout)");
    const std::size_t want = 3 + n_epochs + 1;
    if (tok.size() < want)
      fail(path, line, "truncated row: expected " + std::to_string(want) + " columns (g/h n m, " +
                           std::to_string(n_epochs) + " epochs, SV), got " + std::to_string(tok.size()));
    if (tok.size() > want)
      fail(path, line, "too many columns: expected " + std::to_string(want) + " (g/h n m, " +
                           std::to_string(n_epochs) + " epochs, SV), got " + std::to_string(tok.size()));
    int n = 0, m = 0;
    if (!parse_int(tok[1], n) || !parse_int(tok[2], m))
      fail(path, line, "n and m must be integers, got '" + std::string(tok[1]) + "' '" + std::string(tok[2]) + "'");
    if (n < 1 || n > degree_capacity)
      fail(path, line, "degree n = " + std::to_string(n) + " outside 1.." + std::to_string(degree_capacity));
    if (m < (is_g ? 0 : 1) || m > n)
      fail(path, line, std::string(tok[0]) + " order m = " + std::to_string(m) + " outside " + (is_g ? "0" : "1") +
                           ".." + std::to_string(n) + " for n = " + std::to_string(n));
    std::vector<long>& seen = is_g ? line_g : line_h;
    const int k = slot(n, m);
    if (seen[k] != 0)
      fail(path, line, "duplicate coefficient " + std::string(tok[0]) + " " + std::to_string(n) + " " +
                           std::to_string(m) + " (first at line " + std::to_string(seen[k]) + ")");
    seen[k] = line;
    for (std::size_t c = 0; c <= n_epochs; ++c) {
      double v = 0;
      if (!parse_number(tok[3 + c], v))
        fail(path, line, "non-numeric token '" + std::string(tok[3 + c]) + "' in column " + std::to_string(4 + c) +
                             " (" + (c < n_epochs ? "epoch " + fmt_year(model.epochs_[c]) : std::string("SV")) +
                             ")");
      (is_g ? col_g : col_h)[c][k] = v;
    }
    nmax = std::max(nmax, n);
  }
  if (!have_header) fail(path, line, "end of file without a header line " + layout + " (wrong layout)");
  if (nmax == 0) fail(path, line, "end of file without coefficient rows");
  for (int n = 1; n <= nmax; ++n)
    for (int m = 0; m <= n; ++m) {
      const char* missing = line_g[slot(n, m)] == 0 ? "g" : (m > 0 && line_h[slot(n, m)] == 0) ? "h" : nullptr;
      if (missing)
        fail(path, line, std::string("end of table without coefficient ") + missing + " " + std::to_string(n) + " " +
                             std::to_string(m) + " (a degree-" + std::to_string(nmax) +
                             " table lists g n m for 0 <= m <= n and h n m for 1 <= m <= n)");
    }
  model.max_degree_ = nmax;

  // Intervals [1, Eq. 2], [2]: epoch i to i+1 (rate = difference / span); the last from the last epoch with SV.
  std::vector<int> col_degree(n_epochs + 1);
  for (std::size_t c = 0; c <= n_epochs; ++c) col_degree[c] = column_degree(col_g[c], col_h[c], nmax);
  model.interval_degree_.resize(n_epochs);
  model.coef_.assign(n_epochs * slot_count, Coef{0, 0, 0, 0});
  for (std::size_t i = 0; i < n_epochs; ++i) {
    const bool last = i + 1 == n_epochs;
    const double span = last ? 1.0 : model.epochs_[i + 1] - model.epochs_[i];
    model.interval_degree_[i] = std::max(col_degree[i], col_degree[i + 1]);
    for (int k = 0; k < slot_count; ++k) {
      Coef& c = model.coef_[i * slot_count + k];
      c.g = col_g[i][k];
      c.h = col_h[i][k];
      c.dg = last ? col_g[i + 1][k] : (col_g[i + 1][k] - col_g[i][k]) / span;
      c.dh = last ? col_h[i + 1][k] : (col_h[i + 1][k] - col_h[i][k]) / span;
    }
  }

  // Recurrence factors [2], [3], [4] (step 3 above).
  for (int n = 1; n <= degree_capacity; ++n) {
    if (n >= 2) model.rec_a_[slot(n, n)] = std::sqrt(1.0 - 0.5 / n);
    for (int m = 0; m < n; ++m) {
      const double d = std::sqrt(double(n * n - m * m));
      model.rec_a_[slot(n, m)] = (2.0 * n - 1.0) / d;
      model.rec_b_[slot(n, m)] = std::sqrt(double((n - 1) * (n - 1) - m * m)) / d;  // 0 for m = n - 1
      if (m >= 1) model.deriv_e_[slot(n, m)] = d;                                   // 0 for m = n
    }
    model.deriv_0_[n] = std::sqrt(0.5 * n * (n + 1));
  }
  // The same factors and coefficients in the vectorised single point's layouts (igrf.hpp).
  for (int n = 1; n <= degree_capacity; ++n)
    for (int m = 1; m < n; ++m) {
      model.sq_a_[n * sq_cols + m - 1] = model.rec_a_[slot(n, m)];
      model.sq_b_[n * sq_cols + m - 1] = model.rec_b_[slot(n, m)];
      model.sq_e_[n * sq_cols + m - 1] = model.deriv_e_[slot(n, m)];
    }
  model.pairs_.assign(n_epochs * 2 * pair_stride, 0.0);
  for (std::size_t i = 0; i < n_epochs; ++i)
    for (int k = 0; k < slot_count; ++k) {
      const Coef& c = model.coef_[i * slot_count + k];
      double* gh = model.pairs_.data() + i * 2 * pair_stride + 2 * k;
      gh[0] = c.g;
      gh[1] = c.h;
      gh[pair_stride] = c.dg;
      gh[pair_stride + 1] = c.dh;
    }
  return model;
}

std::size_t IgrfModel::interval_at(double year_dec) const {
  if (year_dec >= epochs_.back()) return epochs_.size() - 1;
  const auto it = std::upper_bound(epochs_.begin(), epochs_.end(), year_dec);  // first epoch > year_dec
  return it == epochs_.begin() ? 0 : std::size_t(it - epochs_.begin()) - 1;
}

int IgrfModel::degree_at(double year_dec) const { return interval_degree_[interval_at(year_dec)]; }

template <bool Sv>
IgrfField IgrfModel::sum_geocentric(std::size_t iv, double dt, double r_km, double st, double ct, double cl,
                                    double sl) const {
  // The (g, h) pairs are handled as 2-vectors (one SIMD register where the target has one): (g, h) . (cos, sin)
  // is the g cos + h sin of step 4 and (g, h) . (m sin, -m cos) the east term.
  using Pair = Eigen::Array2d;
  using PairIn = Eigen::Map<const Pair, Eigen::Aligned16>;
  // Always degree_capacity: slots beyond the interval's degree hold zeros, which add exact zeros, and a
  // compile-time bound lets the compiler unroll the rows and orders (about 10 % faster).
  constexpr int nmax = degree_capacity;
  const Coef* c = coef_.data() + iv * slot_count;
  alignas(16) double cs[2 * slots];   // (cos m phi, sin m phi) by angle addition
  alignas(16) double mcs[2 * slots];  // (m sin m phi, -m cos m phi)
  longitude_table(nmax, cl, sl, cs, mcs);
  // pt: P_n^0 at slot(n, 0), P~_n^m = P_n^m / sin th at slot(n, m >= 1) (step 3 above).
  double pt[slot_count];
  pt[0] = 1.0;
  const double ratio = reference_radius_km / r_km;
  double rr = ratio * ratio;
  double x = 0, y = 0, z = 0;
  SUNSIM_IGRF_UNROLL
  for (int n = 1; n <= nmax; ++n) {
    const int k0 = slot(n, 0), k1 = slot(n - 1, 0);
    // Row n-2 at slot(n-2, m); for m = n-1 this lands on slot(n-1, 0), which is finite, and rec_b = 0 there.
    const int k2 = n >= 2 ? slot(n - 2, 0) : 0;
    const double p0 = rec_a_[k0] * ct * pt[k1] - rec_b_[k0] * pt[k2];
    pt[k0] = p0;
    Pair s = Pair::Zero(), east = Pair::Zero(), w = Pair::Zero();  // S, the east sum and W of step 4 (g, h parts)
    const auto add = [&](int m, double pk) {  // adds the (n, m) terms to S and east; returns (g, h) (cos, sin)
      const Coef& cf = c[k0 + m];
      Pair gh;
      if constexpr (Sv)
        gh = PairIn(&cf.dg);  // SV: the rates alone [2]
      else
        gh = PairIn(&cf.g) + dt * PairIn(&cf.dg);  // [1, Eq. 2]
      const Pair ghc = gh * PairIn(cs + 2 * m);
      s += ghc * pk;
      east += gh * PairIn(mcs + 2 * m) * pk;
      return ghc;
    };
    SUNSIM_IGRF_UNROLL
    for (int m = 1; m < n; ++m) {
      const int k = k0 + m;
      const double p1 = pt[k1 + m];  // P~_{n-1}^m
      const double pk = rec_a_[k] * ct * p1 - rec_b_[k] * pt[k2 + m];
      pt[k] = pk;
      w += add(m, pk) * (deriv_e_[k] * p1);
    }
    const double pnn = n == 1 ? 1.0 : rec_a_[k0 + n] * st * pt[k1 + n - 1];  // P~_n^n (no W term: e = 0)
    pt[k0 + n] = pnn;
    add(n, pnn);
    const double s_n = s.sum();
    const Coef& c0 = c[k0];
    const double g0 = Sv ? c0.dg : c0.g + dt * c0.dg;
    const double xn = n * ct * s_n - w.sum() - g0 * deriv_0_[n] * st * pt[k0 + 1];
    const double zn = g0 * p0 + st * s_n;
    rr *= ratio;  // (a/r)^(n+2)
    x += rr * xn;
    y += rr * east.sum();
    z -= rr * (n + 1) * zn;
  }
  return IgrfField{x, y, z, 0.0};
}

template <bool Sv>
IgrfField IgrfModel::eval_geodetic(std::size_t iv, double dt, double alt_km, double st, double ct, double cl,
                                   double sl) const {
  // Geodetic -> geocentric in closed form [2] (WGS84, double precision).
  const Geocentric g = to_geocentric(alt_km, st, ct);
  const IgrfField s = sum_geocentric<Sv>(iv, dt, g.r, g.st, g.ct, cl, sl);
  return IgrfField{s.x * g.cd + s.z * g.sd, s.y, s.z * g.cd - s.x * g.sd, 0.0};  // back to the geodetic frame [2]
}

IgrfField IgrfModel::synth(bool sv, double date, int itype, double alt_km, double colat_deg,
                           double elong_deg) const {
  if (!(date >= first_epoch() && date <= max_date_))
    throw ConfigError("igrf: date " + fmt(date) + " outside the table's range " + fmt_year(first_epoch()) + "–" +
                      fmt_year(max_date_) + " (" + source_ + ")");
  if (itype != 1 && itype != 2)
    throw ConfigError("igrf: itype " + std::to_string(itype) + " is not 1 (geodetic) or 2 (geocentric)");
  if (!(colat_deg >= 0.0 && colat_deg <= 180.0))
    throw ConfigError("igrf: colat_deg " + fmt(colat_deg) + " outside [0, 180]");
  if (!std::isfinite(elong_deg)) throw ConfigError("igrf: elong_deg " + fmt(elong_deg) + " is not finite");
  if (!std::isfinite(alt_km)) throw ConfigError("igrf: alt_km " + fmt(alt_km) + " is not finite");
  if (itype == 2 && !(alt_km > 0.0))
    throw ConfigError("igrf: alt_km " + fmt(alt_km) + " (itype 2: geocentric radius) must be > 0");
  if (itype == 1 && !(alt_km > -b_km))  // keeps the point off the Earth's centre (r > 0)
    throw ConfigError("igrf: alt_km " + fmt(alt_km) + " (itype 1: height above WGS84) must be > -" + fmt(b_km));

  const std::size_t iv = interval_at(date);
  const double dt = date - epochs_[iv];
  const double th = units::deg_to_rad(colat_deg);
  const double st = colat_deg == 180.0 ? 0.0 : std::sin(th);  // the south pole exactly (sin(pi) != 0 in binary)
  const double ct = colat_deg == 180.0 ? -1.0 : std::cos(th);
  const double lam = units::deg_to_rad(elong_deg);
  const double cl = std::cos(lam), sl = std::sin(lam);
  IgrfField b;
  if (itype == 1)
    b = sv ? eval_geodetic<true>(iv, dt, alt_km, st, ct, cl, sl)
           : eval_geodetic<false>(iv, dt, alt_km, st, ct, cl, sl);
  else
    b = sv ? sum_geocentric<true>(iv, dt, alt_km, st, ct, cl, sl)
           : sum_geocentric<false>(iv, dt, alt_km, st, ct, cl, sl);
  b.f = std::sqrt(b.x * b.x + b.y * b.y + b.z * b.z);
  return b;
}

Vec3 IgrfModel::field_ned_nT(double year_dec, const Geodetic& p) const {
  double sin_lat, cos_lat, sin_lon, cos_lon;  // two libm sincos calls were a sixth of the point's time
  detail::sincos_by_table(p.lat, sin_lat, cos_lat);
  detail::sincos_by_table(p.lon, sin_lon, cos_lon);
  return field_ned_nT(year_dec, sin_lat, cos_lat, sin_lon, cos_lon, p.h);
}


// --- the batched form ---------------------------------------------------------------------------------------
// SIMD across points: each lane of a W-wide vector holds one point and does, operation for operation, what the
// scalar code above does for it (the scalar code's (g, h) pairs become separate g and h accumulators, added at
// the end as the pair's .sum() does). IEEE arithmetic is lane-wise and correctly rounded, so the results are the
// scalar ones bit for bit, provided that no multiply-add is fused: this file is compiled with -ffp-contract=off
// (CMakeLists.txt; the AVX2 kernel's target does not even include FMA). The lanes are GCC/Clang vector
// extensions, which compile to SSE2 in the portable kernel, to AVX2 in the one with target("avx2") and to
// AVX-512 in the one with target("avx512f"), from one source; the kernel is chosen at run time (kernel_chosen).

#if defined(__GNUC__)
#define SUNSIM_IGRF_LANES 1
#define SUNSIM_IGRF_INLINE inline __attribute__((always_inline))
#define SUNSIM_IGRF_INLINE_LAMBDA __attribute__((always_inline))
// The kernels' degree loop stays a loop, and its order loop is unrolled twice only: fully unrolled (as the single
// point's loops are) a 4-lane kernel is ~4 400 instructions, more than the CPU's decoded-instruction cache holds,
// and ran at 0.123 us per point against 0.101 us rolled (bench_igrf on this project's machine; a loop has to
// predict its exit once per degree, which costs less).
#define SUNSIM_IGRF_ROLLED _Pragma("GCC unroll 1")
#define SUNSIM_IGRF_UNROLL2 _Pragma("GCC unroll 2")
using detail::LanesOf;  // lanes/vectors.hpp
#else
#define SUNSIM_IGRF_LANES 0
#define SUNSIM_IGRF_INLINE inline
#endif

#if SUNSIM_IGRF_LANES
template <int W>
SUNSIM_IGRF_INLINE void IgrfModel::lanes_geodetic(std::size_t iv, const double* dt_in, const double* alt_in,
                                                  const double* st_in, const double* ct_in, const double* cl_in,
                                                  const double* sl_in, Vec3* out) const {
  using V = typename LanesOf<W>::type;
  V dt, alt, st, ct, cl, sl;  // W consecutive doubles each (unaligned loads)
  std::memcpy(&dt, dt_in, sizeof dt);
  std::memcpy(&alt, alt_in, sizeof alt);
  std::memcpy(&st, st_in, sizeof st);
  std::memcpy(&ct, ct_in, sizeof ct);
  std::memcpy(&cl, cl_in, sizeof cl);
  std::memcpy(&sl, sl_in, sizeof sl);
  const V zero = {};  // +0 in every lane
  const V one_v = zero + 1.0;
  // eval_geodetic: geodetic -> geocentric [2] (a scalar operand of a vector operation is taken in every lane).
  const V one = a2 * st * st;
  const V two = b2 * ct * ct;
  const V three = one + two;
  V rho = three;
  for (int l = 0; l < W; ++l) rho[l] = std::sqrt(three[l]);
  const V r2 = alt * (alt + 2.0 * rho) + (a2 * one + b2 * two) / three;
  V r = r2;
  for (int l = 0; l < W; ++l) r[l] = std::sqrt(r2[l]);
  const V cd = (alt + rho) / r;
  const V sd = (a2 - b2) / rho * ct * st / r;
  const V ct_c = ct * cd - st * sd;
  const V st_c = st * cd + ct * sd;

  // sum_geocentric<false> with (r, st_c, ct_c, cl, sl): the same statements, lane-wise.
  constexpr int nmax = degree_capacity;
  const Coef* c = coef_.data() + iv * slot_count;
  V csc[slots], css[slots];  // cos m phi, sin m phi by angle addition
  V mc[slots], ms[slots];    // m sin m phi, -m cos m phi
  csc[0] = one_v;
  css[0] = zero;
  SUNSIM_IGRF_UNROLL
  for (int m = 1; m <= nmax; ++m) {
    csc[m] = csc[m - 1] * cl - css[m - 1] * sl;
    css[m] = css[m - 1] * cl + csc[m - 1] * sl;
    mc[m] = static_cast<double>(m) * css[m];
    ms[m] = static_cast<double>(-m) * csc[m];
  }
  V pt[slot_count];
  pt[0] = one_v;
  const V ratio = reference_radius_km / r;
  V rr = ratio * ratio;
  V x = zero, y = zero, z = zero;
  SUNSIM_IGRF_ROLLED
  for (int n = 1; n <= nmax; ++n) {
    const int k0 = slot(n, 0), k1 = slot(n - 1, 0);
    const int k2 = n >= 2 ? slot(n - 2, 0) : 0;
    const V p0 = rec_a_[k0] * ct_c * pt[k1] - rec_b_[k0] * pt[k2];
    pt[k0] = p0;
    V s_g = zero, s_h = zero, e_g = zero, e_h = zero, w_g = zero, w_h = zero;
    // the terms of order m (the derivative's e-term below the diagonal only), added in the scalar code's order
    auto terms = [&](int m, const V& pk, bool below) SUNSIM_IGRF_INLINE_LAMBDA {
      const int k = k0 + m;
      pt[k] = pk;
      const Coef& cf = c[k];
      const V gh_g = cf.g + dt * cf.dg;  // [1, Eq. 2]
      const V gh_h = cf.h + dt * cf.dh;
      const V ghc_g = gh_g * csc[m];
      const V ghc_h = gh_h * css[m];
      s_g += ghc_g * pk;
      s_h += ghc_h * pk;
      e_g += gh_g * mc[m] * pk;
      e_h += gh_h * ms[m] * pk;
      if (below) {
        const V ep = deriv_e_[k] * pt[k1 + m];
        w_g += ghc_g * ep;
        w_h += ghc_h * ep;
      }
    };
    SUNSIM_IGRF_UNROLL2
    for (int m = 1; m < n; ++m) {
      const int k = k0 + m;
      terms(m, rec_a_[k] * ct_c * pt[k1 + m] - rec_b_[k] * pt[k2 + m], true);
    }
    terms(n, n == 1 ? one_v : rec_a_[k0 + n] * st_c * pt[k1 + n - 1], false);
    const V s_n = s_g + s_h;
    const Coef& c0 = c[k0];
    const V g0 = c0.g + dt * c0.dg;
    const V xn = static_cast<double>(n) * ct_c * s_n - (w_g + w_h) - g0 * deriv_0_[n] * st_c * pt[k0 + 1];
    const V zn = g0 * p0 + st_c * s_n;
    rr *= ratio;
    x += rr * xn;
    y += rr * (e_g + e_h);
    z -= rr * static_cast<double>(n + 1) * zn;
  }
  // Back to the geodetic frame [2].
  const V bx = x * cd + z * sd;
  const V bz = z * cd - x * sd;
  for (int l = 0; l < W; ++l) out[l] = Vec3(bx[l], y[l], bz[l]);
}
#endif

template <int W>
SUNSIM_IGRF_INLINE void IgrfModel::batch_kernel(std::size_t count, const Points& p, Vec3* b_n_nT) const {
  std::size_t i = 0;
#if SUNSIM_IGRF_LANES
  for (; i + W <= count; i += W) {
    const std::size_t iv = interval_at(p.year_dec[i]);
    bool same = true;
    double dt[W], alt_km[W];
    for (int l = 0; l < W; ++l) {
      same = same && interval_at(p.year_dec[i + l]) == iv;
      dt[l] = p.year_dec[i + l] - epochs_[iv];
      alt_km[l] = units::m_to_km(p.h_m[i + l]);
    }
    if (same) {  // colatitude = pi/2 - lat: sin(colat) = cos(lat), cos(colat) = sin(lat), as field_ned_nT
      lanes_geodetic<W>(iv, dt, alt_km, p.cos_lat + i, p.sin_lat + i, p.cos_lon + i, p.sin_lon + i, b_n_nT + i);
    } else {
      for (int l = 0; l < W; ++l)
        b_n_nT[i + l] = field_ned_nT(p.year_dec[i + l], p.sin_lat[i + l], p.cos_lat[i + l], p.sin_lon[i + l],
                                     p.cos_lon[i + l], p.h_m[i + l]);
    }
  }
#endif
  for (; i < count; ++i)
    b_n_nT[i] = field_ned_nT(p.year_dec[i], p.sin_lat[i], p.cos_lat[i], p.sin_lon[i], p.cos_lon[i], p.h_m[i]);
}

void IgrfModel::batch_portable(std::size_t count, const Points& p, Vec3* b_n_nT) const {
  batch_kernel<2>(count, p, b_n_nT);
}

#if SUNSIM_IGRF_LANES && (defined(__x86_64__) || defined(__i386__))
#define SUNSIM_IGRF_AVX2 1
// AVX2 without FMA (see above); the model's data and the inlined kernel are the same as the portable one's.
__attribute__((target("avx2"))) void IgrfModel::batch_avx2(std::size_t count, const Points& p,
                                                           Vec3* b_n_nT) const {
  batch_kernel<4>(count, p, b_n_nT);
}
// AVX-512F, 8 lanes. Its instruction set holds FMA, which -ffp-contract=off keeps from being used here.
__attribute__((target("avx512f"))) void IgrfModel::batch_avx512(std::size_t count, const Points& p,
                                                                Vec3* b_n_nT) const {
  batch_kernel<8>(count, p, b_n_nT);
}
#else
#define SUNSIM_IGRF_AVX2 0
void IgrfModel::batch_avx2(std::size_t count, const Points& p, Vec3* b_n_nT) const {
  batch_portable(count, p, b_n_nT);  // never chosen: kernel_available(avx2) is false here
}
void IgrfModel::batch_avx512(std::size_t count, const Points& p, Vec3* b_n_nT) const {
  batch_portable(count, p, b_n_nT);  // never chosen: kernel_available(avx512) is false here
}
#endif

// --- the vectorised single point ------------------------------------------------------------------------------
// field_ned_nT evaluates one point with the operations of eval_geodetic<false> (the reference, kept above for
// synth and as Kernel::scalar) on every output, bit for bit, but fewer instructions:
//   * the Legendre recurrence of row n is linear per order m and independent across m, so it is computed four
//     orders at a time (P~_n^m for m = 1 .. n in a square layout, column m - 1; P_n^0 and the diagonal P~_n^n,
//     which have recurrences of their own, are computed apart and the diagonal put in its lane);
//   * the terms of the sums (g, h products) are computed G = W / 2 orders at a time, (g_m, h_m, g_m+1, ...),
//     and added to the (g, h) pair accumulators one order after the other, m = 1 .. n, as the reference adds
//     them: for G rows at a time (rows G b + 1 .. G b + G, which have the same number of groups of orders), the
//     rows' terms of a group are transposed so that one vector holds the G rows' pairs of one order, and one
//     addition adds that order's term to all G rows' accumulators (then the zeros of the orders beyond a row);
//     the rows' closing operations (x, z of the row, its powers of a/r) are done in G lanes as well, and their
//     contributions added to x, y, z row after row. The rows after the last whole block (row 13) add each
//     order's pair alone.
// The recurrence's lanes beyond the row (m >= n) have zero factors, so they hold zeros; a lane that the
// reference fills from another slot times a zero factor (rec_b = 0 for m = n - 1) may hold a zero of the other
// sign, which changes no sum (an accumulator starting at +0 never becomes -0, and x + (+-0) = x otherwise).
// No fused multiply-add: this file's -ffp-contract=off (CMakeLists.txt) is what keeps them out (the AVX2 target
// has no FMA, but AVX-512F's instruction set holds it). Compiled for AVX2 (point_avx2) and AVX-512F
// (point_avx512), chosen at run time as the batched kernels are; a CPU without AVX2 runs the reference.
// bench_igrf side by side: AVX2 0.173-0.189, AVX-512 0.159-0.176 us a point with each row's sums extracted pair by
// pair; with the blocks of rows (three runs, best of five each, against the binary before): AVX-512 0.160 ->
// 0.129-0.132 us (1 609 -> 1 316 instructions; 1 361 with the mask of the orders beyond a row), AVX2 1 920 ->
// 1 814 instructions.

#if SUNSIM_IGRF_LANES && SUNSIM_IGRF_AVX2
// The lanes' pairs (P, P) of the orders of one half of a vector, for the (g, h) pairs: W = 4 (two orders) or 8
// (four).
template <int W>
struct HalfPairs;
template <>
struct HalfPairs<4> {
  using V = LanesOf<4>::type;
  static SUNSIM_IGRF_INLINE void of(const V& v, int half, V& out) {  // (by reference: no vector in the ABI)
    out = half ? __builtin_shufflevector(v, v, 2, 2, 3, 3) : __builtin_shufflevector(v, v, 0, 0, 1, 1);
  }
};
template <>
struct HalfPairs<8> {
  using V = LanesOf<8>::type;
  static SUNSIM_IGRF_INLINE void of(const V& v, int half, V& out) {
    out = half ? __builtin_shufflevector(v, v, 4, 4, 5, 5, 6, 6, 7, 7)
               : __builtin_shufflevector(v, v, 0, 0, 1, 1, 2, 2, 3, 3);
  }
};

// acc += the G vectors v[0 .. G-1] of G (g, h) pairs (v[i]: row i's pairs of G orders), transposed: acc's pair i
// gets row i's pair of order 0, then of order 1, ... (W = 4: G = 2; W = 8: G = 4).
template <int W>
struct Transposed;
template <>
struct Transposed<4> {
  using V = LanesOf<4>::type;
  static SUNSIM_IGRF_INLINE void add(const V* v, V& acc) {
    acc += __builtin_shufflevector(v[0], v[1], 0, 1, 4, 5);
    acc += __builtin_shufflevector(v[0], v[1], 2, 3, 6, 7);
  }
};
template <>
struct Transposed<8> {
  using V = LanesOf<8>::type;
  static SUNSIM_IGRF_INLINE void add(const V* v, V& acc) {
    const V t0 = __builtin_shufflevector(v[0], v[1], 0, 1, 2, 3, 8, 9, 10, 11);    // a0 a1 b0 b1
    const V t1 = __builtin_shufflevector(v[0], v[1], 4, 5, 6, 7, 12, 13, 14, 15);  // a2 a3 b2 b3
    const V t2 = __builtin_shufflevector(v[2], v[3], 0, 1, 2, 3, 8, 9, 10, 11);    // c0 c1 d0 d1
    const V t3 = __builtin_shufflevector(v[2], v[3], 4, 5, 6, 7, 12, 13, 14, 15);  // c2 c3 d2 d3
    acc += __builtin_shufflevector(t0, t2, 0, 1, 4, 5, 8, 9, 12, 13);              // a0 b0 c0 d0
    acc += __builtin_shufflevector(t0, t2, 2, 3, 6, 7, 10, 11, 14, 15);            // a1 b1 c1 d1
    acc += __builtin_shufflevector(t1, t3, 0, 1, 4, 5, 8, 9, 12, 13);              // a2 b2 c2 d2
    acc += __builtin_shufflevector(t1, t3, 2, 3, 6, 7, 10, 11, 14, 15);            // a3 b3 c3 d3
  }
};

// The G sums of the pairs of v (g + h of each (g, h) pair), in G lanes.
template <int W>
struct PairSums;
template <>
struct PairSums<4> {
  using V = LanesOf<4>::type;
  using VG = LanesOf<2>::type;
  static SUNSIM_IGRF_INLINE void of(const V& v, VG& out) {  // (by reference: no vector in the ABI)
    out = __builtin_shufflevector(v, v, 0, 2) + __builtin_shufflevector(v, v, 1, 3);
  }
};
template <>
struct PairSums<8> {
  using V = LanesOf<8>::type;
  using VG = LanesOf<4>::type;
  static SUNSIM_IGRF_INLINE void of(const V& v, VG& out) {
    out = __builtin_shufflevector(v, v, 0, 2, 4, 6) + __builtin_shufflevector(v, v, 1, 3, 5, 7);
  }
};

// The vectorised single point for W lanes (inlined into point_avx2, W = 4, and point_avx512, W = 8): the
// recurrence W orders at a time, the terms W / 2 orders at a time. Compiled for the baseline instruction set
// (SSE2) the same code is slower than the reference (the wide shuffles), so a CPU without AVX2 runs the
// reference.
template <int W>
SUNSIM_IGRF_INLINE Vec3 IgrfModel::point_lanes(std::size_t iv, double dt, double alt_km, double st0, double ct0,
                                               double cl, double sl) const {
  using V = typename LanesOf<W>::type;
  using V2 = LanesOf<2>::type;
  constexpr int G = W / 2;                // orders per vector of (g, h) terms
  constexpr int chunks = sq_cols / W;     // vectors per row of the recurrence
  // eval_geodetic: geodetic -> geocentric [2], the same function.
  const Geocentric g = to_geocentric(alt_km, st0, ct0);
  const double r = g.r, ct = g.ct, st = g.st, cd = g.cd, sd = g.sd;  // geocentric colatitude

  // sum_geocentric<false>(iv, dt, r, st, ct, cl, sl), the same operations.
  constexpr int nmax = degree_capacity;
  // (cos m phi, sin m phi) and (m sin m phi, -m cos m phi), with zero pairs for m = nmax + 1 .. nmax + G - 1 (a
  // row's last group of orders reads them)
  alignas(64) double cs[2 * slots + 2 * (G - 1)];
  alignas(64) double mcs[2 * slots + 2 * (G - 1)];
  longitude_table(nmax, cl, sl, cs, mcs);
  for (int i = 2 * slots; i < 2 * slots + 2 * (G - 1); ++i) cs[i] = mcs[i] = 0.0;
  const double* const gh = pairs_.data() + iv * 2 * pair_stride;  // (g, h) per slot (padded: pair_stride)
  const double* const dgh = gh + pair_stride;                     // (dg, dh) per slot
  // P_n^0 and the diagonal P~_n^n.
  double p0[nmax + 1], diag[nmax + 1];
  p0[0] = 1.0;
  diag[0] = 0.0;
  diag[1] = 1.0;
  SUNSIM_IGRF_UNROLL
  for (int n = 1; n <= nmax; ++n) {
    const int k0 = slot(n, 0);
    p0[n] = rec_a_[k0] * ct * p0[n - 1] - rec_b_[k0] * p0[n >= 2 ? n - 2 : 0];
    if (n >= 2) diag[n] = rec_a_[k0 + n] * st * diag[n - 1];
  }
  // P~_n^m, m >= 1: row n, chunk c holds m = W c + 1 .. W c + W. The chunks a row reads before they are
  // computed (rows W c - 1 and W c of chunk c) are zeros.
  const V zero = {};
  V pt[nmax + 1][chunks];
  pt[0][0] = zero;
  pt[1][0] = zero;
  pt[1][0][0] = 1.0;  // P~_1^1
  for (int c = 1; c < chunks && W * c <= nmax; ++c) pt[W * c - 1][c] = pt[W * c][c] = zero;
  const double ratio = reference_radius_km / r;
  double rr = ratio * ratio;
  double x = 0, y = 0, z = 0;
  V ep[nmax + 1][chunks];  // row n: deriv_e * P~_{n-1}^m (n >= 2)
  // Row n's recurrence: P~_n^m, m = 1 .. n (the diagonal put in its lane), and ep[n].
  auto recurrence = [&](int n) SUNSIM_IGRF_INLINE_LAMBDA {
    if (n < 2) return;
    SUNSIM_IGRF_UNROLL
    for (int c = 0; c <= (n - 1) / W; ++c) {
      V a, b, e;
      std::memcpy(&a, sq_a_.data() + n * sq_cols + W * c, sizeof a);
      std::memcpy(&b, sq_b_.data() + n * sq_cols + W * c, sizeof b);
      std::memcpy(&e, sq_e_.data() + n * sq_cols + W * c, sizeof e);
      const V p1 = pt[n - 1][c];
      V pk = a * ct * p1 - b * pt[n - 2][c];
      if (c == (n - 1) / W) pk[(n - 1) % W] = diag[n];
      pt[n][c] = pk;
      ep[n][c] = e * p1;
    }
  };
  // v's first `orders` (g, h) pairs kept, the others set to +0 (a mask: one AND).
  auto keep_orders = [&](V& v, int orders) SUNSIM_IGRF_INLINE_LAMBDA {
    using M = typename LanesOf<W>::mask;
    M keep, bits;
    for (int l = 0; l < W; ++l) keep[l] = l < 2 * orders ? -1 : 0;
    std::memcpy(&bits, &v, sizeof bits);
    bits &= keep;
    std::memcpy(&v, &bits, sizeof v);
  };
  // Row n's terms of the orders m = G q + 1 .. G q + G, (g, h) pairs: ts of S, te of the east sum, tw of W. The
  // orders beyond the row (whose slots hold the next row's coefficients) get zero coefficients, and W's terms
  // from m = n on are zeros (the reference has none there): so they are zeros of either sign even where a
  // coefficient g + dt dg overflows (a date ~1e300 years away), where a product with P~ = 0 would be a NaN.
  auto terms = [&](int n, int q, V& ts, V& te, V& tw) SUNSIM_IGRF_INLINE_LAMBDA {
    const int m = G * q + 1;
    const int k = slot(n, m);
    V pkd, epd;
    HalfPairs<W>::of(pt[n][q / 2], q % 2, pkd);
    V gv, dg, csv, mcv;
    std::memcpy(&gv, gh + 2 * k, sizeof gv);
    std::memcpy(&dg, dgh + 2 * k, sizeof dg);
    std::memcpy(&csv, cs + 2 * m, sizeof csv);
    std::memcpy(&mcv, mcs + 2 * m, sizeof mcv);
    V ghv = gv + dt * dg;  // [1, Eq. 2]
    if (m + G - 1 > n) keep_orders(ghv, n - m + 1);
    const V ghc = ghv * csv;
    ts = ghc * pkd;
    te = ghv * mcv * pkd;
    tw = zero;
    if (m < n) {
      HalfPairs<W>::of(ep[n][q / 2], q % 2, epd);
      tw = ghc * epd;
      if (m + G - 1 >= n) keep_orders(tw, n - m);
    }
  };
  // Row n's contribution from its sums S, east and W ((g, h) parts), in the order of the reference.
  auto finish = [&](int n, const V2& s, const V2& east, const V2& w) SUNSIM_IGRF_INLINE_LAMBDA {
    const double s_n = s[0] + s[1];
    const int k0 = slot(n, 0);
    const double g0 = gh[2 * k0] + dt * dgh[2 * k0];
    const double xn = n * ct * s_n - (w[0] + w[1]) - g0 * deriv_0_[n] * st * pt[n][0][0];
    const double zn = g0 * p0[n] + st * s_n;
    rr *= ratio;  // (a/r)^(n+2)
    x += rr * xn;
    y += rr * (east[0] + east[1]);
    z -= rr * (n + 1) * zn;
  };
  // finish for the G rows n0 .. n0 + G - 1 of a block, their sums' pairs side by side (acc_*: row i's (g, h) in
  // lanes 2 i, 2 i + 1): the rows' operations done in G lanes (rows), then their contributions added to x, y, z
  // row after row as finish adds them.
  using VG = typename LanesOf<G>::type;
  auto finish_rows = [&](int n0, const V& acc_s, const V& acc_e, const V& acc_w) SUNSIM_IGRF_INLINE_LAMBDA {
    VG s_n, e_n, w_n;
    PairSums<W>::of(acc_s, s_n);
    PairSums<W>::of(acc_e, e_n);
    PairSums<W>::of(acc_w, w_n);
    VG nv, n1v, g, dg, dv, p0v, ptv, rrv;
    SUNSIM_IGRF_UNROLL
    for (int i = 0; i < G; ++i) {
      const int n = n0 + i, k0 = slot(n, 0);
      nv[i] = n;
      n1v[i] = n + 1;
      g[i] = gh[2 * k0];
      dg[i] = dgh[2 * k0];
      dv[i] = deriv_0_[n];
      p0v[i] = p0[n];
      ptv[i] = pt[n][0][0];
      rr *= ratio;  // (a/r)^(n+2)
      rrv[i] = rr;
    }
    const VG g0 = g + dt * dg;
    const VG xn = nv * ct * s_n - w_n - g0 * dv * st * ptv;
    const VG zn = g0 * p0v + st * s_n;
    const VG tx = rrv * xn, ty = rrv * e_n, tz = rrv * n1v * zn;
    SUNSIM_IGRF_UNROLL
    for (int i = 0; i < G; ++i) {
      x += tx[i];
      y += ty[i];
      z -= tz[i];
    }
  };
  // The sums, G rows at a time: rows G b + 1 .. G b + G have b + 1 groups of orders each. Their terms of one
  // group, G vectors of G pairs (one row each), are transposed into G vectors of one order each (the rows' pairs
  // side by side), which are added to the rows' accumulators one order after the other: each row's pair gets
  // its terms in the reference's order, m = 1 .. n, then the zeros of the orders beyond the row (x + (+-0) = x:
  // an accumulator starting at +0 never becomes -0). A G x G transpose and G additions replace G^2 pair
  // extractions and additions.
  constexpr int blocks = nmax / G;
  SUNSIM_IGRF_UNROLL
  for (int bl = 0; bl < blocks; ++bl) {
    const int n0 = G * bl + 1;
    SUNSIM_IGRF_UNROLL
    for (int i = 0; i < G; ++i) recurrence(n0 + i);
    V acc_s = zero, acc_e = zero, acc_w = zero;
    SUNSIM_IGRF_UNROLL
    for (int q = 0; q <= bl; ++q) {
      V ts[G], te[G], tw[G];
      SUNSIM_IGRF_UNROLL
      for (int i = 0; i < G; ++i) terms(n0 + i, q, ts[i], te[i], tw[i]);
      Transposed<W>::add(ts, acc_s);
      Transposed<W>::add(te, acc_e);
      Transposed<W>::add(tw, acc_w);
    }
    finish_rows(n0, acc_s, acc_e, acc_w);
  }
  // The rows after the last whole block, one at a time: each group's terms added order by order.
  SUNSIM_IGRF_UNROLL
  for (int n = blocks * G + 1; n <= nmax; ++n) {
    recurrence(n);
    V2 s = {0.0, 0.0}, east = {0.0, 0.0}, w = {0.0, 0.0};  // S, the east sum and W (g, h parts)
    SUNSIM_IGRF_UNROLL
    for (int q = 0; G * q + 1 <= n; ++q) {  // orders m .. m + G - 1
      const int m = G * q + 1;
      V ts, te, tw;
      terms(n, q, ts, te, tw);
      SUNSIM_IGRF_UNROLL
      for (int j = 0; j < G; ++j) {  // order m + j: the reference's next term of each sum
        if (m + j > n) break;
        s += V2{ts[2 * j], ts[2 * j + 1]};
        east += V2{te[2 * j], te[2 * j + 1]};
        if (m + j < n) w += V2{tw[2 * j], tw[2 * j + 1]};
      }
    }
    finish(n, s, east, w);
  }
  return Vec3(x * cd + z * sd, y, z * cd - x * sd);  // back to the geodetic frame [2]
}

// AVX2 and AVX-512F (no fused multiply-add: -ffp-contract=off), chosen at run time where the CPU has them.
__attribute__((target("avx2"))) Vec3 IgrfModel::point_avx2(std::size_t iv, double dt, double alt_km, double st,
                                                           double ct, double cl, double sl) const {
  return point_lanes<4>(iv, dt, alt_km, st, ct, cl, sl);
}
__attribute__((target("avx512f"))) Vec3 IgrfModel::point_avx512(std::size_t iv, double dt, double alt_km,
                                                               double st, double ct, double cl, double sl) const {
  return point_lanes<8>(iv, dt, alt_km, st, ct, cl, sl);
}
#define SUNSIM_IGRF_POINT_AVX2 1
#else
Vec3 IgrfModel::point_avx2(std::size_t iv, double dt, double alt_km, double st, double ct, double cl,
                           double sl) const {  // never chosen: kernel_available(avx2) is false here
  const IgrfField b = eval_geodetic<false>(iv, dt, alt_km, st, ct, cl, sl);
  return Vec3(b.x, b.y, b.z);
}
Vec3 IgrfModel::point_avx512(std::size_t iv, double dt, double alt_km, double st, double ct, double cl,
                             double sl) const {  // never chosen: kernel_available(avx512) is false here
  return point_avx2(iv, dt, alt_km, st, ct, cl, sl);
}
#define SUNSIM_IGRF_POINT_AVX2 0
#endif

namespace {
#if SUNSIM_IGRF_POINT_AVX2
// Read once at start-up (a call before this initialiser runs takes the reference: the same bits).
const bool point_uses_avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2") != 0);
const bool point_uses_avx512 = (__builtin_cpu_init(), __builtin_cpu_supports("avx512f") != 0);
#else
const bool point_uses_avx2 = false;
const bool point_uses_avx512 = false;
#endif
}  // namespace

Vec3 IgrfModel::field_ned_nT(double year_dec, double sin_lat, double cos_lat, double sin_lon, double cos_lon,
                             double h_m) const {
  const std::size_t iv = interval_at(year_dec);
  // colatitude = pi/2 - lat: sin(colat) = cos(lat), cos(colat) = sin(lat)
  const double dt = year_dec - epochs_[iv];
  const double alt_km = units::m_to_km(h_m);
  if (point_uses_avx512) return point_avx512(iv, dt, alt_km, cos_lat, sin_lat, cos_lon, sin_lon);
  if (point_uses_avx2) return point_avx2(iv, dt, alt_km, cos_lat, sin_lat, cos_lon, sin_lon);
  const IgrfField b = eval_geodetic<false>(iv, dt, alt_km, cos_lat, sin_lat, cos_lon, sin_lon);
  return Vec3(b.x, b.y, b.z);
}

Vec3 IgrfModel::field_ned_nT(double year_dec, double sin_lat, double cos_lat, double sin_lon, double cos_lon,
                             double h_m, Kernel kernel) const {
  const std::size_t iv = interval_at(year_dec);
  const double dt = year_dec - epochs_[iv];
  const double alt_km = units::m_to_km(h_m);
  switch (kernel) {
    case Kernel::scalar:
    case Kernel::portable: {  // the reference: the single-point code before the vectorised one
      const IgrfField b = eval_geodetic<false>(iv, dt, alt_km, cos_lat, sin_lat, cos_lon, sin_lon);
      return Vec3(b.x, b.y, b.z);
    }
    case Kernel::avx2:
      if (!kernel_available(Kernel::avx2))
        throw ConfigError("igrf: kernel avx2 forced on a CPU without AVX2; allowed here: scalar, portable");
      return point_avx2(iv, dt, alt_km, cos_lat, sin_lat, cos_lon, sin_lon);
    case Kernel::avx512:
      if (!kernel_available(Kernel::avx512))
        throw ConfigError("igrf: kernel avx512 forced on a CPU without AVX-512F; allowed here: scalar, portable" +
                          std::string(kernel_available(Kernel::avx2) ? ", avx2" : ""));
      return point_avx512(iv, dt, alt_km, cos_lat, sin_lat, cos_lon, sin_lon);
    default:
      return field_ned_nT(year_dec, sin_lat, cos_lat, sin_lon, cos_lon, h_m);
  }
}

bool IgrfModel::kernel_available(Kernel kernel) {
  if (kernel != Kernel::avx2 && kernel != Kernel::avx512) return true;
#if SUNSIM_IGRF_AVX2
  return kernel == Kernel::avx2 ? __builtin_cpu_supports("avx2") : __builtin_cpu_supports("avx512f");
#else
  return false;
#endif
}

IgrfModel::Kernel IgrfModel::kernel_chosen() {
  if (kernel_available(Kernel::avx512)) return Kernel::avx512;
  return kernel_available(Kernel::avx2) ? Kernel::avx2 : Kernel::portable;
}

void IgrfModel::field_ned_nT_batch(std::size_t count, const Points& p, Vec3* b_n_nT, Kernel kernel) const {
  if (kernel == Kernel::automatic) kernel = kernel_chosen();
  switch (kernel) {
    case Kernel::scalar:
      for (std::size_t i = 0; i < count; ++i)
        b_n_nT[i] = field_ned_nT(p.year_dec[i], p.sin_lat[i], p.cos_lat[i], p.sin_lon[i], p.cos_lon[i], p.h_m[i]);
      return;
    case Kernel::avx2:
      if (!kernel_available(Kernel::avx2))
        throw ConfigError("igrf: kernel avx2 forced on a CPU without AVX2; allowed here: scalar, portable");
      batch_avx2(count, p, b_n_nT);
      return;
    case Kernel::avx512:
      if (!kernel_available(Kernel::avx512))
        throw ConfigError("igrf: kernel avx512 forced on a CPU without AVX-512F; allowed here: scalar, portable" +
                          std::string(kernel_available(Kernel::avx2) ? ", avx2" : ""));
      batch_avx512(count, p, b_n_nT);
      return;
    default:
      batch_portable(count, p, b_n_nT);
      return;
  }
}

}  // namespace adcs
