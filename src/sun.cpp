// sun.cpp — the Sun's direction and distance from the Astronomical Almanac's low-precision formula.
//
// References:
//   [1] Vallado (2013), Alg. 29 (SUN, p. 279) and Ex. 5-1 (p. 280).
//   [2] The Astronomical Almanac, Section C (the Sun), low-precision formulas: 0.01 deg from 1950 to 2050.
// Conventions: T_UT1 is taken for T_TDB as [1] allows (the difference, ~69 s of solar motion = 0.0008 deg, is
//   below the formula's accuracy); the result is the mean-equator-of-date vector of [1], used as TEME.
#include "adcs/sun.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "adcs/error.hpp"
#include "adcs/remainder.hpp"
#include "adcs/units.hpp"
#include "small_rotation.hpp"

namespace adcs {

namespace {
// The Almanac's formula [1, Alg. 29] in four steps (so that a batch of dates can take each step for all of them
// before the next: sun_vectors_by_table); by_table: the sines of M, lambda and eps by table and turn
// (detail::sincos_by_table, M and lambda reduced to one turn first) rather than libm's.
struct AlmanacSteps {
  double T, lambda_M, M;          // Julian centuries from J2000.0; deg; rad (reduced to one turn by_table)
  double sM, cM;                  // of M
  double lambda_ecl, dist, eps;   // rad (reduced by_table), AU, rad
};

template <bool by_table>
inline void step_angles(const JulianDate& jd_utc, const char* name, AlmanacSteps& a) {
  using units::deg;
  if (!std::isfinite(jd_utc.day) || !std::isfinite(jd_utc.frac)) {
    throw ConfigError(std::string(name) + ": the Julian date is not finite");
  }
  // Julian centuries from J2000.0, from the two parts of the date (day - 2451545.0 is exact).
  a.T = ((jd_utc.day - 2451545.0) + jd_utc.frac) / 36525.0;
  a.lambda_M = 280.460 + 36000.771 * a.T;        // deg, mean longitude [1, Alg. 29]
  a.M = (357.5291092 + 35999.05034 * a.T) * deg;  // rad, mean anomaly
  if (by_table) a.M = fmod_exact(a.M, units::two_pi);
}

template <bool by_table>
inline void step_sin_M(AlmanacSteps& a) {
  if (by_table) {
    detail::sincos_by_table(a.M, a.sM, a.cM);
  } else {
    a.sM = std::sin(a.M);
    a.cM = std::cos(a.M);
  }
}

template <bool by_table>
inline void step_longitude(AlmanacSteps& a) {
  using units::deg;
  // sin 2M and cos 2M by the double-angle formulas from sin M and cos M (one libm call fewer; their terms are
  // below 0.02 deg and 1.4e-4 AU, so the formulas' roundings are below 1e-17 of the results)
  const double sM = a.sM, cM = a.cM;
  const double s2M = 2.0 * sM * cM, c2M = (cM - sM) * (cM + sM);
  a.lambda_ecl = (a.lambda_M + 1.914666471 * sM + 0.019994643 * s2M) * deg;  // rad, ecliptic longitude
  if (by_table) a.lambda_ecl = fmod_exact(a.lambda_ecl, units::two_pi);
  a.dist = 1.000140612 - 0.016708617 * cM - 0.000139589 * c2M;  // AU
  a.eps = (23.439291 - 0.0130042 * a.T) * deg;                  // rad, obliquity of the ecliptic
}

template <bool by_table>
inline SunVector step_vector(const AlmanacSteps& a) {
  // The ecliptic latitude of the Sun is taken as 0 [1]: the unit vector is exactly unit by construction.
  double cl, sl, ce, se;
  if (by_table) {
    detail::sincos_by_table(a.lambda_ecl, sl, cl);
    detail::sincos_by_table(a.eps, se, ce);
  } else {
    cl = std::cos(a.lambda_ecl);
    sl = std::sin(a.lambda_ecl);
    ce = std::cos(a.eps);
    se = std::sin(a.eps);
  }
  SunVector s;
  s.s_i = Vec3(cl, ce * sl, se * sl);
  s.s_i.normalize();  // removes the last-ulp excess of cos^2 + sin^2
  s.dist_au = a.dist;
  return s;
}

template <bool by_table>
SunVector almanac_sun(const JulianDate& jd_utc, const char* name) {
  AlmanacSteps a;
  step_angles<by_table>(jd_utc, name, a);
  step_sin_M<by_table>(a);
  step_longitude<by_table>(a);
  return step_vector<by_table>(a);
}
}  // namespace

SunVector sun_vector(const JulianDate& jd_utc) { return almanac_sun<false>(jd_utc, "sun_vector"); }

SunVector sun_vector_by_table(const JulianDate& jd_utc) {
  return almanac_sun<true>(jd_utc, "sun_vector_by_table");
}

void sun_vectors_by_table(const JulianDate* jd_utc, std::size_t n, SunVector* out) {
  constexpr std::size_t chunk = 16;
  for (std::size_t i0 = 0; i0 < n; i0 += chunk) {
    const std::size_t m = std::min(chunk, n - i0);
    AlmanacSteps a[chunk];
    for (std::size_t i = 0; i < m; ++i) step_angles<true>(jd_utc[i0 + i], "sun_vector_by_table", a[i]);
    for (std::size_t i = 0; i < m; ++i) step_sin_M<true>(a[i]);
    for (std::size_t i = 0; i < m; ++i) step_longitude<true>(a[i]);
    for (std::size_t i = 0; i < m; ++i) out[i0 + i] = step_vector<true>(a[i]);
  }
}

}  // namespace adcs
