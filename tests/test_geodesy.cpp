// test_geodesy.cpp — WGS84 ECEF <-> geodetic.  Tag: [geodesy]
//
// Summary:
//   1. Vallado Ex. 3-3: r_ECEF = [6524.834, 6862.875, 6448.296] km -> phi_gd = 34.352496 deg,
//      lambda = 46.4464 deg, h_ellp = 5085.22 km.
//   2. Closed-form points: the equator at lon 0 and 90 deg, both poles at several heights.
//   3. geodetic -> ECEF -> geodetic round trips over heights -100 km .. 100 000 km, latitudes including +-90 deg
//      exactly and 1e-9 deg from the poles, longitudes in all four quadrants and +-180 deg: latitude and height
//      recovered to < 1e-11 rad and < 1e-6 m (the header's bounds), longitude to < 1e-11 rad off the poles.
//   4. ECEF -> geodetic -> ECEF round trips for 20 000 directions and radii from 6279 km (99 km below the equator) to 106 378 km:
//      the point is recovered to < 1e-6 m.
//   5. ecef_to_geodetic_point (the environment's form) gives ecef_to_geodetic's latitude and height bit for bit,
//      and std::hypot(x, y), its latitude's sine and cosine within 1 ulp of std::sin / std::cos of that latitude,
//      over the same 20 000 points and the poles.
//   6. ecef_to_geodetic against the method before its sines were carried through the Newton steps (libm's at
//      every iterate, in the test): 200 000 points, latitude within 2 ulp, height within 1e-15 relative.
// Sources:
//   [V] Vallado (2013), Ex. 3-3 (ECEF to geodetic latitude, longitude, height), with his Earth constants
//       R = 6378.1363 km, e = 0.081819221456 (not exactly WGS84's 6378.137 km, 0.0818191908426).
//   [W] NIMA TR8350.2, Table 3.1: a = 6378137 m, 1/f = 298.257223563 (b = a (1 - f) = 6356752.314245 m).
#include <catch2/catch.hpp>

#include <cmath>
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "adcs/error.hpp"
#include "adcs/geodesy.hpp"
#include "adcs/units.hpp"

using namespace adcs;

namespace {
using units::deg;
double angle_diff(double a, double b) { return std::remainder(a - b, units::two_pi); }
}  // namespace

TEST_CASE("Vallado Ex. 3-3: ECEF to geodetic", "[geodesy]") {
  const Geodetic g = ecef_to_geodetic(Vec3(6524.834e3, 6862.875e3, 6448.296e3));
  // Tolerances: latitude 1e-6 deg: the book's 34.352496 is 7.9e-7 deg above the converged latitude even with
  // its own constants (34.3524952 deg: its iteration stops early), and WGS84 instead of those constants moves it
  // 6e-8 deg more (measured: 8.5e-7 deg); longitude 5e-5 deg (4 printed decimals); height 10 m = the 2 printed
  // decimals of km (+-5 m) plus the 0.7 m by which the book's R = 6378.1363 km is below WGS84's a (measured 1.3 m).
  CHECK(std::abs(g.lat / deg - 34.352496) <= 1e-6);
  CHECK(std::abs(g.lon / deg - 46.4464) <= 5e-5);
  CHECK(std::abs(g.h - 5085.22e3) <= 10.0);
}

TEST_CASE("geodetic: closed-form points on the axes", "[geodesy]") {
  // Tolerances: 1e-9 m on positions of ~6.4e6 m (a few ulps of 9.3e-10 m); 1e-15 rad on angles.
  CHECK((geodetic_to_ecef(Geodetic{0, 0, 0}) - Vec3(wgs84::a, 0, 0)).norm() <= 1e-9);
  CHECK((geodetic_to_ecef(Geodetic{0, 90 * deg, 1000}) - Vec3(0, wgs84::a + 1000, 0)).norm() <= 1e-9);
  CHECK((geodetic_to_ecef(Geodetic{90 * deg, 0, 0}) - Vec3(0, 0, wgs84::b)).norm() <= 1e-9);
  CHECK(std::abs(wgs84::b - 6356752.314245) <= 1e-6);  // [W], b printed to the micrometre
  for (const double h : {-100e3, 0.0, 700e3, 1e8}) {
    const Geodetic n = ecef_to_geodetic(Vec3(0, 0, wgs84::b + h));
    CHECK(n.lat == 90 * deg);
    CHECK(n.lon == 0.0);
    CHECK(std::abs(n.h - h) <= 1e-8);  // 1e-8 m: ulp of 1e8 m is 1.5e-8 m; subtraction of b is exact here
    const Geodetic s = ecef_to_geodetic(Vec3(0, 0, -wgs84::b - h));
    CHECK(s.lat == -90 * deg);
    CHECK(std::abs(s.h - h) <= 1e-8);
    const Geodetic e = ecef_to_geodetic(Vec3(wgs84::a + h, 0, 0));
    CHECK(e.lat == 0.0);
    CHECK(std::abs(e.h - h) <= 1e-8);
  }
  CHECK(std::abs(ecef_to_geodetic(Vec3(-wgs84::a, 0, 0)).lon - units::pi) == 0.0);  // (-pi, pi]: +pi
  CHECK(ecef_to_geodetic(Vec3(-wgs84::a, -0.0, 0)).lon == units::pi);
}

TEST_CASE("geodetic -> ECEF -> geodetic round trips, -100 km to 100 000 km, poles included", "[geodesy]") {
  // Tolerances: the header's convergence bounds, 1e-6 m in height and 1e-11 rad in latitude (and longitude off
  // the poles, where it is undefined); position re-computed to 1e-6 m everywhere.
  double max_lat = 0, max_lon = 0, max_h = 0, max_r = 0;
  int n = 0;
  const double heights[] = {-100e3, -10e3, -1.0, 0.0, 1e-3, 400e3, 700e3, 2e6, 20200e3, 35786e3, 1e8};
  const double lats[] = {-90, -90 + 1e-9, -89.9, -60, -45, -1e-9, 0, 1e-9, 30, 34.352496, 60, 89.9, 90 - 1e-9, 90};
  const double lons[] = {-180, -179.999, -135, -90, -45, -1e-9, 0, 1e-9, 45, 90, 135, 179.999, 180};
  for (const double h : heights) {
    for (const double lat_deg : lats) {
      for (const double lon_deg : lons) {
        const Geodetic in{lat_deg * deg, lon_deg * deg, h};
        const Vec3 r = geodetic_to_ecef(in);
        const Geodetic out = ecef_to_geodetic(r);
        REQUIRE(std::isfinite(out.lat));
        REQUIRE(std::isfinite(out.lon));
        REQUIRE(std::isfinite(out.h));
        REQUIRE(out.lon > -units::pi);
        REQUIRE(out.lon <= units::pi);
        max_lat = std::max(max_lat, std::abs(out.lat - in.lat));
        max_h = std::max(max_h, std::abs(out.h - in.h));
        if (std::abs(lat_deg) != 90) max_lon = std::max(max_lon, std::abs(angle_diff(out.lon, in.lon)));
        max_r = std::max(max_r, (geodetic_to_ecef(out) - r).norm());
        ++n;
      }
    }
  }
  CHECK(n == 11 * 14 * 13);
  CHECK(max_lat <= 1e-11);
  CHECK(max_lon <= 1e-11);
  CHECK(max_h <= 1e-6);
  CHECK(max_r <= 1e-6);
}

TEST_CASE("ECEF -> geodetic -> ECEF round trips over directions and radii", "[geodesy]") {
  // Tolerance 1e-6 m (the header's bound).
  double max_r = 0;
  for (int k = 0; k < 20000; ++k) {
    // Fibonacci-sphere directions, radii spread geometrically from 6279 km to 106 378 km.
    const double z = 1.0 - 2.0 * (k + 0.5) / 20000.0;
    const double phi = k * 2.39996322972865332;
    const double s = std::sqrt(1.0 - z * z);
    const double radius = 6279e3 * std::pow(106378e3 / 6279e3, (k % 97) / 96.0);
    const Vec3 r = radius * Vec3(s * std::cos(phi), s * std::sin(phi), z);
    const Geodetic g = ecef_to_geodetic(r);
    REQUIRE(g.h >= -100.1e3);
    max_r = std::max(max_r, (geodetic_to_ecef(g) - r).norm());
  }
  CHECK(max_r <= 1e-6);
}

TEST_CASE("ecef_to_geodetic_point gives the bits of ecef_to_geodetic and the sines of its latitude", "[geodesy]") {
  // lat, h and p bit for bit (both are ecef_to_geodetic_points now: this holds the two wrappers to it; the next
  // test holds the method to the one before); sin_lat and cos_lat (a sin beta, b cos beta normalised, no
  // trigonometry) within 2.3e-16 absolute of libm's of lat, 1 ulp of a value in [0.5, 1) (measured when written:
  // 2.2e-16).
  long differ = 0, n = 0;
  double worst = 0;
  const auto check = [&](const Vec3& r) {
    const Geodetic g = ecef_to_geodetic(r);
    const GeodeticPoint p = ecef_to_geodetic_point(r);
    ++n;
    if (!(p.lat == g.lat && p.h == g.h && p.p == std::hypot(r.x(), r.y()))) ++differ;
    worst = std::max({worst, std::abs(p.sin_lat - std::sin(g.lat)), std::abs(p.cos_lat - std::cos(g.lat))});
  };
  for (int i = 0; i < 20000; ++i) {
    const double u = (i + 0.5) / 20000.0, lat = std::asin(2 * u - 1), lon = 2.399963229728653 * i;  // Fibonacci
    const double radius = 6279e3 + 1e8 * std::fmod(0.618033988749895 * i, 1.0);
    check(radius * Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)));
  }
  for (double z : {6356752.314245, -6356752.314245, 7e6, -7e6}) check(Vec3(0, 0, z));
  INFO(differ << " of " << n << " points differ; sines and cosines off by up to " << worst);
  CHECK(differ == 0);
  CHECK(worst <= 2.3e-16);
  CHECK(worst > 0.0);  // (they are not libm's: were they, this test would not be measuring the normalisation)
}

namespace {
// n Fibonacci-sphere directions at radii from 99 km below the equator to 1e8 m (cubed fractions: most near the
// Earth), then both poles on the ellipsoid, the axis at 7e6 m either side, and the centre.
std::vector<Vec3> spread_points(int n) {
  std::vector<Vec3> r;
  for (int i = 0; i < n; ++i) {
    const double u = (i + 0.5) / n, lat = std::asin(2 * u - 1), lon = 2.399963229728653 * i;  // Fibonacci
    const double radius = 6279e3 + 1e8 * std::pow(std::fmod(0.618033988749895 * i, 1.0), 3);
    r.push_back(radius * Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)));
  }
  for (double z : {6356752.314245, -6356752.314245, 7e6, -7e6, 0.0}) r.push_back(Vec3(0, 0, z));
  return r;
}

// The version before 2026-12 (a612fba's geodesy.cpp): the same Newton iteration on beta with libm's sine and
// cosine of every iterate, beta0 = atan2(a z, b p), lat = atan2(a sin beta, b cos beta).
Geodetic previous_method(const Vec3& r) {
  constexpr double a = wgs84::a, b = wgs84::b, c2 = a * a - b * b;
  const double p = std::hypot(r.x(), r.y()), z = r.z();
  double beta = std::atan2(a * z, b * p);
  for (int k = 0; k < 30; ++k) {
    const double sb = std::sin(beta), cb = std::cos(beta);
    const double f = c2 * sb * cb - a * p * sb + b * z * cb;
    const double df = c2 * (cb * cb - sb * sb) - a * p * cb - b * z * sb;
    if (df == 0.0) break;
    const double step = f / df;
    beta -= step;
    if (std::abs(step) < 1e-9) break;
  }
  const double sb = std::sin(beta), cb = std::cos(beta);
  Geodetic g;
  g.lat = std::atan2(a * sb, b * cb);
  g.h = (p - a * cb) * std::cos(g.lat) + (z - b * sb) * std::sin(g.lat);
  return g;
}
}  // namespace

TEST_CASE("ecef_to_geodetic agrees with the iteration that took libm's sines at every step", "[geodesy]") {
  // The sines carried through the steps (small_rotation.hpp) instead of libm's at each: the issue of the
  // performance work allows 1e-12 relative. Bounds: latitude 8.9e-16 rad (2 ulp of pi/2 .. 1; measured 4.4e-16),
  // height 1e-15 of max(|h|, a) (measured 4.7e-16: 4.5e-8 m at 9.6e7 m), over 200 000 points from 99 km below
  // the surface to 1e8 m, the poles, the axis and the centre.
  double wlat = 0, wh = 0;
  const std::vector<Vec3> r = spread_points(200000);
  for (const Vec3& x : r) {
    const Geodetic g = ecef_to_geodetic(x), o = previous_method(x);
    wlat = std::max(wlat, std::abs(g.lat - o.lat));
    wh = std::max(wh, std::abs(g.h - o.h) / std::max(std::abs(o.h), wgs84::a));
  }
  INFO("latitude " << wlat << " rad, height " << wh << " relative");
  CHECK(wlat <= 8.9e-16);
  CHECK(wh <= 1e-15);
}

TEST_CASE("ecef_to_geodetic_points gives the bits of ecef_to_geodetic_point", "[geodesy]") {
  // The batched form (the environment's blocks) against the single point, in batches of 1 to 200 points (above
  // 64 it splits), over directions and radii from below the surface to 1e8 m, the poles, the axis and the centre.
  const std::vector<Vec3> r = spread_points(6000);
  long differ = 0, n = 0;
  for (const std::size_t batch : {std::size_t{1}, std::size_t{7}, std::size_t{64}, std::size_t{200}}) {
    std::vector<GeodeticPoint> out(r.size());
    for (std::size_t i0 = 0; i0 < r.size(); i0 += batch)
      ecef_to_geodetic_points(r.data() + i0, std::min(batch, r.size() - i0), out.data() + i0);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const GeodeticPoint g = ecef_to_geodetic_point(r[i]);
      const GeodeticPoint& b = out[i];
      ++n;
      if (std::memcmp(&g.lat, &b.lat, sizeof(double)) || std::memcmp(&g.h, &b.h, sizeof(double)) ||
          std::memcmp(&g.sin_lat, &b.sin_lat, sizeof(double)) || std::memcmp(&g.cos_lat, &b.cos_lat, sizeof(double)) ||
          std::memcmp(&g.p, &b.p, sizeof(double)))
        ++differ;
    }
  }
  INFO(differ << " of " << n << " points differ");
  CHECK(differ == 0);
  // a point where the iteration does not converge (NaN): the single point's error, among good points
  std::vector<Vec3> some(r.begin(), r.begin() + 10);
  some[6] = Vec3(std::nan(""), 1e6, 1e6);
  std::vector<GeodeticPoint> out(some.size());
  std::string batched, single;
  try {
    ecef_to_geodetic_points(some.data(), some.size(), out.data());
  } catch (const NumericalError& e) {
    batched = e.what();
  }
  try {
    ecef_to_geodetic_point(some[6]);
  } catch (const NumericalError& e) {
    single = e.what();
  }
  CHECK(!batched.empty());
  CHECK(batched == single);
}
