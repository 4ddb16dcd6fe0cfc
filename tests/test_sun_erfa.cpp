// test_sun_erfa.cpp — the geometric Sun in TEME from ERFA (sun_erfa.hpp), against published values and against
// the Astronomical Almanac formula (sun.hpp). Tag: [sun_erfa] (and [cli] for `sunsim sun --model erfa`).
//
// Summary:
//   1. SOFA/ERFA's own test of iauEpv00 at TDB 2400000.5 + 53411.52501161 [E]: the distance |pvh| and the
//      direction -pvh (turned back to the GCRS with D_teme_gcrs) from sun_vector_erfa at the same instant.
//   2. UTC -> TT: TT - UTC = 32.184 s + the leap-second count of the date [L] (32, 33, 37 s).
//   3. Vallado Ex. 5-1 [V5]: 2006-04-02 00:00 UTC, r = [0.9771945, 0.1924424, 0.0834308] AU (Almanac formula,
//      mean equator of date): within 0.01 deg, distance within 1e-4 AU.
//   4. Almanac vs ERFA, 2000-01-01 .. 2030-12-31 every 0.37 day (30 603 instants): angle < 0.015 deg, distance
//      difference < 1e-4 AU. Measured (Release build, ERFA 2.0.0): max angle 0.012236 deg (2025-09-29), max
//      distance difference 8.73e-5 AU.
//   5. Vallado Ex. 3-15 [V3]: r_teme -> r_gcrf at JD_TT 2453101.828154745 within 0.5 m; D_teme_gcrs is a
//      rotation; TEME vs the mean equator and equinox of date [P] over 2000..2030: no turn about Z (< 0.5"),
//      only the nutation's tilt of the equator (< 13") — the equation of the equinoxes has the right sign.
//   6. `sunsim sun --model erfa` prints sun_vector_erfa's numbers; --model almanac is the default; a bad model
//      exits 2 (usage).
// Sources:
//   [E] ERFA's test program t_erfa_c.c, t_epv00 (liberfa/erfa, src/t_erfa_c.c; SOFA's t_sofa_c.c): pvh =
//       [-0.7757238809297706813, 0.5598052241363340596, 0.2426998466481686993] AU (tolerance 1e-14 there).
//   [L] IERS Bulletin C (leap seconds): TAI - UTC = 32 s from 1999-01-01, 33 s from 2006-01-01, 37 s from
//       2017-01-01.
//   [V5] Vallado (2013), Ex. 5-1 (p. 280).
//   [V3] Vallado (2013), Ex. 3-15, as quoted in SatelliteToolbox.jl's
//       test/transformations/teme/teme.jl: r_teme = [5094.18016210, 6127.64465950, 6380.34453270] km at
//       JD_TT 2453101.828154745 (2004-04-06 07:51:28.386009 UTC); with the IERS corrections dDeps = -0.003875",
//       dDpsi = -0.052195": r_gcrf = [5102.50895790, 6123.01140070, 6378.13692820] km; without them:
//       r_j2000 = [5102.50960000, 6123.01152000, 6378.13630000] km.
//   [P] Lieske et al. (1977), A&A 58, 1-16: the IAU 1976 precession angles zeta, theta, z (also Vallado 2013,
//       Sec. 3.7.1, the IAU-76/FK5 reduction).
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "adcs/error.hpp"
#include "adcs/sun.hpp"
#include "adcs/sun_erfa.hpp"
#include "adcs/time.hpp"
#include "adcs/units.hpp"
#include "sun_util.hpp"

using namespace adcs;

namespace {
using units::deg;

using testutil::angle_between;
using testutil::jd_of;

// Passive rotations (x_to = R x_from) about Z and Y.
Mat3 R3(double a) {
  Mat3 m;
  m << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}
Mat3 R2(double a) {
  Mat3 m;
  m << std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a);
  return m;
}
// IAU 1976 precession, J2000 -> mean of date [P]: D = R3(-z) R2(theta) R3(-zeta).
Mat3 dcm_mod_from_j2000_iau76(const JulianDate& jd_tt) {
  const double T = ((jd_tt.day - 2451545.0) + jd_tt.frac) / 36525.0;
  const double as = deg / 3600.0;
  const double zeta = (2306.2181 * T + 0.30188 * T * T + 0.017998 * T * T * T) * as;
  const double theta = (2004.3109 * T - 0.42665 * T * T - 0.041833 * T * T * T) * as;
  const double z = (2306.2181 * T + 1.09468 * T * T + 0.018203 * T * T * T) * as;
  return R3(-z) * R2(theta) * R3(-zeta);
}

double tt_minus_utc(const JulianDate& jd_utc) {
  const JulianDate tt = utc_to_tt(jd_utc);
  return ((tt.day - jd_utc.day) + (tt.frac - jd_utc.frac)) * units::seconds_per_day;
}
}  // namespace

TEST_CASE("ERFA's own iauEpv00 test values through sun_vector_erfa", "[sun_erfa]") {
  // The instant of [E] is TDB = TT (header: TDB ~ TT); in February 2005 TT - UTC = 64.184 s [L].
  const JulianDate jd_tt{2453411.5, 0.52501161};  // MJD 53411.52501161
  const JulianDate jd_utc = jd_add_seconds(jd_tt, -64.184);
  const Vec3 pvh(-0.7757238809297706813, 0.5598052241363340596, 0.2426998466481686993);  // [E]
  const SunVector s = sun_vector_erfa(jd_utc);
  // Tolerance 1e-13 AU / 1e-13 rad: [E]'s 1e-14 plus the UTC round trip (1e-11 s of Earth motion, 2e-18 AU)
  // and the rotation's rounding (a few 1e-16).
  CHECK(std::abs(s.dist_au - pvh.norm()) <= 1e-13);
  const Vec3 s_gcrs = dcm_teme_from_gcrs(utc_to_tt(jd_utc)).transpose() * s.s_i;
  CHECK(angle_between(s_gcrs, -pvh) <= 1e-13);
  CHECK(std::abs(tt_minus_utc(jd_utc) - 64.184) <= 1e-6);
}

TEST_CASE("UTC -> TT follows the leap-second table", "[sun_erfa]") {
  // Tolerance 1e-6 s: the two-part subtraction of a ~1e-4 day offset (frac resolution 1e-11 s, margin).
  // The leap second at the end of 2005: the count steps at 0h of the next day (sunsim's 86400-s UTC days).
  CHECK(std::abs(tt_minus_utc(jd_of(2005, 12, 31, 23, 59, 59)) - 64.184) <= 1e-6);  // [L]
  CHECK(std::abs(tt_minus_utc(jd_of(2006, 1, 1)) - 65.184) <= 1e-6);
  CHECK(std::abs(tt_minus_utc(jd_of(2006, 4, 2)) - 65.184) <= 1e-6);
  CHECK(std::abs(tt_minus_utc(jd_of(2022, 6, 4, 11)) - 69.184) <= 1e-6);
  // Beyond the table's horizon the last count is kept (header), no error.
  CHECK(std::abs(tt_minus_utc(jd_of(2030, 12, 31)) - 69.184) <= 1e-6);
  const JulianDate late = utc_to_tt(jd_of(2022, 6, 4, 23, 59, 30));  // frac renormalised into [0, 1)
  CHECK(late.frac >= 0.0);
  CHECK(late.frac < 1.0);
  CHECK(late.day == 2459735.5);
  CHECK_THROWS_AS(sun_vector_erfa(JulianDate{std::nan(""), 0.0}), ConfigError);
  CHECK_THROWS_AS(dcm_teme_from_gcrs(JulianDate{2451544.5, INFINITY}), ConfigError);
}

TEST_CASE("Vallado Ex. 5-1 within the Almanac formula's accuracy", "[sun_erfa]") {
  // [V5] is the Almanac formula (mean equator of date, apparent longitude: its mean longitude includes the
  // -20.5" of aberration): it differs from the geometric TEME Sun by the formula's error (0.01 deg), the
  // aberration (0.0057 deg) and the nutation of the equator (TEME vs mean of date, < 0.003 deg), which do not
  // all add up at one instant; measured 0.0054 deg. The distance: the formula's series is good to ~1e-5 AU,
  // the book prints 7 decimals; measured 1.6e-5 AU.
  const SunVector s = sun_vector_erfa(jd_of(2006, 4, 2));
  const Vec3 r_book(0.9771945, 0.1924424, 0.0834308);
  CHECK(angle_between(s.s_i, r_book) <= 0.01 * deg);
  CHECK(std::abs(s.dist_au - r_book.norm()) <= 1e-4);
  CHECK(std::abs(s.s_i.norm() - 1.0) <= 4.4e-16);
}

TEST_CASE("Almanac vs ERFA over 2000..2030", "[sun_erfa]") {
  // Tolerance 0.015 deg: the Almanac's stated 0.01 deg, plus the aberration it includes (0.0057 deg, along the
  // ecliptic) and the nutation TEME has and the mean equator of date has not, minus what never coincides.
  // Distance: 1e-4 AU, the formula's truncated series (its largest dropped terms are ~3e-5 AU, the Moon's
  // pull on the Earth ~3e-5 AU, planetary ~1e-5 AU).
  const JulianDate start = jd_of(2000, 1, 1);
  const JulianDate end = jd_of(2030, 12, 31);
  const double span_s = ((end.day - start.day) + (end.frac - start.frac)) * units::seconds_per_day;
  double worst_angle = 0.0, worst_dist = 0.0;
  int n = 0;
  for (double t = 0.0; t <= span_s; t += 0.37 * units::seconds_per_day, ++n) {
    const JulianDate jd = jd_add_seconds(start, t);
    const SunVector a = sun_vector(jd);
    const SunVector e = sun_vector_erfa(jd);
    worst_angle = std::max(worst_angle, angle_between(a.s_i, e.s_i));
    worst_dist = std::max(worst_dist, std::abs(a.dist_au - e.dist_au));
  }
  INFO("max angle " << worst_angle / deg << " deg, max distance difference " << worst_dist << " AU, " << n
                    << " instants");
  CHECK(n > 30000);
  CHECK(worst_angle < 0.015 * deg);
  CHECK(worst_angle > 0.005 * deg);  // the comparison sees the aberration: it is not comparing a model to itself
  CHECK(worst_dist < 1e-4);
}

TEST_CASE("TEME chain: Vallado Ex. 3-15 and the rotation's properties", "[sun_erfa]") {
  const JulianDate jd_tt{2453101.5, 0.328154745};  // [V3]
  const Mat3 D_teme_gcrs = dcm_teme_from_gcrs(jd_tt);
  const Vec3 r_teme(5094.18016210, 6127.64465950, 6380.34453270);  // km [V3]
  const Vec3 r_gcrs = D_teme_gcrs.transpose() * r_teme;
  // Tolerance 0.5 m (10 mas at 9850 km): [V3]'s IAU-76/FK5 chain with the IERS pole offsets approximates the
  // IAU 2006/2000A GCRS to a few mas (measured 0.11 m); the printed 1e-8 km is far below.
  CHECK((r_gcrs - Vec3(5102.50895790, 6123.01140070, 6378.13692820)).norm() <= 0.5e-3);
  // Without the pole offsets [V3]'s J2000 differs by the offsets themselves (0.05" = 2.4 m); measured 0.86 m.
  CHECK((r_gcrs - Vec3(5102.50960000, 6123.01152000, 6378.13630000)).norm() <= 2.4e-3);
  // Properties: D D^T = I and det = +1 to 1e-15 (ERFA's products of nine rotations); TEME and TOD share the
  // Z axis, so the Z row of D_teme_gcrs is the celestial intermediate pole (|z_teme - z_tod| = 0 exactly
  // up to rounding); TEME's x axis is within |EE| < 1.1 s of time (16.5") of TOD's.
  CHECK((D_teme_gcrs * D_teme_gcrs.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() <= 1e-15);
  CHECK(std::abs(D_teme_gcrs.determinant() - 1.0) <= 1e-15);
  // TEME = TOD turned by the equation of the equinoxes: its equinox is the mean one, so TEME differs from the
  // mean equator and equinox of date (MOD) only by the tilt of the equator (nutation: Delta-eps and Delta-psi
  // sin(eps), each < 9.3"), with no turn about Z at first order. MOD from the IAU 1976 precession [P]; over
  // 2000..2030 it differs from the IAU 2006 one by < 0.1" plus the 0.02" frame bias. Tolerances: turn about Z
  // below 0.5" (a wrong sign of EE would give 2 EE, up to 33"); tilt below 13" (the nutation amplitudes).
  double worst_z = 0.0, worst_tilt = 0.0;
  for (int k = 0; k <= 31 * 365; k += 5) {
    const JulianDate jd_tt_k{2451544.5 + k, 0.25};
    const Mat3 M = dcm_teme_from_gcrs(jd_tt_k) * dcm_mod_from_j2000_iau76(jd_tt_k).transpose();  // D_teme_mod
    worst_z = std::max(worst_z, std::abs(M(0, 1)));
    worst_tilt = std::max(worst_tilt, std::hypot(M(1, 2), M(2, 0)));
  }
  const double arcsec = deg / 3600.0;
  INFO("TEME vs MOD: turn about Z " << worst_z / arcsec << "\", tilt " << worst_tilt / arcsec << "\"");
  CHECK(worst_z <= 0.5 * arcsec);
  CHECK(worst_tilt <= 13.0 * arcsec);
  CHECK(worst_tilt >= 5.0 * arcsec);  // the nutation is there
}

#ifdef SUNSIM_BINARY
TEST_CASE("sunsim sun --model erfa", "[sun_erfa][cli]") {
  const auto run = [](const std::string& args, std::string& out) {
    FILE* p = popen((std::string("\"") + SUNSIM_BINARY + "\" sun " + args + " 2>/dev/null").c_str(), "r");
    REQUIRE(p != nullptr);
    char buf[1024];
    std::size_t n = 0;
    out.clear();
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  const auto parse = [](const std::string& out) {
    std::istringstream in(out);
    std::string key, eq;
    double x = 0, y = 0, z = 0, d = 0;
    in >> key >> eq >> x >> y >> z >> key >> eq >> d;
    return SunVector{Vec3(x, y, z), d};
  };
  std::string out, out_default, out_almanac;
  REQUIRE(run("--utc 2022-06-04T11:00:00 --model erfa", out) == 0);
  const SunVector e = sun_vector_erfa(jd_of(2022, 6, 4, 11));
  const SunVector got = parse(out);
  CHECK(got.s_i == e.s_i);  // 17 significant digits round-trip the doubles
  CHECK(got.dist_au == e.dist_au);
  REQUIRE(run("--utc 2022-06-04T11:00:00", out_default) == 0);
  REQUIRE(run("--utc 2022-06-04T11:00:00 --model almanac", out_almanac) == 0);
  CHECK(out_default == out_almanac);
  CHECK(parse(out_default).s_i == sun_vector(jd_of(2022, 6, 4, 11)).s_i);
  CHECK(run("--utc 2022-06-04T11:00:00 --model vsop", out) == 2);  // a bad command line (exit_usage)
}
#endif
