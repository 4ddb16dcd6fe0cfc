// orbit.cpp — two-body propagation: Kepler's equation, anomalies, perifocal -> TEME.
//
// References:
//   [1] Vallado (2013), Alg. 2 (KepEqtnE, p. 65), Eq. 2-9..2-14 (anomalies), Alg. 9 (RV2COE), Alg. 10 (COE2RV,
//       p. 118), Ex. 2-1 and Ex. 2-4 (tests).
//   [2] The assignment: M(t) = M0 + n t, n = sqrt(mu / a^3), Kepler by Newton, tan(nu/2) = sqrt((1+e)/(1-e))
//       tan(E/2) with nu/2 and E/2 in the same quadrant; its worked example is SatelliteToolbox.jl's two-body.
//   [3] Danby, J. M. A. (1988). Fundamentals of Celestial Mechanics, 2nd ed. Willmann-Bell, Ch. 6: the
//       starting value E0 = M + 0.85 e sign(sin M) for Newton's method on Kepler's equation.
// Method (solve_kepler): f(E) = E - e sin E - M is increasing (f' = 1 - e cos E >= 1 - e > 0) and its root lies in
//   [M - e, M + e] (|E - M| = e |sin E| <= e). Newton from Danby's start [3], kept inside that bracket: a step
//   that would leave the bracket is replaced by bisection, and the bracket shrinks at every step. This converges
//   for every 0 <= e < 1 and every M (including e -> 1, M -> 0, where f' -> 1 - e is small); it stops when a
//   step falls to 1e-15 rad (the ulp of 2 pi is 8.9e-16), leaving |E - e sin E - M| at the rounding level.
//   For e < 0.5, sin E and cos E are taken from libm once, at the start, and turned by each step after it
//   (small_rotation.hpp; above, libm's at every iterate): the iterates' libm sincos calls were most of a sample's
//   cost. The position and velocity then need no angle:
//   cos nu and sin nu follow from cos E and sin E [1, Eq. 2-9, 2-10]; nu itself (an output column) is
//   true_from_eccentric(E), where asked (the environment's blocks leave it to the rows that print it).
#include "adcs/orbit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "adcs/attitude.hpp"
#include "adcs/error.hpp"
#include "adcs/remainder.hpp"
#include "adcs/units.hpp"
#include "lanes/vectors.hpp"
#include "small_rotation.hpp"

namespace adcs {
namespace {

constexpr double two_pi = units::two_pi;
constexpr double earth_equatorial_radius = 6378137.0;  // m, WGS84 a (NIMA TR8350.2): the perigee floor

// x reduced to [0, 2 pi).
double wrap_two_pi(double x) {
  double r = fmod_exact(x, two_pi);  // std::fmod's bits, faster (remainder.hpp)
  if (r < 0.0) r += two_pi;
  if (r >= two_pi) r = 0.0;  // -tiny + 2 pi rounded to 2 pi
  return r;
}

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

void check_eccentricity(double e, const char* where) {
  if (!(e >= 0.0 && e < 1.0)) {
    throw ConfigError(std::string(where) + ": eccentricity e = " + num(e) +
                      " is outside [0, 1) (elliptic orbits only)");
  }
}

}  // namespace

double solve_kepler(double M, double e) {
  double E;
  solve_kepler_many(&M, 1, e, &E);
  return E;
}

namespace {
// ---- Newton's steps in SIMD lanes ---------------------------------------------------------------------------
// The iteration below for W anomalies at once, one per lane of a vector (AVX-512F: 8; AVX2: 4, where the CPU
// also has FMA, as lanes/vectors.hpp chooses; no fused multiply-add: this file's -ffp-contract=off), each lane
// the scalar statements' operations while its own iteration goes on, so the same bits. Its domain is the common
// path: every step stays in the bracket and is turned (no bisection, no libm sine); if a lane leaves it,
// kepler_lanes returns false before writing anything and the anomalies iterate one by one instead.
#if defined(__GNUC__) && defined(__x86_64__)
#define SUNSIM_KEPLER_LANES 1
template <int W>
inline __attribute__((always_inline)) bool kepler_lanes(const double* M_in, double e, const double* lo_in,
                                                        const double* hi_in, double* E_io, double* s_io, double* c_io,
                                                        int max_iterations) {
  using L = LaneOps<W>;
  using V = typename L::V;
  using Mk = typename L::M;
  V M, lo, hi, E, s, c;  // W consecutive doubles each (unaligned loads); the bracket is the lanes' own
  L::load(M_in, M);
  L::load(lo_in, lo);
  L::load(hi_in, hi);
  L::load(E_io, E);
  L::load(s_io, s);
  L::load(c_io, c);
  Mk going = ~Mk{};  // every lane
  for (int k = 0; k < max_iterations; ++k) {
    const V f = E - e * s - M;
    going = going & ~(f == 0.0);  // converged: no step
    if (!L::any(going)) break;
    const Mk pos = f > 0.0;
    hi = going & pos ? E : hi;
    lo = going & ~pos ? E : lo;
    const V E_next = E - f / (1.0 - e * c);
    if (L::any(going & ~((E_next > lo) & (E_next < hi)))) return false;  // a bisection
    const V step = E_next - E;
    V a;
    L::abs(step, a);
    if (L::any(going & ~(a <= detail::small_turn_max))) return false;  // libm's sine and cosine
    V s1 = s, c1 = c;
    detail::turn_by_small_angle(s1, c1, step);
    E = going ? E_next : E;
    s = going ? s1 : s;
    c = going ? c1 : c;
    going = going & ~((a <= 1e-15) | (hi - lo <= 1e-15));
  }
  L::store(E, E_io);
  L::store(s, s_io);
  L::store(c, c_io);
  return true;
}
__attribute__((target("avx2"))) bool kepler_lanes4(const double* M, double e, const double* lo, const double* hi,
                                                   double* E, double* s, double* c, int max_iterations) {
  return kepler_lanes<4>(M, e, lo, hi, E, s, c, max_iterations);
}
__attribute__((target("avx512f"))) bool kepler_lanes8(const double* M, double e, const double* lo, const double* hi,
                                                      double* E, double* s, double* c, int max_iterations) {
  return kepler_lanes<8>(M, e, lo, hi, E, s, c, max_iterations);
}
// Read once at start-up (a call before this initialiser runs iterates in scalars: the same bits).
const int kepler_width = cpu_lanes();  // lanes/vectors.hpp
#else
#define SUNSIM_KEPLER_LANES 0
#endif
}  // namespace

void solve_kepler_many(const double* M_in, std::size_t n, double e, double* E_out, double* sin_E, double* cos_E) {
  // The anomalies side by side (the iteration one step at a time for those still iterating), the same operations
  // for each: the answer of one does not depend on the others.
  constexpr std::size_t most = 64;
  if (n > most) {
    for (std::size_t i0 = 0; i0 < n; i0 += most) {
      const std::size_t m = std::min(most, n - i0);
      solve_kepler_many(M_in + i0, m, e, E_out + i0, sin_E ? sin_E + i0 : nullptr, cos_E ? cos_E + i0 : nullptr);
    }
    return;
  }
  check_eccentricity(e, "solve_kepler");
  double M[most], lo[most], hi[most], E[most], s[most], c[most];
  bool going[most];
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(M_in[i]))
      throw ConfigError("solve_kepler: mean anomaly M = " + num(M_in[i]) + " rad is not finite");
    M[i] = wrap_two_pi(M_in[i]);
  }
  if (e == 0.0) {
    for (std::size_t i = 0; i < n; ++i) {
      E_out[i] = M[i];
      if (sin_E) sin_E[i] = std::sin(M[i]);
      if (cos_E) cos_E[i] = std::cos(M[i]);
    }
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = M[i] - e;  // the root's bracket
    hi[i] = M[i] + e;
    // Danby's start [3], E = M + 0.85 e sign(sin M). M is in [0, 2 pi): sin M >= 0 exactly for M <= pi_double
    // (the double nearest pi is below pi, the next one above it; sin is correctly signed there), so the sign
    // needs no sine (test_orbit checks the equivalence around 0, pi and 2 pi).
    E[i] = M[i] + 0.85 * e * (M[i] <= units::pi ? 1.0 : -1.0);
    if (!(E[i] > lo[i] && E[i] < hi[i])) E[i] = 0.5 * (lo[i] + hi[i]);
    s[i] = std::sin(E[i]);
    c[i] = std::cos(E[i]);
    going[i] = true;
  }
  // Newton [1, Alg. 2], kept in the bracket (bisection when a step would leave it); sin E and cos E turned by each
  // step (small_rotation.hpp), libm's after a bisection or a step above 1/64 rad. Only for e < 0.5: a turn adds
  // about an ulp to the pair, which moves the iteration's fixed point by e ulp / (1 - e cos E), below the 1e-15
  // stop for e < 0.5 but not as e -> 1 (at 0.9999 the stop was never met: 100 iterations, E 10x less accurate),
  // so a more eccentric orbit takes libm's sine and cosine at every iterate, as before.
  const bool turn = e < 0.5;
  constexpr int max_iterations = 100;
#if SUNSIM_KEPLER_LANES
  // whole groups in lanes where the CPU has them (each group's anomalies done there, or left to the loop below)
  if (turn && kepler_width > 0) {
    const std::size_t w = static_cast<std::size_t>(kepler_width);
    for (std::size_t g = 0; g + w <= n; g += w)
      if (w == 8 ? kepler_lanes8(M + g, e, lo + g, hi + g, E + g, s + g, c + g, max_iterations)
                 : kepler_lanes4(M + g, e, lo + g, hi + g, E + g, s + g, c + g, max_iterations))
        for (std::size_t l = 0; l < w; ++l) going[g + l] = false;
  }
#endif
  for (int k = 0; k < max_iterations; ++k) {
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!going[i]) continue;
      const double f = E[i] - e * s[i] - M[i];
      if (f == 0.0) {
        going[i] = false;
        continue;
      }
      if (f > 0.0) {
        hi[i] = E[i];
      } else {
        lo[i] = E[i];
      }
      double E_next = E[i] - f / (1.0 - e * c[i]);
      bool fresh = false;
      if (!(E_next > lo[i] && E_next < hi[i])) {
        E_next = 0.5 * (lo[i] + hi[i]);
        fresh = true;
      }
      const double step = E_next - E[i];
      E[i] = E_next;
      if (fresh || !turn || !(std::abs(step) <= detail::small_turn_max)) {
        s[i] = std::sin(E[i]);
        c[i] = std::cos(E[i]);
      } else {
        detail::turn_by_small_angle(s[i], c[i], step);
      }
      if (std::abs(step) <= 1e-15 || hi[i] - lo[i] <= 1e-15) {
        going[i] = false;
        continue;
      }
      any = true;
    }
    if (!any) break;
  }
  for (std::size_t i = 0; i < n; ++i) {
    E_out[i] = wrap_two_pi(E[i]);
    if (sin_E) sin_E[i] = s[i];
    if (cos_E) cos_E[i] = c[i];
  }
}

double true_from_eccentric(double E, double e) {
  // [2]: nu/2 and E/2 share the quadrant, so atan2 of the half-angle form gives the right one.
  return wrap_two_pi(2.0 * std::atan2(std::sqrt(1.0 + e) * std::sin(0.5 * E), std::sqrt(1.0 - e) * std::cos(0.5 * E)));
}

double eccentric_from_true(double nu, double e) {
  return wrap_two_pi(2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(0.5 * nu), std::sqrt(1.0 + e) * std::cos(0.5 * nu)));
}

double mean_from_eccentric(double E, double e) { return wrap_two_pi(E - e * std::sin(E)); }  // Kepler's equation

TwoBodyOrbit::TwoBodyOrbit(const KeplerElements& el) : el_(el) {
  if (!(std::isfinite(el.a) && el.a > 0.0)) {
    throw ConfigError("orbit: semi-major axis a = " + num(el.a) + " m must be finite and > 0");
  }
  check_eccentricity(el.e, "orbit");
  const struct {
    const char* name;
    double value;
  } angles[] = {{"inclination i", el.i},
                {"RAAN", el.raan},
                {"argument of perigee", el.argp},
                {el.kind == AnomalyKind::mean ? "initial mean anomaly" : "initial true anomaly", el.anomaly}};
  for (const auto& angle : angles) {
    if (!std::isfinite(angle.value)) {
      throw ConfigError(std::string("orbit: ") + angle.name + " = " + num(angle.value) + " rad must be finite");
    }
  }
  const double r_perigee = el.a * (1.0 - el.e);
  if (!(r_perigee > earth_equatorial_radius)) {
    throw ConfigError("orbit: perigee radius a (1 - e) = " + num(r_perigee) + " m (a = " + num(el.a) +
                      " m, e = " + num(el.e) + ") must be above the Earth's equatorial radius 6378137 m");
  }
  n_ = std::sqrt(earth::mu / (el.a * el.a * el.a));  // [2]
  M0_ = el.kind == AnomalyKind::mean ? wrap_two_pi(el.anomaly)
                                     : mean_from_eccentric(eccentric_from_true(el.anomaly, el.e), el.e);
  // Perifocal -> TEME: ROT3(-RAAN) ROT1(-i) ROT3(-argp) [1, Alg. 10].
  D_i_pqw_ = rot3(-el.raan) * rot1(-el.i) * rot3(-el.argp);
  const double p = el.a * (1.0 - el.e * el.e);  // constants of at(): computed once, the same bits
  k_ = std::sqrt(earth::mu / p);
  q_ = std::sqrt(1.0 - el.e * el.e);
  b_ = el.a * q_;
}

double TwoBodyOrbit::period() const { return two_pi / n_; }  // = 2 pi sqrt(a^3 / mu)

OrbitState TwoBodyOrbit::at(double t) const {
  OrbitState s;
  at_many(&t, 1, &s);
  return s;
}

void TwoBodyOrbit::at_many(const double* t, std::size_t n, OrbitState* out, bool true_anomaly) const {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t[i])) throw ConfigError("orbit: time t = " + num(t[i]) + " s since the epoch must be finite");
    out[i].M = wrap_two_pi(M0_ + n_ * t[i]);  // [2]
  }
  const double e = el_.e, a = el_.a, b = b_, k = k_, q = q_;
  double M[64], E[64], sE[64], cE[64];
  for (std::size_t i0 = 0; i0 < n; i0 += 64) {
    const std::size_t m = std::min<std::size_t>(64, n - i0);
    for (std::size_t i = 0; i < m; ++i) M[i] = out[i0 + i].M;
    solve_kepler_many(M, m, e, E, sE, cE);
    for (std::size_t i = 0; i < m; ++i) {
      OrbitState& s = out[i0 + i];
      s.E = E[i];
      // COE2RV [1, Alg. 10] with the true anomaly's cosine and sine from E's [1, Eq. 2-9, 2-10]:
      // cos nu = (cos E - e) / (1 - e cos E), sin nu = sqrt(1 - e^2) sin E / (1 - e cos E); the perifocal
      // position r (cos nu, sin nu) = (a (cos E - e), b sin E), the velocity sqrt(mu / p) (-sin nu, e + cos nu).
      const double den = 1.0 - e * cE[i];
      const double cn = (cE[i] - e) / den, sn = q * sE[i] / den;
      s.nu = true_anomaly ? true_from_eccentric(E[i], e) : std::numeric_limits<double>::quiet_NaN();
      s.r_i = D_i_pqw_ * Vec3(a * (cE[i] - e), b * sE[i], 0.0);
      s.v_i = D_i_pqw_ * Vec3(-k * sn, k * (e + cn), 0.0);
    }
  }
}

KeplerElements kepler_from_rv(const Vec3& r_i, const Vec3& v_i, double mu) {
  if (!r_i.allFinite() || !v_i.allFinite() || !(std::isfinite(mu) && mu > 0.0)) {
    throw ConfigError("kepler_from_rv: r, v and mu must be finite (and mu > 0)");
  }
  const Vec3 h = r_i.cross(v_i);
  const double h_norm = h.norm();
  const double r = r_i.norm();
  if (!(h_norm > 0.0) || !(r > 0.0)) {
    throw ConfigError("kepler_from_rv: r x v = 0 (rectilinear or null state); no orbital plane");
  }
  const double v2 = v_i.squaredNorm();
  const double energy = 0.5 * v2 - mu / r;  // specific mechanical energy [1, Alg. 9]
  if (!(energy < 0.0)) {
    throw ConfigError("kepler_from_rv: specific energy " + num(energy) + " m^2/s^2 >= 0: not an elliptic orbit");
  }
  const Vec3 w = h / h_norm;                                            // orbit normal
  const Vec3 e_vec = ((v2 - mu / r) * r_i - r_i.dot(v_i) * v_i) / mu;  // eccentricity vector
  const Vec3 n_vec(-h.y(), h.x(), 0.0);                                // K x h: towards the ascending node

  KeplerElements el;
  el.kind = AnomalyKind::true_anomaly;
  el.a = -mu / (2.0 * energy);
  el.e = e_vec.norm();
  el.i = std::atan2(std::hypot(h.x(), h.y()), h.z());
  constexpr double tiny = 1e-11;
  const bool circular = el.e < tiny;
  const bool equatorial = el.i < tiny || el.i > units::pi - tiny;
  // Angles as atan2(sin, cos) with the sine taken along the orbit normal: quadrant-safe, no acos.
  const auto angle = [&w](const Vec3& from, const Vec3& to) {
    return wrap_two_pi(std::atan2(from.cross(to).dot(w), from.dot(to)));
  };
  const Vec3 x_axis = Vec3::UnitX();
  el.raan = equatorial ? 0.0 : wrap_two_pi(std::atan2(n_vec.y(), n_vec.x()));
  const Vec3 node = equatorial ? x_axis : n_vec;  // the reference direction in the plane
  if (circular) {
    el.argp = 0.0;
    el.anomaly = angle(node, r_i);  // argument of latitude (or true longitude if equatorial too)
  } else {
    el.argp = angle(node, e_vec);
    el.anomaly = angle(e_vec, r_i);
  }
  // Retrograde equatorial (i = pi): the angles are measured about w = -Z, which is what COE2RV's ROT1(-pi)
  // expects, so kepler_from_rv and TwoBodyOrbit stay inverse to each other there too.
  return el;
}

}  // namespace adcs
