// momentum_management.cpp — the flight software's momentum management (modes.hpp): which momentum the coils
// unload, and the roll about the Sun line that spreads the momentum across the wheels while pointing.
//
// Holding +X on the Sun with the body at rest, the wheels must hold the whole momentum H in body axes: the X wheel
// H.s (s the Sun line), the Y and Z wheels the part across it, H_perp, which a roll about the Sun line turns at
// will. With c the share of one wheel's capacity the software allows itself (margin x J_rw Omega_max), pointing is
// possible when |H.s| <= c and |H_perp| <= sqrt(2) c (H_perp on a diagonal of the Y-Z wheels). The coils' torque
// m x b reduces a function f(H) at the rate m . (b x grad f): with every coil saturated, the sign of each
// component of b x grad f (the assignment's law does this for f = |J_rw Omega|^2 / 2). Here
//   grad f = H + w (|H.s| - c)+ sign(H.s) s + w (|H_perp| - sqrt(2) c)+ H_perp / |H_perp|,   w = 10,
// i.e. the total momentum (body and wheels, J w + J_rw Omega: during a detumble the body holds much of it), with
// the excesses that prevent pointing removed first. Without a Sun estimate, grad f = H.
#include <cmath>

#include "mode_steps.hpp"

namespace adcs::modes {

namespace {
constexpr double priority = 10;  // weight of the excesses over the total momentum (any value >> 1 orders them)
constexpr double pi = 3.14159265358979323846;
constexpr double roll_band = 10 * pi / 180;  // rad: the roll rate is proportional below this error, saturated above
}  // namespace

MomentumCommand manage_momentum(const ModeParams& p, const WheelParams& w, const SensorReadings& y,
                                const SunEstimate& est, bool pointing) {
  MomentumCommand mm;
  const Vec3 H = p.inertia * y.w_b_bi + w.J_rw * y.Omega_rw;  // N m s, the software's estimate
  mm.h_unload_b = H;
  // Pointing, the law's torque gains the gyroscopic term w x H (J dw/dt = u - w x H): without it a roll at
  // 0.1 deg/s with 6 N m s across it is a 0.01-N m torque the proportional loop holds with a 2-deg offset.
  if (pointing) mm.u_extra_b = y.w_b_bi.cross(H);
  if (!est.have) return mm;
  const double c = p.momentum_margin * w.J_rw * w.Omega_max;
  const Vec3& s = est.s_b;
  const double hs = H.dot(s);
  const Vec3 hp = H - hs * s;
  const double hp_n = hp.norm();
  if (std::fabs(hs) > c) mm.h_unload_b += priority * (std::fabs(hs) - c) * std::copysign(1.0, hs) * s;
  if (hp_n > std::sqrt(2.0) * c) mm.h_unload_b += priority * (hp_n - std::sqrt(2.0) * c) / hp_n * hp;
  // The roll: when H_perp is more than one wheel may hold, turn about the Sun line until the body Y-Z part of H
  // lies on the nearest diagonal (psi = atan2(H_z, H_y) at 45 deg + k 90 deg). A body turning at +w about +X
  // sees psi change at -w, so w = roll_rate sat(delta / roll_band), delta = psi - psi*.
  // Otherwise (any roll holds H) the roll serves the coils: b x grad f, whose components' magnitudes sum to the
  // unloading rate per A m^2 of saturated coil, is put on the Y-Z diagonal too (|v_x| + sqrt(2) |v_perp| at best).
  if (pointing && p.roll_rate > 0) {
    const Vec3 v = hp_n > c ? H : Vec3(y.b_b.cross(mm.h_unload_b));
    if (std::hypot(v.y(), v.z()) > 0) {
      const double psi = std::atan2(v.z(), v.y());
      const double psi_star = (std::floor(psi / (pi / 2)) + 0.5) * (pi / 2);
      const double delta = psi - psi_star;  // in [-pi/4, pi/4]
      const double u = std::fmax(-1.0, std::fmin(1.0, delta / roll_band));
      mm.w_extra_b = p.roll_rate * u * s;
    }
  }
  return mm;
}

}  // namespace adcs::modes
