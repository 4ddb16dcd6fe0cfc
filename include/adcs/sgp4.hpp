// sgp4.hpp — the SGP4/SDP4 analytical propagator of NORAD element sets (TLE), and a fit of a TLE to a state.
//
// References:
//   [1] Hoots, F. R. & Roehrich, R. L. (1980). Spacetrack Report No. 3, "Models for Propagation of NORAD Element
//       Sets": SGP4 (near Earth, period < 225 min) and SDP4 (deep space: lunar-solar perturbations and the 12 h
//       and 24 h geopotential resonances).
//   [2] Vallado, D. A., Crawford, P., Hujsak, R. & Kelso, T. S. (2006). "Revisiting Spacetrack Report #3",
//       AIAA 2006-6753: the corrected, merged theory and its structure (initl, sgp4init, dscom, dpper, dsinit,
//       dspace, sgp4), WGS-72 constants, operation mode 'i' ("improved": IAU-82 GMST, no forced quadrant of the
//       Lyddane node), the error codes, and the verification set used by the tests.
//   [3] Vallado (2013), Fundamentals of Astrodynamics and Applications, 4th ed., Alg. 9 (RV2COE) for fit_tle's
//       start; Eq. 3-47 (IAU-82 GMST, the polynomial time.hpp also uses) as [2]'s gstime evaluates it.
// Conventions:
//   * Times: tsince in minutes (at_minutes) or seconds (at) from the TLE epoch. Output in TEME [2], SI (m, m/s).
//   * Constants: WGS-72 (mu = 398600.8 km^3/s^2, R = 6378.135 km, J2 = 0.001082616, J3 = -0.00000253881,
//     J4 = -0.00000165597) [2]; operation mode 'i'. The GMST at epoch inside SDP4 is the IAU-82 formula of the
//     epoch's single-double JD, as the reference computes it (not time.hpp's jd_to_gmst).
//   * Errors [2]: 1 mean eccentricity outside [-0.001, 1) or mean semi-major axis < 0.95 Earth radii, 2 mean
//     motion <= 0, 3 perturbed eccentricity outside [0, 1], 4 semi-latus rectum < 0, 5 (unused since 2006:
//     epoch elements sub-orbital), 6 satellite decayed (radius < 1 Earth radius; the state is still returned).
//     For 1-4 the state is not computed (NaN).
//   * Purity: at_minutes is a const function of its argument only. The deep-space resonance integrator of [2]
//     keeps (atime, xni, xli) between calls; here it is restarted from the epoch at every call, which gives
//     bit-for-bit the reference's result whatever the order of calls (its 720-min steps always start at 0, so
//     the state at step k is the same however it was reached). Cost: |tsince| / 720 min integrator steps per
//     call (none for near-Earth orbits, 2 for a day). Objects are immutable after construction, so separate
//     or shared objects may be used from several threads.
#pragma once
#include <memory>
#include <string>

#include "adcs/time.hpp"
#include "adcs/tle.hpp"
#include "adcs/types.hpp"

namespace adcs {

struct Sgp4State {
  int error = 0;  // the codes of [2] above, 0 = ok
  Vec3 r_i;       // m, TEME
  Vec3 v_i;       // m/s, TEME
};

/// One line per error code 1..6 (and 0), e.g. 6 -> "satellite has decayed (radius below 1 Earth radius)".
const char* sgp4_error_message(int code);

namespace sgp4_detail {
struct Record;  // the initialised model (sgp4.cpp)
}

class Sgp4 {
 public:
  /// sgp4init of [2] (WGS-72, opsmode 'i') and the evaluation at t = 0 it ends with; an error found there is
  /// kept (init_error()). Codes 1-4 at t = 0 mean unusable elements: every call then returns that code and NaN;
  /// code 6 (below the surface at epoch) does not stop later calls. Throws ConfigError if the elements are not
  /// finite, the mean motion is not > 0 or the eccentricity is outside [0, 1).
  explicit Sgp4(const Tle& tle);
  /// The state tsince_min minutes after the TLE epoch [2, sgp4]. Pure (see above).
  Sgp4State at_minutes(double tsince_min) const;
  Sgp4State at(double tsince_s) const { return at_minutes(tsince_s / 60.0); }
  /// at_minutes(tsince_min[i]) into out[i], i < n, the same bits: the instants side by side (the environment's
  /// blocks). Near Earth, whole groups of 16 instants are propagated in SIMD lanes where the CPU has AVX-512F (8
  /// lanes) or AVX2 with FMA (4), each lane with the scalar statements' operations; the lanes' instants (8 or 4)
  /// that leave the lanes' common path (a large Newton step or correction, an error code but 6) are propagated
  /// instant by instant instead.
  void at_many_minutes(const double* tsince_min, std::size_t n, Sgp4State* out) const;
  /// The same with the lanes forced (tests and benchmarks): 0 none (the instants side by side in scalars), 4
  /// (AVX2 + FMA) or 8 (AVX-512F); -1 the default's choice. Returns how many groups of 16 went wholly through
  /// the lanes. Throws ConfigError for another value or lanes this CPU lacks.
  std::size_t at_many_minutes(const double* tsince_min, std::size_t n, Sgp4State* out, int lanes) const;
  /// The lanes at_many_minutes uses on this CPU: 8, 4 or 0.
  static int lanes_chosen();
  int init_error() const { return init_error_; }
  const Tle& tle() const { return tle_; }
  bool deep_space() const;  // period >= 225 min: SDP4

 private:
  Tle tle_;
  std::shared_ptr<const sgp4_detail::Record> rec_;  // immutable after construction
  int init_error_ = 0;
};

/// Mean elements whose SGP4 state at the TLE epoch reproduces the osculating TEME state (r_i [m], v_i [m/s]).
/// The TLE epoch is epoch_utc rounded to the format's 1e-8 day (at most 0.432 ms away); the target is carried to
/// that instant by a Taylor step with the two-body + J2 acceleration (error below 1e-9 m, 1e-8 m/s). Start: the
/// osculating elements ([3, Alg. 9], WGS-72 mu); then Newton passes on the non-singular set (n, e cos w, e sin w, i, node,
/// M + w) with a finite-difference Jacobian of the SGP4 state at t = 0, until |dr| < 1 mm and |dv| < 1e-6 m/s.
/// ndot = nddot = 0, element number 999, revolution number 0, ephemeris type 0. The returned Tle holds the
/// unrounded doubles (format_tle rounds them to the text's digits: see the tests for what that costs).
/// Throws ConfigError for a non-finite or non-elliptic state or a bad catalogue number, NumericalError if the
/// iteration does not converge in 30 passes or SGP4 reports an error on the way.
Tle fit_tle(const Vec3& r_i, const Vec3& v_i, const JulianDate& epoch_utc, double bstar, int catalog_number,
            const std::string& name = "", const std::string& intl_designator = "", char classification = 'U');

}  // namespace adcs
