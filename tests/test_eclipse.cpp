// test_eclipse.cpp — the Earth's shadow function (eclipse.hpp). Tag: [eclipse].
//
// Summary:
//   1. Names: none / cylindrical / conical round-trip; a bad name is a ConfigError that lists the three.
//   2. Closed cases: sunlit side -> 1 (all models); anti-Sun line at LEO -> 0 (cylindrical, conical); none -> 1;
//      bad inputs (NaN, r = 0, r = r_sun) throw ConfigError; inside the Earth: no NaN.
//   3. Annular branch: beyond the umbra's apex on the anti-Sun line (3e9 m), nu = 1 - b^2/a^2.
//   4. The circle-overlap area against an independent numerical integration of the overlap of the two discs
//      (2000 seeded geometries around the shadow's edges, LEO to GEO and beyond the umbra apex).
//   5. Continuity and monotony through a penumbra crossing (750 km circular orbit, beta = 0, 1e-5 rad steps).
//   6. Durations on a 750 km circular orbit with beta = 0 against closed forms (derivation below): cylindrical
//      shadow 2 asin(R/r)/n; conical penumbra crossing 2a/n each way (8.9 s); umbra 2(asin(R/r) - a)/n;
//      the whole shadow (nu < 1) 2(asin(R/r) + a)/n.
//   7. The day side's shortcut (1 without the angles): the model's own computation gives 1 at ~95 000 such points,
//      and a near Sun (0.01 au) that occults day-side points keeps the shortcut off.
// Sources: the closed forms are derived here from the definitions of [1] (Montenbruck & Gill 2000, Sec. 3.4.2):
//   with the Sun far away, a satellite at geocentric angle phi from the anti-Sun axis sees the Earth's centre at
//   the separation c = phi - delta from the Sun, where delta = r sin(phi) / D (<= 4.8e-5 rad at 750 km) is the
//   Sun's parallax; b = asin(R/r) is constant on a circular orbit and phi changes at the mean motion n. So the
//   penumbra b - a < c < b + a is crossed in 2a/n, the umbra c < b - a lasts 2(b - a)/n, and the cylinder
//   (r sin(phi) < R behind the Earth, i.e. phi < theta with cos(theta) = sqrt(r^2 - R^2)/r) lasts 2 asin(R/r)/n.
// Measured (Release, this commit): overlap max |nu - nu_numeric| = 2.7e-6 (1068 partial of 2000); penumbra
//   sweep largest step 1.37e-3, no reversal; durations (dt = 0.01 s) cylindrical 2112.24 s (closed form
//   2112.2 s), umbra 2103.45 s, shadow 2121.19 s, penumbra entry 8.87 s (2a/n = 8.9 s).
//   The brief's "few tens of s" of penumbra holds for high beta angles (oblique crossings); at beta = 0 the
//   geometry gives 2a/n = 8.9 s.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "adcs/eclipse.hpp"
#include "adcs/error.hpp"
#include "adcs/orbit.hpp"
#include "adcs/units.hpp"

using namespace adcs;

namespace {
const double R = eclipse::earth_radius;
const double Rs = eclipse::sun_radius;
const double D = 149597870700.0;  // m, 1 au (the Sun at 1 au along +x in these tests)
const Vec3 r_sun(D, 0.0, 0.0);

// Overlap area of two discs (radii a, b, centres c apart) by the midpoint rule on the chord integrand
// A = int 2 min(sqrt(a^2 - x^2), sqrt(b^2 - (x - c)^2)) dx over the Sun disc [-a, a] (Earth disc centred at c):
// independent of the lens formula of [1].
double overlap_numeric(double a, double b, double c, int n) {
  const double h = 2.0 * a / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = -a + (k + 0.5) * h;
    const double ya = std::sqrt(std::max(0.0, a * a - x * x));
    const double yb = std::sqrt(std::max(0.0, b * b - (x - c) * (x - c)));
    sum += 2.0 * std::min(ya, yb);
  }
  return sum * h;
}

// A circular orbit of radius r in the x-y plane (beta = 0: the Sun is in the orbit plane), angle u from +x.
Vec3 on_orbit(double r, double u) { return Vec3(r * std::cos(u), r * std::sin(u), 0.0); }
}  // namespace

TEST_CASE("eclipse model names", "[eclipse]") {
  for (EclipseModel m : {EclipseModel::none, EclipseModel::cylindrical, EclipseModel::conical}) {
    CHECK(eclipse_model_from_string(to_string(m)) == m);
  }
  CHECK(std::string(to_string(EclipseModel::conical)) == "conical");
  try {
    eclipse_model_from_string("conic");
    FAIL("no error for \"conic\"");
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("\"conic\"") != std::string::npos);
    CHECK(msg.find("none, cylindrical, conical") != std::string::npos);
  }
}

TEST_CASE("sunlit, umbra and bad inputs", "[eclipse]") {
  const double r = R + 750e3;
  for (EclipseModel m : {EclipseModel::none, EclipseModel::cylindrical, EclipseModel::conical}) {
    CHECK(shadow_function(m, Vec3(r, 0, 0), r_sun) == 1.0);  // sub-solar point
    CHECK(shadow_function(m, Vec3(0, r, 0), r_sun) == 1.0);  // over the terminator, 750 km up: sunlit
  }
  CHECK(shadow_function(EclipseModel::none, Vec3(-r, 0, 0), r_sun) == 1.0);
  CHECK(shadow_function(EclipseModel::cylindrical, Vec3(-r, 0, 0), r_sun) == 0.0);
  CHECK(shadow_function(EclipseModel::conical, Vec3(-r, 0, 0), r_sun) == 0.0);
  // Cylinder edge: behind the Earth, just inside / outside R of the axis.
  CHECK(shadow_function(EclipseModel::cylindrical, Vec3(-r, R - 1.0, 0), r_sun) == 0.0);
  CHECK(shadow_function(EclipseModel::cylindrical, Vec3(-r, R + 1.0, 0), r_sun) == 1.0);
  // Inside the Earth (b clamped to 90 deg): defined, in [0, 1], no NaN.
  const double inside = shadow_function(EclipseModel::conical, Vec3(0, 0.5 * R, 0), r_sun);
  CHECK(inside >= 0.0);
  CHECK(inside <= 1.0);
  const double nan = std::nan("");
  CHECK_THROWS_AS(shadow_function(EclipseModel::conical, Vec3(nan, 0, 0), r_sun), ConfigError);
  CHECK_THROWS_AS(shadow_function(EclipseModel::cylindrical, Vec3(r, 0, 0), Vec3(0, INFINITY, 0)), ConfigError);
  CHECK_THROWS_AS(shadow_function(EclipseModel::conical, Vec3::Zero(), r_sun), ConfigError);
  CHECK_THROWS_AS(shadow_function(EclipseModel::cylindrical, Vec3(r, 0, 0), Vec3::Zero()), ConfigError);
  CHECK_THROWS_AS(shadow_function(EclipseModel::conical, r_sun, r_sun), ConfigError);
}

TEST_CASE("annular branch beyond the umbra's apex", "[eclipse]") {
  // The umbra's apex is at R D / (Rs - R) = 1.38e9 m behind the Earth; at 3e9 m the Earth's disc (b = 2.1e-3
  // rad) is smaller than the Sun's (a = 4.6e-3 rad). Tolerance 1e-15: the same two asin in the closed form.
  const double rho = 3e9;
  const double a = std::asin(Rs / (D + rho));
  const double b = std::asin(R / rho);
  REQUIRE(b < a);
  CHECK(std::abs(shadow_function(EclipseModel::conical, Vec3(-rho, 0, 0), r_sun) - (1.0 - b * b / (a * a))) <=
        1e-15);
  // Off the axis, still annular (separation ~ (a - b)/2 < a - b): the same closed form with that point's own
  // a and b (its distances differ by 1e-7 relative). Tolerance 1e-15 as above.
  const Vec3 r_off(-rho, 0.5 * (a - b) * rho, 0.0);
  const double a_off = std::asin(Rs / (r_sun - r_off).norm());
  const double b_off = std::asin(R / r_off.norm());
  CHECK(std::abs(shadow_function(EclipseModel::conical, r_off, r_sun) - (1.0 - b_off * b_off / (a_off * a_off))) <=
        1e-15);
  // The cylindrical model has no annulus: 0 on the axis at any distance.
  CHECK(shadow_function(EclipseModel::cylindrical, Vec3(-rho, 0, 0), r_sun) == 0.0);
}

TEST_CASE("circle-overlap area against numerical integration", "[eclipse]") {
  // 2000 seeded geometries: radius 6.7e6 .. 4.3e7 m (LEO to GEO) or 1.5e9 .. 5e9 m (beyond the umbra apex),
  // placed at an angle from the anti-Sun axis spread over [b - 2a, b + 2a] (all four cases, mostly partial).
  // The reference: nu = 1 - A_num / (pi a^2) with a, b, c computed here from their definitions [1] and A_num
  // the midpoint rule with n = 20000 strips. Its error is dominated by the square-root ends of the chords,
  // ~ (2/n)^1.5 of the disc = 1e-6; tolerance 5e-6 in nu (measured max: in the INFO line).
  std::mt19937_64 rng(20240521);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  int partial = 0;
  for (int k = 0; k < 2000; ++k) {
    const bool far = k % 10 == 0;
    const double rho = far ? 1.5e9 + 3.5e9 * unit(rng) : 6.7e6 + 3.63e7 * unit(rng);
    const double b0 = std::asin(R / rho), a0 = std::asin(Rs / D);
    const double phi = std::max(0.0, b0 - 2.0 * a0 + 4.0 * a0 * unit(rng));
    const double psi = units::two_pi * unit(rng);
    const Vec3 r_i = rho * Vec3(-std::cos(phi), std::sin(phi) * std::cos(psi), std::sin(phi) * std::sin(psi));
    const Vec3 d = r_sun - r_i;
    const double a = std::asin(Rs / d.norm());
    const double b = std::asin(R / r_i.norm());
    const double c = std::acos(std::clamp(-r_i.dot(d) / (r_i.norm() * d.norm()), -1.0, 1.0));
    const double nu_ref = 1.0 - overlap_numeric(a, b, c, 20000) / (units::pi * a * a);
    const double nu = shadow_function(EclipseModel::conical, r_i, r_sun);
    if (nu > 0.0 && nu < 1.0) ++partial;
    worst = std::max(worst, std::abs(nu - nu_ref));
  }
  INFO("max |nu - nu_numeric| = " << worst << ", " << partial << " partial of 2000");
  CHECK(worst <= 5e-6);
  CHECK(partial > 1000);
}

TEST_CASE("continuous and monotone through a penumbra crossing", "[eclipse]") {
  // 750 km circular orbit, beta = 0: u from 90 deg (terminator) to 270 deg in 1e-5 rad steps. The penumbra
  // is crossed in 2a = 9.3e-3 rad of u, so nu's slope is at most ~ 4 / (pi * 2a) = 137 per rad (the lens area's
  // steepest rate, at mid-crossing): a step changes nu by <= 1.4e-3; the bound 2e-3 would catch a jump at a case
  // boundary. Monotone: non-increasing to midnight (u = 180 deg), non-decreasing after (to 1e-12, rounding).
  const double r = R + 750e3;
  double prev = shadow_function(EclipseModel::conical, on_orbit(r, 0.5 * units::pi), r_sun);
  double worst_step = 0.0, worst_reversal = 0.0;
  int in_penumbra = 0;
  const int steps = static_cast<int>(units::pi / 1e-5);
  for (int k = 1; k <= steps; ++k) {
    const double u = 0.5 * units::pi + k * 1e-5;
    const double nu = shadow_function(EclipseModel::conical, on_orbit(r, u), r_sun);
    REQUIRE(std::isfinite(nu));
    REQUIRE(nu >= 0.0);
    REQUIRE(nu <= 1.0);
    worst_step = std::max(worst_step, std::abs(nu - prev));
    const double reversal = u < units::pi ? nu - prev : prev - nu;  // > 0: the wrong way
    worst_reversal = std::max(worst_reversal, reversal);
    if (nu > 0.0 && nu < 1.0) ++in_penumbra;
    prev = nu;
  }
  INFO("largest step " << worst_step << ", largest reversal " << worst_reversal << ", " << in_penumbra
                       << " penumbra samples");
  CHECK(worst_step <= 2e-3);
  CHECK(worst_reversal <= 1e-12);
  CHECK(in_penumbra > 1500);  // two crossings of ~930 samples each
}

TEST_CASE("shadow durations on a 750 km circular orbit, beta = 0", "[eclipse]") {
  // Sampled every dt = 0.01 s over one orbit (the time in a state is a count of samples, within dt). Expected
  // (header): with r = R + 750 km, n = sqrt(mu / r^3), a = asin(Rs / D), b = asin(R / r):
  //   cylindrical shadow        2 b / n  (cos(theta) = sqrt(r^2 - R^2) / r, theta = b)   = 2112.2 s (35.2 min)
  //   conical umbra (nu = 0)    2 (b - a) / n
  //   conical shadow (nu < 1)   2 (b + a) / n
  //   each penumbra crossing    2 a / n                                                  = 8.9 s
  // Tolerances: cylindrical 2 dt (sampling only: the model has no parallax); conical 2 dt + 2 delta / n, with
  // delta = r / D the Sun's parallax (lengthens the shadow by <= 0.09 s; cancels in the penumbra's width
  // except for its change across the crossing, 2e-3 s).
  const double r = R + 750e3;
  const double n = std::sqrt(earth::mu / (r * r * r));
  const double period = units::two_pi / n;
  const double a = std::asin(Rs / D), b = std::asin(R / r);
  const double dt = 0.01;
  const int samples = static_cast<int>(period / dt);
  int cyl = 0, umbra = 0, shadow = 0;
  double t_enter = -1.0, t_full = -1.0;  // first nu < 1, first nu = 0 (entering, u from 0)
  for (int k = 0; k < samples; ++k) {
    const double t = k * dt;
    const Vec3 r_i = on_orbit(r, n * t);
    if (shadow_function(EclipseModel::cylindrical, r_i, r_sun) == 0.0) ++cyl;
    const double nu = shadow_function(EclipseModel::conical, r_i, r_sun);
    if (nu < 1.0) {
      ++shadow;
      if (t_enter < 0) t_enter = t;
    }
    if (nu == 0.0) {
      ++umbra;
      if (t_full < 0) t_full = t;
    }
  }
  const double parallax = 2.0 * (r / D) / n;
  INFO("cylindrical " << cyl * dt << " s, umbra " << umbra * dt << " s, shadow " << shadow * dt
                      << " s, penumbra entry " << t_full - t_enter << " s");
  CHECK(std::abs(cyl * dt - 2.0 * b / n) <= 2 * dt);
  CHECK(std::abs(umbra * dt - 2.0 * (b - a) / n) <= 2 * dt + parallax);
  CHECK(std::abs(shadow * dt - 2.0 * (b + a) / n) <= 2 * dt + parallax);
  CHECK(std::abs((t_full - t_enter) - 2.0 * a / n) <= 2 * dt + 2e-3);
  CHECK(std::abs(2.0 * a / n - 8.9) <= 0.05);     // the number quoted above
  CHECK(std::abs(2.0 * b / n - 2112.2) <= 0.1);
}

TEST_CASE("the day side's shortcut gives the conical model's own value", "[eclipse]") {
  // shadow_function returns 1 without its angles where the Sun is at or beyond 90 deg from the Earth's centre
  // (r . (r_sun - r) >= 0), r > 1.001 R and the Sun farther than 100 R_sun. Against the model's own computation
  // written out here ([1]: the apparent radii a, b, the separation c; c >= a + b is no occultation): the
  // day-side ones of 200 000 seeded points from 1.0011 R to 20 R, half of them within 1e-6 of the r . d = 0 boundary, with the
  // Sun at 1 au and at 0.5 au: every one is c >= a + b and every value 1. With the Sun at 0.01 au (2 R_sun
  // away, 27 deg wide) some day-side points are occulted: there the function must not take the shortcut
  // (its value below 1, as the written-out model's c < a + b says).
  std::mt19937_64 gen(20261225);
  std::uniform_real_distribution<double> U(-1.0, 1.0), L(0.0, std::log(20.0 / 1.0011));
  long day = 0, wrong = 0, full_not_one = 0, near_occulted = 0, near_wrong = 0;
  for (const double sun_at : {D, 0.5 * D, 0.01 * D}) {
    const Vec3 rs(sun_at, 0.0, 0.0);
    const bool far = sun_at > 0.1 * D;
    for (int k = 0; k < 100000; ++k) {
      Vec3 u(U(gen), U(gen), U(gen));
      if (u.norm() < 1e-3) continue;
      u.normalize();
      const double r = 1.0011 * R * std::exp(L(gen));
      Vec3 x = r * u;
      if (k % 2) {  // onto the boundary r . (rs - r) = 0: the sphere on [0, rs] as diameter, then jitter it
        const Vec3 c = 0.5 * rs;
        x = c + (0.5 * rs.norm()) * (x - c).normalized();
        x *= 1.0 + 1e-6 * U(gen);
        if (!(x.norm() > 1.001 * R && x.norm() < 20 * R)) continue;
      }
      const Vec3 d = rs - x;
      if (!(x.dot(d) >= 0.0)) continue;
      const double a = std::asin(std::min(1.0, Rs / d.norm())), b = std::asin(std::min(1.0, R / x.norm()));
      const double c = std::atan2(x.cross(d).norm(), -x.dot(d));
      const double nu = shadow_function(EclipseModel::conical, x, rs);
      if (far) {
        ++day;
        if (!(c >= a + b)) ++full_not_one;
        if (nu != 1.0) ++wrong;
      } else if (!(c >= a + b)) {
        ++near_occulted;
        if (!(nu < 1.0)) ++near_wrong;
      }
    }
  }
  INFO(day << " day-side points with the Sun far, " << near_occulted << " occulted with it near");
  CHECK(day > 90000);  // about half of the 200 000 points fall on the day side
  CHECK(full_not_one == 0);
  CHECK(wrong == 0);
  CHECK(near_occulted > 100);
  CHECK(near_wrong == 0);
}
