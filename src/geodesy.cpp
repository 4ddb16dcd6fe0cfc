// geodesy.cpp — WGS84 geodetic <-> ECEF.
//
// References:
//   [1] NIMA TR8350.2 (2000), Table 3.1 (a, 1/f) and Eq. 4-14 (geodetic -> ECEF).
//   [2] Vallado (2013), Alg. 12 (ECEF -> geodetic by iteration, p. 172) and Ex. 3-3.
//   [3] Eberly, D. (2008, rev. 2020). "Distance from a Point to an Ellipse, an Ellipsoid, or a Hyperellipsoid",
//       Geometric Tools: the foot point of (p, z) on the meridian ellipse as a root of a function of the
//       parametric angle, solved by Newton's method.
// Method (ecef_to_geodetic): in the meridian plane the point is (p, z), p = hypot(x, y) >= 0, and the ellipse is
//   (a cos(beta), b sin(beta)) with beta the reduced (parametric) latitude of the foot point. The foot point's
//   normal passes through (p, z) when
//       f(beta) = (a^2 - b^2) sin(beta) cos(beta) - a p sin(beta) + b z cos(beta) = 0,
//       f'(beta) = (a^2 - b^2) cos(2 beta) - a p cos(beta) - b z sin(beta).
//   Newton from beta0 = atan2(a z, b p) (the point scaled radially onto the ellipse), with sin(beta) and cos(beta)
//   carried, not beta: beta0's as (a z, b p) normalised, then turned by each step (small_rotation.hpp). Near the root
//   -f' ~ b (b + h) - (a^2 - b^2), which stays above 3.9e13 m^2 for every height above -100 km (it would vanish
//   only within (a^2 - b^2)/b ~ 43 km of the centre, inside the evolute), so the iteration converges
//   quadratically: at most 3 steps over the tests' sweep of 200 000 points.
//   At the poles (p = 0) beta0 = +-pi/2 is already the root. Then
//       tan(lat) = (a / b) tan(beta),  h = (p - a cos(beta)) cos(lat) + (z - b sin(beta)) sin(lat),
//   sin(lat) and cos(lat) being (a sin(beta), b cos(beta)) normalised (no trigonometry at all),
//   the height being the projection of the point minus its foot point on the normal: no cancellation near the
//   surface and no division by cos(lat) at the poles.
//   Measured (tests/test_geodesy.cpp): round trips from -100 km to 100 000 km, poles included, agree to
//   1.5e-8 m (the ulp of 1e8 m) and 2.2e-16 rad, far inside the 1e-6 m / 1e-11 rad the header promises.
#include "adcs/geodesy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "adcs/error.hpp"
#include "adcs/units.hpp"
#include "lanes/vectors.hpp"
#include "small_rotation.hpp"

namespace adcs {

Vec3 geodetic_to_ecef(const Geodetic& g) {
  // [1, Eq. 4-14]: N = a / sqrt(1 - e^2 sin^2 lat) is the prime-vertical radius of curvature.
  const double sl = std::sin(g.lat), cl = std::cos(g.lat);
  const double N = wgs84::a / std::sqrt(1.0 - wgs84::e2 * sl * sl);
  return Vec3((N + g.h) * cl * std::cos(g.lon), (N + g.h) * cl * std::sin(g.lon), (N * (1.0 - wgs84::e2) + g.h) * sl);
}

Geodetic ecef_to_geodetic(const Vec3& r_e) {
  GeodeticPoint m;
  ecef_to_geodetic_points(&r_e, 1, &m, true);
  Geodetic g;
  g.lon = (m.p == 0.0) ? 0.0 : std::atan2(r_e.y(), r_e.x());  // on the axis: longitude 0 by convention
  if (g.lon <= -units::pi) g.lon += units::two_pi;             // (-pi, pi]
  g.lat = m.lat;
  g.h = m.h;
  return g;
}

GeodeticPoint ecef_to_geodetic_point(const Vec3& r_e) {
  GeodeticPoint g;
  ecef_to_geodetic_points(&r_e, 1, &g, true);
  return g;
}

namespace {
// ---- Newton's steps on beta in SIMD lanes ---------------------------------------------------------------------
// The iteration below for W points at once, one per lane of a vector (AVX-512F: 8; AVX2: 4, where the CPU also
// has FMA, as lanes/vectors.hpp chooses; no fused multiply-add: this file's -ffp-contract=off), each lane the
// scalar statements' operations while its own iteration goes on, so the same bits. Its domain is the common
// path: every step small enough to be turned (no libm sine) and every lane converged within the iterations; if
// a lane leaves it, beta_lanes returns false before writing anything and the points iterate one by one instead.
#if defined(__GNUC__) && defined(__x86_64__)
#define SUNSIM_GEODESY_LANES 1
template <int W>
inline __attribute__((always_inline)) bool beta_lanes(const double* p_in, const double* z_in, double* sb_io,
                                                      double* cb_io, int max_iterations) {
  using L = LaneOps<W>;
  using V = typename L::V;
  using Mk = typename L::M;
  constexpr double a = wgs84::a;
  constexpr double b = wgs84::b;
  constexpr double c2 = a * a - b * b;
  V p, z, s, c;
  L::load(p_in, p);
  L::load(z_in, z);
  L::load(sb_io, s);
  L::load(cb_io, c);
  Mk going = ~Mk{};  // every lane
  for (int k = 0; k < max_iterations; ++k) {
    const V f = c2 * s * c - a * p * s + b * z * c;
    const V df = c2 * (c * c - s * s) - a * p * c - b * z * s;
    going = going & ~(df == 0.0);  // the centre of the Earth: no step
    if (!L::any(going)) break;
    const V step = f / df;
    V a_step;
    L::abs(step, a_step);
    if (L::any(going & ~(a_step <= detail::small_turn_max))) return false;  // libm's sine and cosine
    V s1 = s, c1 = c;
    detail::turn_by_small_angle(s1, c1, V(-step));
    s = going ? s1 : s;
    c = going ? c1 : c;
    going = going & ~(a_step < 1e-9);
    if (k == max_iterations - 1 && L::any(going)) return false;  // not converged: the loop below says so
  }
  L::store(s, sb_io);
  L::store(c, cb_io);
  return true;
}
__attribute__((target("avx2"))) bool beta_lanes4(const double* p, const double* z, double* sb, double* cb, int k) {
  return beta_lanes<4>(p, z, sb, cb, k);
}
__attribute__((target("avx512f"))) bool beta_lanes8(const double* p, const double* z, double* sb, double* cb, int k) {
  return beta_lanes<8>(p, z, sb, cb, k);
}
// Read once at start-up (a call before this initialiser runs iterates in scalars: the same bits).
const int beta_width = cpu_lanes();  // lanes/vectors.hpp
#else
#define SUNSIM_GEODESY_LANES 0
#endif
}  // namespace

void ecef_to_geodetic_points(const Vec3* r_e, std::size_t n, GeodeticPoint* out, bool latitude) {
  // The method above for the n points side by side (the Newton iteration one step at a time for the points still
  // iterating), the same operations for each: the answer of one does not depend on the others.
  constexpr double a = wgs84::a;
  constexpr double b = wgs84::b;
  constexpr double c2 = a * a - b * b;  // a^2 - b^2 = a^2 e^2
  constexpr std::size_t most = 64;
  if (n > most) {
    for (std::size_t i0 = 0; i0 < n; i0 += most)
      ecef_to_geodetic_points(r_e + i0, std::min(most, n - i0), out + i0, latitude);
    return;
  }
  double sb[most], cb[most];
  bool going[most];
  for (std::size_t i = 0; i < n; ++i) {
    // beta0 = atan2(a z, b p) as its sine and cosine (no angle): the point scaled radially onto the ellipse
    const double p = std::hypot(r_e[i].x(), r_e[i].y());
    out[i].p = p;
    const double u = a * r_e[i].z(), v = b * p;
    const double rho = std::sqrt(u * u + v * v);  // (finite squares for |r| below 1e147 m)
    sb[i] = rho > 0.0 ? u / rho : 0.0;
    cb[i] = rho > 0.0 ? v / rho : 1.0;
    going[i] = true;
  }
  // Newton on beta, its sine and cosine turned by each step (small_rotation.hpp); a step above 1/64 rad (only far
  // inside the Earth) takes libm's of the new angle.
  constexpr int max_iterations = 30;
#if SUNSIM_GEODESY_LANES
  // whole groups in lanes where the CPU has them (each group's points done there, or left to the loop below)
  if (beta_width > 0) {
    double pz[2][most];
    for (std::size_t i = 0; i < n; ++i) {
      pz[0][i] = out[i].p;
      pz[1][i] = r_e[i].z();
    }
    const std::size_t w = static_cast<std::size_t>(beta_width);
    for (std::size_t g = 0; g + w <= n; g += w)
      if (w == 8 ? beta_lanes8(pz[0] + g, pz[1] + g, sb + g, cb + g, max_iterations)
                 : beta_lanes4(pz[0] + g, pz[1] + g, sb + g, cb + g, max_iterations))
        for (std::size_t l = 0; l < w; ++l) going[g + l] = false;
  }
#endif
  for (int k = 0; k < max_iterations; ++k) {
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!going[i]) continue;
      const double p = out[i].p, z = r_e[i].z();
      const double s = sb[i], c = cb[i];
      const double f = c2 * s * c - a * p * s + b * z * c;
      const double df = c2 * (c * c - s * s) - a * p * c - b * z * s;
      if (df == 0.0) {  // only at the centre of the Earth, where f = 0 too
        going[i] = false;
        continue;
      }
      const double step = f / df;
      if (std::abs(step) <= detail::small_turn_max) {
        detail::turn_by_small_angle(sb[i], cb[i], -step);
      } else {
        const double beta = std::atan2(s, c) - step;
        sb[i] = std::sin(beta);
        cb[i] = std::cos(beta);
      }
      // Quadratic convergence: after a step of size s the error is O(s^2), so s < 1e-9 rad leaves ~1e-18 rad.
      if (std::abs(step) < 1e-9) {
        going[i] = false;
        continue;
      }
      if (k == max_iterations - 1) {
        throw NumericalError("ecef_to_geodetic: Newton iteration did not converge for r_e = [" +
                             std::to_string(r_e[i].x()) + ", " + std::to_string(r_e[i].y()) + ", " +
                             std::to_string(r_e[i].z()) + "] m");
      }
      any = true;
    }
    if (!any) break;
  }
  for (std::size_t i = 0; i < n; ++i) {
    // tan(lat) = (a / b) tan(beta): the latitude's sine and cosine from (a sin beta, b cos beta), normalised
    GeodeticPoint& g = out[i];
    const double u = a * sb[i], v = b * cb[i];
    const double rho = std::sqrt(u * u + v * v);
    g.sin_lat = u / rho;
    g.cos_lat = v / rho;
    g.lat = latitude ? std::atan2(u, v) : std::numeric_limits<double>::quiet_NaN();
    g.h = (g.p - a * cb[i]) * g.cos_lat + (r_e[i].z() - b * sb[i]) * g.sin_lat;
  }
}

}  // namespace adcs
