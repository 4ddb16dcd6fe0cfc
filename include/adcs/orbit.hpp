// orbit.hpp — two-body (Keplerian) orbit: Kepler's equation, anomalies, position and velocity in TEME.
//
// References: [1] Vallado (2013) Alg. 2 (KepEqtnE, p. 65), Eq. 2-9..2-14 (anomalies), Alg. 9 (RV2COE),
//   Alg. 10 (COE2RV, p. 118);
//   [2] the assignment (two-body propagator, nu/2 and E/2 in the same quadrant).
// Conventions: elements in SI (m, rad); t in seconds since the elements' epoch; frame i = TEME.
#pragma once
#include "adcs/types.hpp"

namespace adcs {

namespace earth {
inline constexpr double mu = 3.986004418e14;  // m^3/s^2, WGS84 GM (as SatelliteToolbox.jl's two-body propagator)
}

enum class AnomalyKind { mean, true_anomaly };

struct KeplerElements {
  double a = 7000e3;   // m, semi-major axis
  double e = 0;        // eccentricity, 0 <= e < 1
  double i = 0;        // rad, inclination
  double raan = 0;     // rad, right ascension of the ascending node
  double argp = 0;     // rad, argument of perigee
  double anomaly = 0;  // rad, the initial anomaly (mean or true, per `kind`)
  AnomalyKind kind = AnomalyKind::mean;
};

struct OrbitState {
  Vec3 r_i;   // m
  Vec3 v_i;   // m/s
  double nu;  // rad, true anomaly in [0, 2 pi)
  double M;   // rad, mean anomaly in [0, 2 pi)
  double E;   // rad, eccentric anomaly in [0, 2 pi)
};

/// Solves M = E - e sin E by Newton with a safe start (converges for 0 <= e < 1, any M). Returns E in [0, 2 pi).
/// Throws ConfigError if e is outside [0, 1) or M is not finite. The conversions below return [0, 2 pi).
double solve_kepler(double M, double e);
/// solve_kepler(M[i], e) into E[i], i < n (solve_kepler is this of one anomaly), and, where the pointers are
/// given, sin E[i] and cos E[i] as the iteration carried them (within a few ulp of libm's of E[i]).
void solve_kepler_many(const double* M, std::size_t n, double e, double* E, double* sin_E = nullptr,
                       double* cos_E = nullptr);
double true_from_eccentric(double E, double e);
double eccentric_from_true(double nu, double e);
double mean_from_eccentric(double E, double e);

/// Osculating elements of an elliptic orbit from r_i [m], v_i [m/s] ([1, Alg. 9], RV2COE), anomaly = TRUE anomaly
/// (kind = true_anomaly), all angles in [0, 2 pi). Special cases: e < 1e-11 -> argp = 0 and the anomaly is the
/// argument of latitude; i < 1e-11 rad (or > pi - 1e-11) -> raan = 0 and argp is measured from the X axis.
/// Throws ConfigError if r, v are not finite, r x v = 0, or the orbit is not elliptic (energy >= 0).
KeplerElements kepler_from_rv(const Vec3& r_i, const Vec3& v_i, double mu = earth::mu);

class TwoBodyOrbit {
 public:
  /// Validates the elements (throws ConfigError naming the element and the allowed range).
  explicit TwoBodyOrbit(const KeplerElements& el);
  OrbitState at(double t) const;  // t in s since the epoch (finite, else ConfigError)
  /// at(t[i]) into out[i], i < n (at is this of one time): each step for the n samples side by side. Without
  /// `true_anomaly`, nu is not computed (NaN; it is true_from_eccentric(E, e)).
  void at_many(const double* t, std::size_t n, OrbitState* out, bool true_anomaly = true) const;
  double mean_motion() const { return n_; }  // rad/s
  double period() const;                     // s
  const KeplerElements& elements() const { return el_; }

 private:
  KeplerElements el_;
  double n_ = 0;    // rad/s
  double M0_ = 0;   // rad, mean anomaly at t = 0
  Mat3 D_i_pqw_;    // perifocal -> TEME
  double k_ = 0;    // m/s, sqrt(mu / p), p = a (1 - e^2): the perifocal velocity's scale
  double q_ = 1;    // sqrt(1 - e^2)
  double b_ = 0;    // m, semi-minor axis a sqrt(1 - e^2)
};

}  // namespace adcs
