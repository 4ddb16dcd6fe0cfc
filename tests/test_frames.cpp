// test_frames.cpp — TEME -> PEF by GMST and the local NED frame.  Tag: [frames]
//
// Summary:
//   1. dcm_pef_from_teme is the appendix matrix [[c, s, 0], [-s, c, 0], [0, 0, 1]] and is proper orthonormal.
//   2. Vallado Ex. 3-15, TEME -> PEF part only: r_PEF = ROT3(GMST) r_TEME with the book's GMST, and with our
//      jd_to_gmst of the book's UT1. PEF has no polar motion by definition (the book applies x_p, y_p only in
//      PEF -> ITRF), so what is compared is exactly the GMST rotation; the z component is unchanged.
//   3. dcm_ned_from_ecef against its closed form at a few points (equator, both poles, all quadrants), rows
//      orthonormal and right-handed (N x E = D), and against geometry: down is minus the derivative of the WGS84
//      position with respect to height, north and east are along its derivatives with respect to latitude and
//      longitude (by central differences of geodetic_to_ecef).
// Sources:
//   [V] Vallado (2013), Ex. 3-15 (IAU-76/FK5 reduction), 2004-04-06 07:51:28.386009 UTC, dUT1 = -0.4399619 s:
//       theta_GMST = 312.8098943 deg, r_TEME = [5094.18016210, 6127.64465950, 6380.34453270] km,
//       r_PEF = [-1033.47503130, 7901.30558560, 6380.34453270] km (as quoted, with its Table 3-6, by the
//       SatelliteToolbox.jl test suite).
//   [A] The assignment's appendix (eci_to_ecef).
#include <catch2/catch.hpp>

#include <cmath>

#include "adcs/frames.hpp"
#include "adcs/geodesy.hpp"
#include "adcs/time.hpp"
#include "adcs/units.hpp"

using namespace adcs;

namespace {
using units::deg;
double max_abs(const Mat3& A) { return A.cwiseAbs().maxCoeff(); }
}  // namespace

TEST_CASE("D_e_i is the appendix matrix of GMST", "[frames]") {
  // Tolerance 0: the same two numbers placed in the same entries.
  for (const double g : {0.0, 0.3, 1.0100482027832258, 3.0, 6.2}) {
    const Mat3 D = dcm_pef_from_teme(g);
    Mat3 expected;
    expected << std::cos(g), std::sin(g), 0, -std::sin(g), std::cos(g), 0, 0, 0, 1;  // [A]
    CHECK(max_abs(D - expected) == 0.0);
    CHECK(max_abs(D * D.transpose() - Mat3::Identity()) <= 1e-15);  // orthonormal to rounding
    CHECK(std::abs(D.determinant() - 1.0) <= 1e-15);
  }
}

TEST_CASE("Vallado Ex. 3-15: TEME -> PEF by the GMST rotation", "[frames]") {
  const Vec3 r_teme_km(5094.18016210, 6127.64465950, 6380.34453270);  // [V]
  const Vec3 r_pef_km(-1033.47503130, 7901.30558560, 6380.34453270);  // [V]
  SECTION("with the book's GMST") {
    // Tolerance 1.5e-5 km = 15 mm per component: the GMST is printed to 1e-7 deg (+-5e-8 deg = 8.7e-10 rad)
    // times |r_xy| = 7.97e3 km gives 7e-6 km, plus the 5e-9 km print rounding of r: 15 mm covers twice that.
    const Vec3 r = dcm_pef_from_teme(312.8098943 * deg) * r_teme_km;
    CHECK((r - r_pef_km).cwiseAbs().maxCoeff() <= 1.5e-5);
    CHECK(r.z() == r_teme_km.z());
  }
  SECTION("with jd_to_gmst of the book's UT1") {
    // Tolerances: GMST to the book's 312.8098943 deg within 1.5e-7 deg: the appendix polynomial at the book's
    // UT1 gives 312.80989420070 deg (mpmath, 40 digits), 1.0e-7 deg from the printed value (more than its
    // 5e-8 rounding, presumably from rounded intermediate values in the book); r_PEF within the same 15 mm as above.
    UtcCalendar utc;
    utc.year = 2004;
    utc.month = 4;
    utc.day = 6;
    utc.hour = 7;
    utc.minute = 51;
    utc.second = 28.386009;
    const JulianDate jd_ut1 = jd_add_seconds(utc_to_jd(utc), -0.4399619);
    const double gmst = jd_to_gmst(jd_ut1);
    CHECK(std::abs(gmst / deg - 312.8098943) <= 1.5e-7);
    CHECK(std::abs(gmst / deg - 312.80989420070083) <= 1e-9);  // the polynomial itself (mpmath), 1e-9 deg
    const Vec3 r = dcm_pef_from_teme(gmst) * r_teme_km;
    CHECK((r - r_pef_km).cwiseAbs().maxCoeff() <= 1.5e-5);
  }
}

TEST_CASE("D_n_e: closed form at a few points", "[frames]") {
  // Tolerance 1e-15 per entry: products of two sines/cosines.
  SECTION("lat 0, lon 0: N = +Z, E = +Y, D = -X") {
    Mat3 expected;
    expected << 0, 0, 1, 0, 1, 0, -1, 0, 0;
    CHECK(max_abs(dcm_ned_from_ecef(0, 0) - expected) <= 1e-15);
  }
  SECTION("north pole, lon 0: N = -X, E = +Y, D = -Z") {
    Mat3 expected;
    expected << -1, 0, 0, 0, 1, 0, 0, 0, -1;
    CHECK(max_abs(dcm_ned_from_ecef(90 * deg, 0) - expected) <= 1e-15);
  }
  SECTION("south pole, lon 90: N = +Y, E = -X, D = +Z") {
    Mat3 expected;
    expected << 0, 1, 0, -1, 0, 0, 0, 0, 1;
    CHECK(max_abs(dcm_ned_from_ecef(-90 * deg, 90 * deg) - expected) <= 1e-15);
  }
  SECTION("lat 0, lon 90: N = +Z, E = -X, D = -Y") {
    Mat3 expected;
    expected << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    CHECK(max_abs(dcm_ned_from_ecef(0, 90 * deg) - expected) <= 1e-15);
  }
  SECTION("lat -45, lon 135: rows from the formulas") {
    const double s = std::sqrt(0.5);
    // north = [-sin(lat) cos(lon), -sin(lat) sin(lon), cos(lat)], east = [-sin(lon), cos(lon), 0],
    // down = [-cos(lat) cos(lon), -cos(lat) sin(lon), -sin(lat)].
    Mat3 expected;
    expected << s * (-s), s * s, s,  //
        -s, -s, 0,                   //
        -s * (-s), -s * s, s;
    CHECK(max_abs(dcm_ned_from_ecef(-45 * deg, 135 * deg) - expected) <= 1e-15);
  }
}

TEST_CASE("D_n_e: orthonormal, right-handed and aligned with the WGS84 geometry", "[frames]") {
  // Tolerances: orthonormality 1e-15; the finite-difference directions agree to 1e-9 (central differences:
  // the position is linear in height, so +-1 km steps only carry rounding, ulp(7e6 m) / 2 km = 5e-13; +-1e-5 rad
  // in latitude and longitude give a truncation of the direction ~ 1e-10 and a rounding ~ 1e-9 m / 140 m).
  double worst_orth = 0.0, worst_dir = 0.0;
  for (const double lat_deg : {-89.0, -60.0, -20.0, 0.0, 34.35, 70.0, 89.0}) {
    for (const double lon_deg : {-170.0, -95.0, -10.0, 0.0, 46.4, 120.0, 179.0}) {
      const double lat = lat_deg * deg, lon = lon_deg * deg;
      const Mat3 D = dcm_ned_from_ecef(lat, lon);
      worst_orth = std::max(worst_orth, max_abs(D * D.transpose() - Mat3::Identity()));
      const Vec3 n = D.row(0).transpose(), e = D.row(1).transpose(), d = D.row(2).transpose();
      worst_orth = std::max(worst_orth, (n.cross(e) - d).cwiseAbs().maxCoeff());
      const double h = 700e3;
      const auto r = [&](double la, double lo, double hh) { return geodetic_to_ecef(Geodetic{la, lo, hh}); };
      const Vec3 up = (r(lat, lon, h + 1000.0) - r(lat, lon, h - 1000.0)) / 2000.0;
      const Vec3 dn = (r(lat + 1e-5, lon, h) - r(lat - 1e-5, lon, h)).normalized();
      const Vec3 de = (r(lat, lon + 1e-5, h) - r(lat, lon - 1e-5, h)).normalized();
      worst_dir = std::max({worst_dir, (up + d).norm(), (dn - n).norm(), (de - e).norm()});
    }
  }
  CHECK(worst_orth <= 1e-15);
  CHECK(worst_dir <= 1e-9);
}
