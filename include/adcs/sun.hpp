// sun.hpp — the Sun's direction in the inertial frame (Astronomical Almanac low-precision formula).
//
// References: [1] Vallado (2013) Alg. 29 (SUN, p. 279) and Ex. 5-1; [2] The Astronomical Almanac (low-precision
//   formulae for the Sun, accuracy 0.01 deg, 1950-2050).
// Conventions: input UTC (UT1 = UTC, and TDB ~ UT1 as in [1]); the vector is in the mean-equator-of-date frame of
//   [1], taken as TEME (the difference is below the formula's accuracy).
#pragma once
#include <cstddef>

#include "adcs/time.hpp"
#include "adcs/types.hpp"

namespace adcs {

struct SunVector {
  Vec3 s_i;        // unit vector, Earth -> Sun, inertial
  double dist_au;  // Earth-Sun distance, AU
  Vec3 r_au() const { return s_i * dist_au; }
};

SunVector sun_vector(const JulianDate& jd_utc);
/// The same formula with the sines and cosines of its three angles by table and turn (small_rotation.hpp's
/// sincos_by_table; M and lambda reduced to one turn first), a third of sun_vector's cost: the moving Sun of the
/// environment at every sample. Its direction is within 2e-13 rad of sun_vector's over 1950-2050 and its
/// distance within 2e-15 relative (test_sun): a few ulps of lambda (~300 rad then, ulp 5.7e-14), flipped by the
/// ~1e-14 the table and the reduction by the double nearest 2 pi move sin M by; the bound grows with |T| (a
/// review measured 2.5e-13 rad in 2100-2105, 1e-12 in 2500).
/// sun_vector stays libm's: the Sun fixed at the epoch (the assignment's) keeps its bits.
SunVector sun_vector_by_table(const JulianDate& jd_utc);
/// out[i] = sun_vector_by_table(jd_utc[i]), i < n, bit for bit, each step of the formula for several dates side
/// by side (their chains of divisions and table turns overlap).
void sun_vectors_by_table(const JulianDate* jd_utc, std::size_t n, SunVector* out);

}  // namespace adcs
