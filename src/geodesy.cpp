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
//   Newton from beta0 = atan2(a z, b p) (the point scaled radially onto the ellipse). Near the root
//   -f' ~ b (b + h) - (a^2 - b^2), which stays above 3.9e13 m^2 for every height above -100 km (it would vanish
//   only within (a^2 - b^2)/b ~ 43 km of the centre, inside the evolute), so the iteration converges
//   quadratically: at most 3 steps over the tests' sweep of 200 000 points.
//   At the poles (p = 0) beta0 = +-pi/2 is already the root. Then
//       tan(lat) = (a / b) tan(beta),  h = (p - a cos(beta)) cos(lat) + (z - b sin(beta)) sin(lat),
//   the height being the projection of the point minus its foot point on the normal: no cancellation near the
//   surface and no division by cos(lat) at the poles.
//   Measured (tests/test_geodesy.cpp): round trips from -100 km to 100 000 km, poles included, agree to
//   1.5e-8 m (the ulp of 1e8 m) and 2.2e-16 rad, far inside the 1e-6 m / 1e-11 rad the header promises.
#include "adcs/geodesy.hpp"

#include <algorithm>
#include <cmath>

#include "adcs/error.hpp"
#include "adcs/units.hpp"

namespace adcs {

Vec3 geodetic_to_ecef(const Geodetic& g) {
  // [1, Eq. 4-14]: N = a / sqrt(1 - e^2 sin^2 lat) is the prime-vertical radius of curvature.
  const double sl = std::sin(g.lat), cl = std::cos(g.lat);
  const double N = wgs84::a / std::sqrt(1.0 - wgs84::e2 * sl * sl);
  return Vec3((N + g.h) * cl * std::cos(g.lon), (N + g.h) * cl * std::sin(g.lon), (N * (1.0 - wgs84::e2) + g.h) * sl);
}

namespace {
// Latitude and height (and the latitude's sine and cosine) from p = hypot(x, y) and z: the method above.
GeodeticPoint meridian_solution(double p, double z, const Vec3& r_e) {
  constexpr double a = wgs84::a;
  constexpr double b = wgs84::b;
  constexpr double c2 = a * a - b * b;  // a^2 - b^2 = a^2 e^2
  double beta = std::atan2(a * z, b * p);
  constexpr int max_iterations = 30;
  for (int k = 0; k < max_iterations; ++k) {
    const double sb = std::sin(beta), cb = std::cos(beta);
    const double f = c2 * sb * cb - a * p * sb + b * z * cb;
    const double df = c2 * (cb * cb - sb * sb) - a * p * cb - b * z * sb;
    if (df == 0.0) break;  // only at the centre of the Earth, where f = 0 too
    const double step = f / df;
    beta -= step;
    // Quadratic convergence: after a step of size s the error is O(s^2), so s < 1e-9 rad leaves ~1e-18 rad.
    if (std::abs(step) < 1e-9) break;
    if (k == max_iterations - 1) {
      throw NumericalError("ecef_to_geodetic: Newton iteration did not converge for r_e = [" +
                           std::to_string(r_e.x()) + ", " + std::to_string(r_e.y()) + ", " +
                           std::to_string(r_e.z()) + "] m");
    }
  }
  const double sb = std::sin(beta), cb = std::cos(beta);
  GeodeticPoint g;
  g.lat = std::atan2(a * sb, b * cb);
  g.sin_lat = std::sin(g.lat);
  g.cos_lat = std::cos(g.lat);
  g.h = (p - a * cb) * g.cos_lat + (z - b * sb) * g.sin_lat;
  g.p = p;
  return g;
}
}  // namespace

Geodetic ecef_to_geodetic(const Vec3& r_e) {
  const double p = std::hypot(r_e.x(), r_e.y());
  Geodetic g;
  g.lon = (p == 0.0) ? 0.0 : std::atan2(r_e.y(), r_e.x());  // on the axis: longitude 0 by convention
  if (g.lon <= -units::pi) g.lon += units::two_pi;           // (-pi, pi]
  const GeodeticPoint m = meridian_solution(p, r_e.z(), r_e);
  g.lat = m.lat;
  g.h = m.h;
  return g;
}

GeodeticPoint ecef_to_geodetic_point(const Vec3& r_e) {
  return meridian_solution(std::hypot(r_e.x(), r_e.y()), r_e.z(), r_e);
}

void ecef_to_geodetic_points(const Vec3* r_e, std::size_t n, GeodeticPoint* out) {
  // meridian_solution's statements, each for the n points side by side (the Newton iteration one step at a time
  // for the points still iterating), with the same operations per point.
  constexpr double a = wgs84::a;
  constexpr double b = wgs84::b;
  constexpr double c2 = a * a - b * b;
  constexpr std::size_t most = 64;
  if (n > most) {
    for (std::size_t i0 = 0; i0 < n; i0 += most) ecef_to_geodetic_points(r_e + i0, std::min(most, n - i0), out + i0);
    return;
  }
  double beta[most];
  bool going[most];
  for (std::size_t i = 0; i < n; ++i) out[i].p = std::hypot(r_e[i].x(), r_e[i].y());
  for (std::size_t i = 0; i < n; ++i) {
    beta[i] = std::atan2(a * r_e[i].z(), b * out[i].p);
    going[i] = true;
  }
  constexpr int max_iterations = 30;
  for (int k = 0; k < max_iterations; ++k) {
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!going[i]) continue;
      const double p = out[i].p, z = r_e[i].z();
      const double sb = std::sin(beta[i]), cb = std::cos(beta[i]);
      const double f = c2 * sb * cb - a * p * sb + b * z * cb;
      const double df = c2 * (cb * cb - sb * sb) - a * p * cb - b * z * sb;
      if (df == 0.0) {
        going[i] = false;
        continue;
      }
      const double step = f / df;
      beta[i] -= step;
      if (std::abs(step) < 1e-9) {
        going[i] = false;
        continue;
      }
      if (k == max_iterations - 1) out[i] = ecef_to_geodetic_point(r_e[i]);  // throws its error
      any = true;
    }
    if (!any) break;
  }
  double sbs[most], cbs[most];
  for (std::size_t i = 0; i < n; ++i) {
    sbs[i] = std::sin(beta[i]);
    cbs[i] = std::cos(beta[i]);
  }
  for (std::size_t i = 0; i < n; ++i) out[i].lat = std::atan2(a * sbs[i], b * cbs[i]);
  for (std::size_t i = 0; i < n; ++i) {
    GeodeticPoint& g = out[i];
    g.sin_lat = std::sin(g.lat);
    g.cos_lat = std::cos(g.lat);
    g.h = (g.p - a * cbs[i]) * g.cos_lat + (r_e[i].z() - b * sbs[i]) * g.sin_lat;
  }
}

}  // namespace adcs
