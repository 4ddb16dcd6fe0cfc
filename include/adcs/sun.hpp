// sun.hpp — the Sun's direction in the inertial frame (Astronomical Almanac low-precision formula).
//
// References: [1] Vallado (2013) Alg. 29 (SUN, p. 279) and Ex. 5-1; [2] The Astronomical Almanac (low-precision
//   formulae for the Sun, accuracy 0.01 deg, 1950-2050).
// Conventions: input UTC (UT1 = UTC, and TDB ~ UT1 as in [1]); the vector is in the mean-equator-of-date frame of
//   [1], taken as TEME (the difference is below the formula's accuracy).
#pragma once
#include "adcs/time.hpp"
#include "adcs/types.hpp"

namespace adcs {

struct SunVector {
  Vec3 s_i;        // unit vector, Earth -> Sun, inertial
  double dist_au;  // Earth-Sun distance, AU
  Vec3 r_au() const { return s_i * dist_au; }
};

SunVector sun_vector(const JulianDate& jd_utc);

}  // namespace adcs
