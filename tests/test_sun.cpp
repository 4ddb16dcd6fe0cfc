// test_sun.cpp — the Sun's direction (Astronomical Almanac low-precision formula), `sunsim sun`.
// Tag: [sun] (and [cli] for the command-line case).
//
// Summary:
//   1. Vallado Ex. 5-1: 2006-04-02 00:00 UTC -> r = [0.9771945, 0.1924424, 0.0834308] AU.
//   2. |s_i| = 1 and the distance within the formula's bounds over 1950..2050.
//   3. Geometry at the 2022 March equinox and June solstice: s_i = [1, 0, 0] and [0, cos eps, sin eps].
//   4. The run epoch 2022-06-04 11:00:00 UTC against an independent evaluation of the same formula.
//   5. `sunsim sun --utc 2022-06-04T11:00:00` prints the same numbers (17 significant digits); bad input exits 3.
//   6. sun_vector_by_table (the environment's moving Sun: the sines by table and turn) against sun_vector every
//      7 days + hours over 1950..2050 and every 10 s of the run's day: direction within 2e-13 rad, distance
//      within 2e-15 relative (bounds: lambda is up to ~320 rad in those years, its ulp 5.7e-14; the table's and
//      the reduction's ~1e-14 in sin M, carried into lambda by its 1.9 deg/rad term, flips a few of those ulps;
//      measured 6.8e-14 at these dates, 1.3e-13 with denser sampling by a review); Vallado's example too. Its batched form
//      (sun_vectors_by_table) gives its bits for 1 000 dates over 30 years.
// Sources:
//   [V] Vallado (2013), Alg. 29 and Ex. 5-1 (p. 280): JD_UT1 = 2453827.5, r = 0.9771945 I + 0.1924424 J +
//       0.0834308 K AU (mean equator of date).
//   [U] U.S. Naval Observatory, "Earth's Seasons and Apsides" for 2022: March equinox 2022-03-20 15:33 UTC,
//       June solstice 2022-06-21 09:14 UTC.
//   [P] Python 3 (math module, IEEE doubles) evaluating Vallado's Alg. 29 line by line, written independently of
//       sun.cpp: at JD 2459734.5 + 11/24, s = [0.27859210021708636, 0.88117794668421, 0.38198412005479027],
//       distance 1.0144773774214382 AU.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "adcs/error.hpp"
#include "adcs/sun.hpp"
#include "adcs/time.hpp"
#include "adcs/units.hpp"
#include "sun_util.hpp"

using namespace adcs;

namespace {
using units::deg;

using testutil::angle_between;
using testutil::jd_of;
}  // namespace

TEST_CASE("Vallado Ex. 5-1: Sun position vector", "[sun]") {
  const SunVector s = sun_vector(jd_of(2006, 4, 2));
  const Vec3 r = s.r_au();
  // Tolerance 2e-6 AU per component: the book's own evaluation (TDB for the mean anomaly, rounded intermediate
  // steps) differs from the UT1 = TDB evaluation at the 1e-6 level; 7 printed decimals give 5e-8.
  CHECK(std::abs(r.x() - 0.9771945) <= 2e-6);
  CHECK(std::abs(r.y() - 0.1924424) <= 2e-6);
  CHECK(std::abs(r.z() - 0.0834308) <= 2e-6);
}

TEST_CASE("unit vector and distance over 1950..2050", "[sun]") {
  // Tolerances: |s_i| = 1 to 2 ulps (4.4e-16); the distance within 1.000140612 +- (0.016708617 + 0.000139589)
  // AU, the extremes of the formula's series.
  const JulianDate start = jd_of(1950, 1, 1);
  double worst_norm = 0.0, dmin = 10, dmax = 0;
  for (int k = 0; k < 36525; k += 7) {
    const SunVector s = sun_vector(jd_add_seconds(start, k * 86400.0 + 3600.0 * (k % 24)));
    worst_norm = std::max(worst_norm, std::abs(s.s_i.norm() - 1.0));
    dmin = std::min(dmin, s.dist_au);
    dmax = std::max(dmax, s.dist_au);
  }
  CHECK(worst_norm <= 4.4e-16);
  CHECK(dmin >= 1.000140612 - 0.016708617 - 0.000139589);
  CHECK(dmax <= 1.000140612 + 0.016708617 + 0.000139589);
  CHECK(dmin < 0.984);  // perihelion reached in early January
  CHECK(dmax > 1.016);  // aphelion in early July
}

TEST_CASE("equinox and solstice geometry (2022)", "[sun]") {
  // Tolerance 0.02 deg: the formula's 0.01 deg accuracy [V], plus up to 0.005 deg of nutation in longitude
  // (the published instants refer to the true equinox of date), plus the rounding of [U] to the minute
  // (0.0007 deg of solar motion).
  const SunVector eq = sun_vector(jd_of(2022, 3, 20, 15, 33));  // [U]
  CHECK(angle_between(eq.s_i, Vec3::UnitX()) <= 0.02 * deg);
  const SunVector sol = sun_vector(jd_of(2022, 6, 21, 9, 14));  // [U]
  const double eps = (23.439291 - 0.0130042 * 0.2247) * deg;   // obliquity of date [V]
  CHECK(angle_between(sol.s_i, Vec3(0, std::cos(eps), std::sin(eps))) <= 0.02 * deg);
}

TEST_CASE("the run epoch against an independent evaluation", "[sun]") {
  // Tolerance 1e-14: the same IEEE-double operations in another language differ by a few ulps only (the sines
  // of angles of ~8000 deg carry ~1e-15 relative argument rounding).
  const SunVector s = sun_vector(jd_of(2022, 6, 4, 11));
  CHECK(std::abs(s.s_i.x() - 0.27859210021708636) <= 1e-14);  // [P]
  CHECK(std::abs(s.s_i.y() - 0.88117794668421) <= 1e-14);
  CHECK(std::abs(s.s_i.z() - 0.38198412005479027) <= 1e-14);
  CHECK(std::abs(s.dist_au - 1.0144773774214382) <= 1e-14);
}

#ifdef SUNSIM_BINARY
TEST_CASE("sunsim sun prints s_i and dist_au", "[sun][cli]") {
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
  std::string out;
  REQUIRE(run("--utc 2022-06-04T11:00:00", out) == 0);
  std::istringstream in(out);
  std::string key, eq;
  double x = 0, y = 0, z = 0, d = 0;
  in >> key >> eq >> x >> y >> z;
  CHECK(key == "s_i");
  CHECK(eq == "=");
  in >> key >> eq >> d;
  CHECK(key == "dist_au");
  // 17 significant digits round-trip the doubles exactly.
  const SunVector s = sun_vector(jd_of(2022, 6, 4, 11));
  CHECK(x == s.s_i.x());
  CHECK(y == s.s_i.y());
  CHECK(z == s.s_i.z());
  CHECK(d == s.dist_au);
  CHECK(run("--utc 2022-02-30T00:00:00", out) == 3);
  CHECK(run("--utc 2022-06-04T11:00:60", out) == 3);
  CHECK(run("--utc yesterday", out) == 3);
}
#endif

TEST_CASE("the moving Sun's sines by table: sun_vector's direction and distance to 2e-13", "[sun]") {
  double worst_angle = 0.0, worst_dist = 0.0;
  const auto compare = [&](const JulianDate& jd) {
    const SunVector a = sun_vector(jd), b = sun_vector_by_table(jd);
    worst_angle = std::max(worst_angle, angle_between(a.s_i, b.s_i));
    worst_dist = std::max(worst_dist, std::abs(b.dist_au - a.dist_au) / a.dist_au);
  };
  const JulianDate start = jd_of(1950, 1, 1);
  for (int k = 0; k < 36525; k += 7) compare(jd_add_seconds(start, k * 86400.0 + 3600.0 * (k % 24)));
  const JulianDate run = jd_of(2022, 6, 4, 11);
  for (int k = 0; k <= 8640; ++k) compare(jd_add_seconds(run, 10.0 * k));
  WARN("sun_vector_by_table against sun_vector: direction " << worst_angle << " rad, distance " << worst_dist
                                                            << " relative");
  CHECK(worst_angle < 2e-13);
  CHECK(worst_dist < 2e-15);
  const Vec3 r = sun_vector_by_table(jd_of(2006, 4, 2)).r_au();  // [V], as the first case
  CHECK(std::abs(r.x() - 0.9771945) <= 2e-6);
  CHECK(std::abs(r.y() - 0.1924424) <= 2e-6);
  CHECK(std::abs(r.z() - 0.0834308) <= 2e-6);
  CHECK_THROWS_AS(sun_vector_by_table(JulianDate{std::nan(""), 0.0}), ConfigError);
}

TEST_CASE("sun_vectors_by_table gives sun_vector_by_table's bits for every date of a batch", "[sun]") {
  std::vector<JulianDate> jd;
  const JulianDate run = jd_of(2022, 6, 4, 11);
  for (int k = 0; k < 1000; ++k) jd.push_back(jd_add_seconds(run, 0.1 * k + 86400.0 * (k % 37) * (k % 2 ? 1 : -300)));
  std::vector<SunVector> batch(jd.size());
  sun_vectors_by_table(jd.data(), jd.size(), batch.data());
  long differing = 0;
  for (std::size_t i = 0; i < jd.size(); ++i) {
    const SunVector one = sun_vector_by_table(jd[i]);
    differing += std::memcmp(one.s_i.data(), batch[i].s_i.data(), 3 * sizeof(double)) != 0 ||
                 std::memcmp(&one.dist_au, &batch[i].dist_au, sizeof(double)) != 0;
  }
  CHECK(differing == 0);
  std::vector<JulianDate> bad = jd;
  bad[500].frac = std::nan("");
  CHECK_THROWS_AS(sun_vectors_by_table(bad.data(), bad.size(), batch.data()), ConfigError);
}
