// test_orbit.cpp — two-body orbit: Kepler's equation, anomalies, r and v in TEME, `sunsim propagate`.
// Tag: [orbit] (and [cli] for the command-line cases).
//
// Summary:
//   1. The assignment's worked example (SatelliteToolbox.jl two-body, TRUE anomaly 305 deg): r, v and nu 60 s
//      after the epoch.
//   2. Vallado Ex. 2-4 (Kepler's problem, 40 min), through kepler_from_rv and TwoBodyOrbit.
//   3. Vallado Ex. 2-1: E for M = 235.4 deg, e = 0.4.
//   4. solve_kepler over e = 0, 0.001111, 0.5, 0.9, 0.99, 0.999999 and 20 000 M each (plus M = 0, 1e-300,
//      pi, 2 pi - 1 ulp, negative and large M): residual |E - e sin E - M| <= 1e-14 rad, E in [0, 2 pi).
//   5. Anomaly conversions: round trips, nu/2 and E/2 in the same quadrant, e = 0 identities.
//   6. Period 2 pi sqrt(a^3 / mu); r, v repeat after one period; specific energy -mu / (2a) and angular
//      momentum sqrt(mu a (1 - e^2)) (and its direction) conserved along 10 periods.
//   7. kepler_from_rv inverts TwoBodyOrbit (general, circular, equatorial, retrograde cases).
//   8. The constructor's validation: ConfigError naming the element.
//   9. `sunsim propagate`: the worked example through the CLI (CSV header, round-trip numbers), and the
//      documented errors with exit code 3.
//  10. The sign of sin M equals that of M <= pi over [0, 2 pi) (solve_kepler's start without a sine): a grid and
//      the 200 000 doubles on each side of 0, pi and 2 pi.
//  11. solve_kepler_many's carried sin E, cos E within 2.3e-16 of libm's; solve_kepler against the iteration with
//      libm's sines at every step (the method before, in the test): 3 ulp below e = 0.5, the same bits above; at()
//      against COE2RV through that E, nu and libm's cos nu, sin nu: r, v within 6e-15 relative.
// Sources:
//   [A] The assignment (../shared/spec/assignment-cmc-233-4.pt.md): epoch 2020-06-04 11:00:00 UTC,
//       a = 7130.982 km, e = 0.001111, i = 98.405 deg, RAAN = 230.297 deg, argp = 90 deg, true anomaly 305 deg;
//       after 60 s r = [-4057224.160306575, -3868961.4024157017, 4398910.700921908] m,
//       v = [2328.5452068171385, 4141.245423283889, 5779.497949833172] m/s, true anomaly 308.609 deg (printed
//       with 3 decimals). Reproduced with mu = 3.986004418e14 m^3/s^2 (earth::mu): 3e-9 m, 4e-12 m/s.
//   [V4] Vallado (2013), Ex. 2-4: r0 = [1131.340, -2282.343, 6672.423] km, v0 = [-5.64305, 4.30333, 2.42879] km/s,
//       40 min later r = [-4219.7527, 4363.0292, -3958.7666] km, v = [3.689866, -1.916735, -6.112511] km/s
//       (mu = 398600.4418 km^3/s^2; as quoted by the SatelliteToolbox.jl test suite).
//   [V1] Vallado (2013), Ex. 2-1 (pp. 66-67): M = 235.4 deg, e = 0.4 -> E = 220.512074767522 deg.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "adcs/attitude.hpp"
#include "adcs/error.hpp"
#include "adcs/orbit.hpp"
#include "adcs/units.hpp"

using namespace adcs;

namespace {
using units::deg;
const double two_pi = units::two_pi;

KeplerElements assignment_example() {
  KeplerElements el;
  el.a = 7130.982e3;
  el.e = 0.001111;
  el.i = 98.405 * deg;
  el.raan = 230.297 * deg;
  el.argp = 90 * deg;
  el.anomaly = 305 * deg;
  el.kind = AnomalyKind::true_anomaly;
  return el;
}

KeplerElements run_elements() {  // the simulation's orbit (spec README): MEAN anomaly 305 deg
  KeplerElements el;
  el.a = 7130.092e3;
  el.e = 0.001111;
  el.i = 98.405 * deg;
  el.raan = 230.327 * deg;
  el.argp = 90 * deg;
  el.anomaly = 305 * deg;
  el.kind = AnomalyKind::mean;
  return el;
}

double angle_diff(double a, double b) { return std::remainder(a - b, two_pi); }

struct Run {
  int status = -1;
  std::string out;
};
Run run_command(const std::string& cmd) {
  Run r;
  FILE* p = popen((cmd + " 2>/dev/null").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}
}  // namespace

TEST_CASE("the assignment's worked example (SatelliteToolbox two-body, 60 s)", "[orbit]") {
  const TwoBodyOrbit orbit(assignment_example());
  const OrbitState s = orbit.at(60.0);
  const Vec3 r_ref(-4057224.160306575, -3868961.4024157017, 4398910.700921908);  // [A]
  const Vec3 v_ref(2328.5452068171385, 4141.245423283889, 5779.497949833172);    // [A]
  // Tolerances (from the brief): r 1 mm, v 1e-6 m/s per component; nu 5e-4 deg for the 3 printed decimals.
  const double r_err = (s.r_i - r_ref).cwiseAbs().maxCoeff();
  const double v_err = (s.v_i - v_ref).cwiseAbs().maxCoeff();
  CHECK(r_err <= 1e-3);
  CHECK(v_err <= 1e-6);
  CHECK(std::abs(s.nu / deg - 308.609) <= 5e-4);
  // At t = 0 the true anomaly is the given one (to the rounding of two conversions, 1e-13 rad).
  CHECK(std::abs(angle_diff(orbit.at(0.0).nu, 305 * deg)) <= 1e-13);
}

TEST_CASE("Vallado Ex. 2-4: Kepler's problem over 40 min", "[orbit]") {
  const Vec3 r0(1131.340e3, -2282.343e3, 6672.423e3);  // [V4]
  const Vec3 v0(-5643.05, 4303.33, 2428.79);
  const TwoBodyOrbit orbit(kepler_from_rv(r0, v0));
  // Tolerances: the book prints r to 1e-4 km and v to 1e-6 km/s; allow 1.5x the half-unit of the last digit,
  // 0.075 m and 7.5e-4 m/s (the universal-variable iteration of the book agrees with the closed form there).
  const OrbitState s0 = orbit.at(0.0);
  CHECK((s0.r_i - r0).norm() <= 1e-6);  // the elements reproduce the initial state (1e-6 m: rounding)
  CHECK((s0.v_i - v0).norm() <= 1e-9);
  const OrbitState s = orbit.at(40 * 60.0);
  const Vec3 r_ref(-4219.7527e3, 4363.0292e3, -3958.7666e3);
  const Vec3 v_ref(3689.866, -1916.735, -6112.511);
  CHECK((s.r_i - r_ref).cwiseAbs().maxCoeff() <= 0.075);
  CHECK((s.v_i - v_ref).cwiseAbs().maxCoeff() <= 7.5e-4);
}

TEST_CASE("Vallado Ex. 2-1: Kepler's equation", "[orbit]") {
  // Tolerance 1e-12 deg: the book prints 15 significant digits; our E is good to ~1e-15 rad.
  const double E = solve_kepler(235.4 * deg, 0.4);
  CHECK(std::abs(E / deg - 220.512074767522) <= 1e-12);  // [V1]
  CHECK(std::abs(mean_from_eccentric(E, 0.4) / deg - 235.4) <= 1e-12);
}

TEST_CASE("solve_kepler converges for 0 <= e < 1 and any M", "[orbit]") {
  // Tolerance 1e-14 rad on the residual: M and E are below 2 pi, where a double's ulp is 8.9e-16.
  double worst = 0.0;
  std::vector<double> Ms;
  for (int k = 0; k < 20000; ++k) Ms.push_back(two_pi * k / 20000.0);
  for (const double m : {0.0, 1e-300, 1e-12, 1e-6, units::pi, std::nextafter(two_pi, 0.0), -1e-17, -1.0, -100.0,
                         100.0, 1e6})
    Ms.push_back(m);
  for (const double e : {0.0, 0.001111, 0.5, 0.9, 0.99, 0.999999}) {
    for (const double M : Ms) {
      const double E = solve_kepler(M, e);
      REQUIRE(E >= 0.0);
      REQUIRE(E < two_pi);
      // Against M reduced to [0, 2 pi) as the solver does (fmod is exact): for M = 1e6 the unreduced
      // difference E - 1e6 would itself round by ulp(1e6) = 1.2e-10.
      double M_red = std::fmod(M, two_pi);
      if (M_red < 0) M_red += two_pi;
      worst = std::max(worst, std::abs(std::remainder(E - e * std::sin(E) - M_red, two_pi)));
    }
  }
  CHECK(worst <= 1e-14);
  CHECK_THROWS_AS(solve_kepler(1.0, 1.0), ConfigError);
  CHECK_THROWS_AS(solve_kepler(1.0, -0.1), ConfigError);
  CHECK_THROWS_AS(solve_kepler(std::nan(""), 0.1), ConfigError);
}

TEST_CASE("anomaly conversions: quadrants and round trips", "[orbit]") {
  // Tolerance 1e-13 rad for round trips (a few roundings amplified by dnu/dE <= sqrt((1+e)/(1-e)) = 14 at 0.99).
  double worst = 0.0;
  for (const double e : {0.0, 0.001111, 0.5, 0.9, 0.99}) {
    for (int k = 0; k < 3600; ++k) {
      const double E = two_pi * (k + 0.5) / 3600.0;
      const double nu = true_from_eccentric(E, e);
      REQUIRE(nu >= 0.0);
      REQUIRE(nu < two_pi);
      // nu/2 and E/2 in the same quadrant, i.e. nu and E on the same side of the apse line.
      REQUIRE((E < units::pi) == (nu < units::pi));
      worst = std::max(worst, std::abs(angle_diff(eccentric_from_true(nu, e), E)));
      worst = std::max(worst, std::abs(angle_diff(solve_kepler(mean_from_eccentric(E, e), e), E)));
    }
  }
  CHECK(worst <= 1e-13);
  // e = 0: all three anomalies coincide (tolerance 1e-15: one atan2).
  CHECK(std::abs(true_from_eccentric(2.0, 0.0) - 2.0) <= 1e-15);
  CHECK(std::abs(mean_from_eccentric(5.0, 0.0) - 5.0) <= 1e-15);
  // The apses: E = 0 -> nu = 0, E = pi -> nu = pi for any e (tolerance 1e-15).
  CHECK(true_from_eccentric(0.0, 0.9) == 0.0);
  CHECK(std::abs(true_from_eccentric(units::pi, 0.9) - units::pi) <= 1e-15);
}

TEST_CASE("period, repetition and the two-body invariants", "[orbit]") {
  for (const KeplerElements& el0 : {run_elements(), assignment_example()}) {
    for (const double e : {el0.e, 0.0, 0.5}) {
      KeplerElements el = el0;
      el.e = e;
      if (e == 0.5) el.a = 20000e3;  // keep the perigee above the Earth
      const TwoBodyOrbit orbit(el);
      const double mu = earth::mu;
      // Tolerance 1e-15 relative: one sqrt and one division.
      const double T = 2 * units::pi * std::sqrt(el.a * el.a * el.a / mu);
      CHECK(std::abs(orbit.period() - T) <= 1e-15 * T);
      CHECK(std::abs(orbit.mean_motion() - std::sqrt(mu / (el.a * el.a * el.a))) <= 1e-18);
      // After one period: 1e-6 m and 1e-9 m/s (M = M0 + 2 pi carries ~1e-15 rad times r ~ 2e7 m, ~2e-8 m).
      const OrbitState s0 = orbit.at(0.0), sT = orbit.at(orbit.period());
      CHECK((sT.r_i - s0.r_i).norm() <= 1e-6);
      CHECK((sT.v_i - s0.v_i).norm() <= 1e-9);
      // Along 10 periods: energy and |h| to 1e-13 relative (products of values good to ~1e-16), h's direction
      // to 1e-14 rad.
      const double energy_ref = -mu / (2 * el.a);
      const double h_ref = std::sqrt(mu * el.a * (1 - e * e));
      const Vec3 h_dir = s0.r_i.cross(s0.v_i).normalized();
      double worst_energy = 0, worst_h = 0, worst_dir = 0;
      for (int k = 0; k <= 1000; ++k) {
        const OrbitState s = orbit.at(10.0 * orbit.period() * k / 1000.0 - 137.0);
        const double energy = 0.5 * s.v_i.squaredNorm() - mu / s.r_i.norm();
        const Vec3 h = s.r_i.cross(s.v_i);
        worst_energy = std::max(worst_energy, std::abs(energy / energy_ref - 1));
        worst_h = std::max(worst_h, std::abs(h.norm() / h_ref - 1));
        worst_dir = std::max(worst_dir, (h.normalized() - h_dir).norm());
        // The radius stays between perigee and apogee (1e-6 m of rounding).
        REQUIRE(s.r_i.norm() >= el.a * (1 - e) - 1e-6);
        REQUIRE(s.r_i.norm() <= el.a * (1 + e) + 1e-6);
      }
      CHECK(worst_energy <= 1e-13);
      CHECK(worst_h <= 1e-13);
      CHECK(worst_dir <= 1e-14);
    }
  }
}

TEST_CASE("the run's orbit starts at mean anomaly 305 deg", "[orbit]") {
  const TwoBodyOrbit orbit(run_elements());
  const OrbitState s = orbit.at(0.0);
  // Tolerances: M exactly the input reduced (1e-15 rad); Kepler residual 1e-15; radial velocity negative, since
  // nu in (180, 360) deg is the descending half from apogee to perigee.
  CHECK(std::abs(s.M - 305 * deg) <= 1e-15);
  CHECK(std::abs(s.E - 0.001111 * std::sin(s.E) - s.M) <= 1e-15);
  CHECK(s.nu > units::pi);
  CHECK(s.r_i.dot(s.v_i) < 0.0);
  CHECK(std::abs(orbit.at(60.0).M - (305 * deg + orbit.mean_motion() * 60.0)) <= 1e-14);
}

TEST_CASE("kepler_from_rv inverts the propagator", "[orbit]") {
  // Tolerances: a 1e-6 m, e 1e-12, angles 1e-10 rad (circular/equatorial cases excepted where an angle is
  // undefined: there the state itself is compared, 1e-6 m and 1e-9 m/s).
  struct Case {
    double a, e, i, raan, argp, nu;
  };
  const Case cases[] = {{7130.982e3, 0.001111, 98.405, 230.297, 90, 305},
                        {26560e3, 0.7, 63.4, 10, 270, 1},
                        {42164e3, 0.0, 0.05, 75, 0, 200},
                        {8000e3, 0.1, 0.0, 0, 40, 100},
                        {8000e3, 0.1, 180.0, 0, 40, 100},
                        {9000e3, 0.0, 0.0, 0, 0, 123},
                        {10000e3, 0.3, 120, 359, 359, 359}};
  for (const Case& c : cases) {
    KeplerElements el;
    el.a = c.a;
    el.e = c.e;
    el.i = c.i * deg;
    el.raan = c.raan * deg;
    el.argp = c.argp * deg;
    el.anomaly = c.nu * deg;
    el.kind = AnomalyKind::true_anomaly;
    const OrbitState s = TwoBodyOrbit(el).at(0.0);
    const KeplerElements back = kepler_from_rv(s.r_i, s.v_i);
    CHECK(back.kind == AnomalyKind::true_anomaly);
    CHECK(std::abs(back.a - c.a) <= 1e-6);
    CHECK(std::abs(back.e - c.e) <= 1e-12);
    CHECK(std::abs(back.i - el.i) <= 1e-10);
    const OrbitState s2 = TwoBodyOrbit(back).at(0.0);
    CHECK((s2.r_i - s.r_i).norm() <= 1e-6);
    CHECK((s2.v_i - s.v_i).norm() <= 1e-9);
    if (c.e > 0 && c.i > 0 && c.i < 180) {
      CHECK(std::abs(angle_diff(back.raan, el.raan)) <= 1e-10);
      CHECK(std::abs(angle_diff(back.argp, el.argp)) <= 1e-10);
      CHECK(std::abs(angle_diff(back.anomaly, el.anomaly)) <= 1e-10);
    }
  }
  CHECK_THROWS_AS(kepler_from_rv(Vec3(7e6, 0, 0), Vec3(0, 20e3, 0)), ConfigError);  // hyperbolic
  CHECK_THROWS_AS(kepler_from_rv(Vec3(7e6, 0, 0), Vec3(1e3, 0, 0)), ConfigError);   // rectilinear
}

TEST_CASE("TwoBodyOrbit validates the elements, naming the element", "[orbit]") {
  const auto rejects = [](KeplerElements el, const std::string& name) {
    try {
      TwoBodyOrbit orbit(el);
    } catch (const ConfigError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(name) != std::string::npos);
      return;
    }
    FAIL("no ConfigError for " << name);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  KeplerElements el = run_elements();
  el.a = -1;
  rejects(el, "semi-major axis");
  el.a = inf;
  rejects(el, "semi-major axis");
  el = run_elements();
  el.e = 1.0;
  rejects(el, "eccentricity");
  el.e = -1e-9;
  rejects(el, "eccentricity");
  el.e = nan;
  rejects(el, "eccentricity");
  el = run_elements();
  el.i = nan;
  rejects(el, "inclination");
  el = run_elements();
  el.raan = inf;
  rejects(el, "RAAN");
  el = run_elements();
  el.argp = nan;
  rejects(el, "argument of perigee");
  el = run_elements();
  el.anomaly = nan;
  rejects(el, "mean anomaly");
  el = run_elements();
  el.a = 6378137.0;  // perigee on the surface
  rejects(el, "perigee");
  el = run_elements();
  el.e = 0.2;  // a (1 - e) = 5704 km
  rejects(el, "perigee");
  CHECK_THROWS_AS(TwoBodyOrbit(run_elements()).at(nan), ConfigError);
}

#ifdef SUNSIM_BINARY
TEST_CASE("sunsim propagate: the worked example through the CLI", "[orbit][cli]") {
  const std::string no_epoch = std::string("\"") + SUNSIM_BINARY +
                               "\" propagate --a-km 7130.982 --e 0.001111 --i-deg 98.405 --raan-deg 230.297 "
                               "--argp-deg 90";
  const std::string base = no_epoch + " --epoch 2020-06-04T11:00:00";
  const Run r = run_command(base + " --true-anomaly-deg 305 --times 0,60");
  REQUIRE(r.status == 0);
  std::istringstream in(r.out);
  std::string header, row0, row1, extra;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  CHECK_FALSE(std::getline(in, extra));
  CHECK(header == "t_s,r_i_x_m,r_i_y_m,r_i_z_m,v_i_x_m_s,v_i_y_m_s,v_i_z_m_s,nu_deg,M_deg,E_deg");
  std::vector<double> v;
  std::istringstream cells(row1);
  for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
  REQUIRE(v.size() == 10);
  // The printed numbers round-trip the library's doubles exactly (shortest representation).
  const OrbitState s = TwoBodyOrbit(assignment_example()).at(60.0);
  CHECK(v[0] == 60.0);
  CHECK(v[1] == s.r_i.x());
  CHECK(v[2] == s.r_i.y());
  CHECK(v[3] == s.r_i.z());
  CHECK(v[4] == s.v_i.x());
  CHECK(v[6] == s.v_i.z());
  CHECK(v[7] == s.nu / deg);
  CHECK(std::abs(v[1] - -4057224.160306575) <= 1e-3);  // [A], 1 mm

  SECTION("a grid --t0 --t1 --dt includes t1") {
    const Run g = run_command(base + " --mean-anomaly-deg 305 --t0 0 --t1 1 --dt 0.1");
    REQUIRE(g.status == 0);
    int lines = 0;
    std::istringstream gl(g.out);
    for (std::string line; std::getline(gl, line);) ++lines;
    CHECK(lines == 12);  // header + 11 rows
  }
  SECTION("invalid values exit with code 3") {
    CHECK(run_command(base + " --times 0").status == 3);                                             // no anomaly
    CHECK(run_command(base + " --true-anomaly-deg 1 --mean-anomaly-deg 1 --times 0").status == 3);   // both
    CHECK(run_command(base + " --true-anomaly-deg 1 --t0 0 --t1 10 --dt 0").status == 3);            // dt <= 0
    CHECK(run_command(base + " --true-anomaly-deg 1 --t0 10 --t1 0 --dt 1").status == 3);            // t1 < t0
    CHECK(run_command(base + " --true-anomaly-deg 1 --times 0 --t0 1").status == 3);                 // both forms
    CHECK(run_command(base + " --true-anomaly-deg 1 --times 0,x").status == 3);                      // bad time
    CHECK(run_command(no_epoch + " --true-anomaly-deg 1 --times 0 --epoch 2020-02-30T00:00:00").status == 3);
    const std::string elements_e1 = std::string("\"") + SUNSIM_BINARY +
                                    "\" propagate --a-km 7130.982 --e 1 --i-deg 98.405 --raan-deg 230.297 "
                                    "--argp-deg 90 --true-anomaly-deg 1 --times 0";
    CHECK(run_command(elements_e1).status == 3);  // e >= 1
  }
}
#endif

TEST_CASE("the sign of sin M is that of M <= pi from 0 to 2 pi", "[orbit]") {
  // solve_kepler's starting guess takes sign(sin M) from M <= pi (no sine): the same answer at every double of
  // [0, 2 pi), checked on a grid and on the 200 000 doubles on each side of 0, pi and the top of the range.
  long differ = 0, n = 0;
  const auto check = [&](double M) {
    ++n;
    if ((std::sin(M) >= 0.0) != (M <= units::pi)) ++differ;
  };
  for (int i = 0; i < 1000000; ++i) check(units::two_pi * (i / 1000000.0));
  for (double c : {0.0, units::pi, std::nextafter(units::two_pi, 0.0)}) {
    double lo = c, hi = c;
    for (int i = 0; i < 200000; ++i) {
      lo = std::nextafter(lo, -1.0);
      hi = std::nextafter(hi, 7.0);
      if (lo >= 0.0) check(lo);
      if (hi < units::two_pi) check(hi);
    }
    check(c);
  }
  INFO(differ << " of " << n << " doubles differ");
  CHECK(differ == 0);
}

TEST_CASE("solve_kepler_many's sine and cosine of E are libm's within an ulp", "[orbit]") {
  // The pair libm gives at the start and the steps turn (small_rotation.hpp), against std::sin and std::cos of
  // the E returned, over the convergence test's anomalies and eccentricities. Bound 2.3e-16: 1 ulp of a value in
  // [0.5, 1) (measured when written: 2.2e-16; the pair's norm within 6.7e-16 of 1).
  std::vector<double> Ms;
  for (int k = 0; k < 20000; ++k) Ms.push_back(two_pi * k / 20000.0);
  for (const double m : {0.0, 1e-300, 1e-12, 1e-6, units::pi, std::nextafter(two_pi, 0.0), -1e-17, -1.0, -100.0,
                         100.0, 1e6})
    Ms.push_back(m);
  double worst = 0;
  for (const double e : {0.0, 0.001111, 0.5, 0.9, 0.99, 0.999999}) {
    std::vector<double> E(Ms.size()), s(Ms.size()), c(Ms.size()), E_alone(Ms.size());
    solve_kepler_many(Ms.data(), Ms.size(), e, E.data(), s.data(), c.data());
    solve_kepler_many(Ms.data(), Ms.size(), e, E_alone.data());  // the same E without the pair asked for
    for (std::size_t i = 0; i < Ms.size(); ++i) {
      REQUIRE(E[i] == E_alone[i]);
      worst = std::max({worst, std::abs(s[i] - std::sin(E[i])), std::abs(c[i] - std::cos(E[i]))});
    }
  }
  INFO("worst " << worst);
  CHECK(worst <= 2.3e-16);
}

namespace {
// A 10 000 km orbit of eccentricity e, every angle away from the special cases (the batched-form tests' orbit).
KeplerElements tilted_elements(double e) {
  KeplerElements el;
  el.a = 1.0e7;
  el.e = e;
  el.i = 1.7;
  el.raan = 0.4;
  el.argp = 2.1;
  el.anomaly = 5.3;
  return el;
}

// The version before (a612fba's solve_kepler): the same bracketed Newton iteration from Danby's start with libm's
// sine and cosine of every iterate.
double previous_kepler(double M_in, double e) {
  double M = std::fmod(M_in, two_pi);
  if (M < 0) M += two_pi;
  if (e == 0.0) return M;
  double lo = M - e, hi = M + e;
  double E = M + 0.85 * e * (M <= units::pi ? 1.0 : -1.0);
  if (!(E > lo && E < hi)) E = 0.5 * (lo + hi);
  for (int k = 0; k < 100; ++k) {
    const double f = E - e * std::sin(E) - M;
    if (f == 0.0) break;
    if (f > 0.0) {
      hi = E;
    } else {
      lo = E;
    }
    double E_next = E - f / (1.0 - e * std::cos(E));
    if (!(E_next > lo && E_next < hi)) E_next = 0.5 * (lo + hi);
    const double step = E_next - E;
    E = E_next;
    if (std::abs(step) <= 1e-15 || hi - lo <= 1e-15) break;
  }
  E = std::fmod(E, two_pi);
  return E < 0 ? E + two_pi : E;
}
}  // namespace

TEST_CASE("solve_kepler against the iteration that took libm's sines at every step (the method before)", "[orbit]") {
  // e < 0.5 carries the sine and cosine through the steps: E within 2.7e-15 rad (3 ulp of 2 pi; measured
  // 1.8e-15). e >= 0.5 takes libm's at every iterate, as before: the same bits (the carried pair's ulps, divided by
  // 1 - e cos E, would keep a near-parabolic iteration from its 1e-15 stop). 20 000 anomalies at each e.
  double worst = 0;
  long differ_high = 0;
  for (const double e : {0.001111, 0.1, 0.3, 0.49, 0.5, 0.9, 0.99, 0.9999, 0.999999}) {
    for (int k = 0; k < 20000; ++k) {
      const double M = two_pi * (k + 0.37) / 20000.0;
      const double E = solve_kepler(M, e), E0 = previous_kepler(M, e);
      if (e < 0.5) {
        worst = std::max(worst, std::abs(std::remainder(E - E0, two_pi)));
      } else if (std::memcmp(&E, &E0, sizeof E) != 0) {
        ++differ_high;
      }
    }
  }
  INFO("e < 0.5: worst " << worst << " rad");
  CHECK(worst <= 2.7e-15);
  CHECK(worst > 0.0);  // (the carried pair is not libm's: were the two the same code this would not measure it)
  CHECK(differ_high == 0);
}

TEST_CASE("TwoBodyOrbit::at agrees with COE2RV through the true anomaly (the method before)", "[orbit]") {
  // at() takes cos nu and sin nu from E's (no angle); before (a612fba) it took libm's cos and sin of
  // nu = true_from_eccentric(E) [V, Alg. 10], with E from the iteration above. That method here, over 100 000
  // times of a 25-h span at four eccentricities: r and v within 6e-15 relative (3x the 1.9e-15 and 2.0e-15
  // measured when written), nu within 2.7e-15 rad (3 ulp of 2 pi; measured 1.8e-15, all of it E's). The
  // performance issue allows 1e-12 relative.
  double wr = 0, wv = 0, wnu = 0;
  for (const double e : {0.0, 0.001111, 0.3, 0.35}) {
    const KeplerElements el = tilted_elements(e);
    const TwoBodyOrbit orbit(el);
    const Mat3 D = rot3(-el.raan) * rot1(-el.i) * rot3(-el.argp);
    const double p = el.a * (1 - e * e), k = std::sqrt(earth::mu / p);
    for (int j = 0; j < 100000; ++j) {
      const double t = j * 0.9 + 0.01 * (j % 7);
      const OrbitState s = orbit.at(t);
      const double E = previous_kepler(s.M, e);
      const double nu = true_from_eccentric(E, e);
      const double cn = std::cos(nu), sn = std::sin(nu), r = p / (1 + e * cn);
      const Vec3 r_before = D * Vec3(r * cn, r * sn, 0), v_before = D * Vec3(-k * sn, k * (e + cn), 0);
      wr = std::max(wr, (s.r_i - r_before).norm() / r_before.norm());
      wv = std::max(wv, (s.v_i - v_before).norm() / v_before.norm());
      wnu = std::max(wnu, std::abs(angle_diff(s.nu, nu)));
    }
  }
  INFO("r " << wr << ", v " << wv << " relative, nu " << wnu << " rad");
  CHECK(wr <= 6e-15);
  CHECK(wv <= 6e-15);
  CHECK(wnu <= 2.7e-15);
}

TEST_CASE("solve_kepler_many and TwoBodyOrbit::at_many give the bits of solve_kepler and at", "[orbit]") {
  // The batched forms (the environment's blocks) against the single calls: anomalies over [0, 2 pi) and outside
  // it, every eccentricity of the convergence test, batches of 1 to 200 (above 64 they split); the orbits over
  // a day of 0.1-s samples and a long span.
  std::vector<double> Ms;
  for (int k = 0; k < 3000; ++k) Ms.push_back(two_pi * k / 3000.0);
  for (const double m : {0.0, 1e-300, 1e-12, units::pi, std::nextafter(two_pi, 0.0), -1e-17, -1.0, -100.0, 1e6})
    Ms.push_back(m);
  long differ = 0, n = 0;
  const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (const double e : {0.0, 0.001111, 0.5, 0.9, 0.99, 0.999999})
    for (const std::size_t batch : {std::size_t{1}, std::size_t{13}, std::size_t{64}, std::size_t{200}}) {
      std::vector<double> E(Ms.size());
      for (std::size_t i0 = 0; i0 < Ms.size(); i0 += batch)
        solve_kepler_many(Ms.data() + i0, std::min(batch, Ms.size() - i0), e, E.data() + i0);
      for (std::size_t i = 0; i < Ms.size(); ++i, ++n)
        if (!same(E[i], solve_kepler(Ms[i], e))) ++differ;
    }
  for (const double e : {0.0, 0.001111, 0.3}) {
    const KeplerElements el = tilted_elements(e);
    const TwoBodyOrbit orbit(el);
    std::vector<double> t;
    for (int k = 0; k < 2000; ++k) t.push_back(0.1 * k);
    for (int k = 0; k < 500; ++k) t.push_back(86400.0 * 30 * k / 500.0 + 0.37);
    for (const std::size_t batch : {std::size_t{1}, std::size_t{16}, std::size_t{100}}) {
      std::vector<OrbitState> out(t.size());
      for (std::size_t i0 = 0; i0 < t.size(); i0 += batch)
        orbit.at_many(t.data() + i0, std::min(batch, t.size() - i0), out.data() + i0);
      for (std::size_t i = 0; i < t.size(); ++i, ++n) {
        const OrbitState s = orbit.at(t[i]);
        const OrbitState& b = out[i];
        if (!(same(s.M, b.M) && same(s.E, b.E) && same(s.nu, b.nu) && std::memcmp(s.r_i.data(), b.r_i.data(), 24) == 0 &&
              std::memcmp(s.v_i.data(), b.v_i.data(), 24) == 0))
          ++differ;
      }
    }
    const double bad[2] = {0.0, std::nan("")};
    OrbitState two[2];
    CHECK_THROWS_AS(orbit.at_many(bad, 2, two), ConfigError);
  }
  INFO(differ << " of " << n << " differ");
  CHECK(differ == 0);
  const double nan_M[1] = {std::nan("")};
  double E1[1];
  CHECK_THROWS_AS(solve_kepler_many(nan_M, 1, 0.1, E1), ConfigError);
  CHECK_THROWS_AS(solve_kepler_many(Ms.data(), 1, 1.0, E1), ConfigError);
}
