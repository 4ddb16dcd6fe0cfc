// eclipse.cpp — the Earth's shadow function: cylindrical and conical (Montenbruck & Gill 2000, Sec. 3.4.2).
//
// References: see eclipse.hpp ([1] Montenbruck & Gill 2000, Sec. 3.4.2; [2] Vallado 2013, Ch. 5).
// Cost: a few norms and cross products, two asin and one atan2 (conical; none on the day side, where the value is
//   1 for certain), plus two acos and one sqrt in the penumbra only; no allocation. bench/bench_eclipse.cpp
//   (Release, shared 2-core machine, before the day side's shortcut): none 2 ns, cylindrical 12 ns, conical
//   31 ns over a 750 km orbit and 72 ns in the penumbra: 27 ms per simulated day at 0.1 s.
#include "adcs/eclipse.hpp"

#include <algorithm>
#include <cmath>

#include "adcs/error.hpp"
#include "adcs/units.hpp"

namespace adcs {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

/// The conical model's nu from the apparent radii a (Sun), b (Earth) and separation c, rad [1]. Assumes
/// a, b in (0, pi/2], c in [0, pi].
double conical_nu(double a, double b, double c) {
  if (c >= a + b) return 1.0;  // no occultation
  if (c <= b - a) return 0.0;  // total
  if (c <= a - b) return 1.0 - (b * b) / (a * a);  // annular
  // Partial: |a - b| < c < a + b, so c > 0. The chord's foot x from the Sun disc's centre and its half-length y;
  // the clamps only absorb rounding at the case boundaries, where the formula tends to 0 or pi a^2 [1].
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y = std::sqrt(std::max(0.0, a * a - x * x));
  const double A = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) +
                   b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
  return std::clamp(1.0 - A / (units::pi * a * a), 0.0, 1.0);
}

}  // namespace

EclipseModel eclipse_model_from_string(const std::string& text) {
  if (text == "none") return EclipseModel::none;
  if (text == "cylindrical") return EclipseModel::cylindrical;
  if (text == "conical") return EclipseModel::conical;
  throw ConfigError("eclipse model \"" + text + "\" is not one of: none, cylindrical, conical");
}

const char* to_string(EclipseModel m) {
  switch (m) {
    case EclipseModel::none:
      return "none";
    case EclipseModel::cylindrical:
      return "cylindrical";
    case EclipseModel::conical:
      return "conical";
  }
  return "unknown";  // not reached: every enumerator is handled above
}

double shadow_function(EclipseModel m, const Vec3& r_i, const Vec3& r_sun_i) {
  if (m == EclipseModel::none) return 1.0;
  if (!finite(r_i) || !finite(r_sun_i)) {
    throw ConfigError("shadow_function: the satellite or Sun position is not finite");
  }
  const double r = r_i.norm();
  if (!(r > 0.0)) throw ConfigError("shadow_function: the satellite is at the Earth's centre (r_i = 0)");
  if (m == EclipseModel::cylindrical) {
    const double r_sun = r_sun_i.norm();
    if (!(r_sun > 0.0)) throw ConfigError("shadow_function: the Sun is at the Earth's centre (r_sun_i = 0)");
    const Vec3 s_i = r_sun_i / r_sun;
    // Behind the Earth and within R_earth of the Earth-Sun line [1], [2].
    return (r_i.dot(s_i) < 0.0 && r_i.cross(s_i).norm() < eclipse::earth_radius) ? 0.0 : 1.0;
  }
  const Vec3 d = r_sun_i - r_i;  // satellite -> Sun
  const double dn = d.norm();
  if (!(dn > 0.0)) throw ConfigError("shadow_function: the satellite is at the Sun's centre (r_sun_i = r_i)");
  // The day side, without the angles: with the Sun at or beyond 90 deg from the Earth's centre (r_i . d >= 0,
  // so the separation c below, an atan2 of a negative or zero x, is >= pi/2 exactly) and both apparent radii
  // well inside that (the Earth's below 87.44 deg for r > 1.001 R_earth, the Sun's below 0.58 deg for
  // dn > 100 R_sun, 0.47 au: a + b < pi/2 - 0.034), conical_nu returns 1.0 for certain: the same value.
  if (r_i.dot(d) >= 0.0 && r > 1.001 * eclipse::earth_radius && dn > 100.0 * eclipse::sun_radius) return 1.0;
  const double a = std::asin(std::min(1.0, eclipse::sun_radius / dn));  // Sun's apparent radius [1]
  const double b = std::asin(std::min(1.0, eclipse::earth_radius / r));  // Earth's apparent radius [1]
  const double c = std::atan2(r_i.cross(d).norm(), -r_i.dot(d));          // separation [1], = acos(...)
  return conical_nu(a, b, c);
}

}  // namespace adcs
