// sun.cpp — the Sun's direction and distance from the Astronomical Almanac's low-precision formula.
//
// References:
//   [1] Vallado (2013), Alg. 29 (SUN, p. 279) and Ex. 5-1 (p. 280).
//   [2] The Astronomical Almanac, Section C (the Sun), low-precision formulas: 0.01 deg from 1950 to 2050.
// Conventions: T_UT1 is taken for T_TDB as [1] allows (the difference, ~69 s of solar motion = 0.0008 deg, is
//   below the formula's accuracy); the result is the mean-equator-of-date vector of [1], used as TEME.
#include "adcs/sun.hpp"

#include <cmath>

#include "adcs/error.hpp"
#include "adcs/units.hpp"

namespace adcs {

SunVector sun_vector(const JulianDate& jd_utc) {
  using units::deg;
  if (!std::isfinite(jd_utc.day) || !std::isfinite(jd_utc.frac)) {
    throw ConfigError("sun_vector: the Julian date is not finite");
  }
  // Julian centuries from J2000.0, from the two parts of the date (day - 2451545.0 is exact).
  const double T = ((jd_utc.day - 2451545.0) + jd_utc.frac) / 36525.0;
  const double lambda_M = 280.460 + 36000.771 * T;        // deg, mean longitude [1, Alg. 29]
  const double M = (357.5291092 + 35999.05034 * T) * deg;  // rad, mean anomaly
  // sin 2M and cos 2M by the double-angle formulas from sin M and cos M (one libm call fewer; their terms are
  // below 0.02 deg and 1.4e-4 AU, so the formulas' roundings are below 1e-17 of the results)
  const double sM = std::sin(M), cM = std::cos(M);
  const double s2M = 2.0 * sM * cM, c2M = (cM - sM) * (cM + sM);
  const double lambda_ecl = (lambda_M + 1.914666471 * sM + 0.019994643 * s2M) * deg;  // rad, ecliptic longitude
  const double dist = 1.000140612 - 0.016708617 * cM - 0.000139589 * c2M;  // AU
  const double eps = (23.439291 - 0.0130042 * T) * deg;  // rad, obliquity of the ecliptic
  // The ecliptic latitude of the Sun is taken as 0 [1]: the unit vector is exactly unit by construction.
  const double cl = std::cos(lambda_ecl), sl = std::sin(lambda_ecl);
  SunVector s;
  s.s_i = Vec3(cl, std::cos(eps) * sl, std::sin(eps) * sl);
  s.s_i.normalize();  // removes the last-ulp excess of cos^2 + sin^2
  s.dist_au = dist;
  return s;
}

}  // namespace adcs
