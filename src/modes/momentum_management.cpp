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

#include "adcs/units.hpp"
#include "mode_steps.hpp"

namespace adcs::modes {

namespace {
// Weight of the excesses against the total momentum: at an excess of 3 N m s its part of grad f is 30 N m s
// against |H| <= 22 N m s, so the bang-bang signs follow the excess where b lets them.
constexpr double priority = 10;
constexpr double pi = units::pi;
constexpr double roll_band = units::deg_to_rad(10);  // rad: the roll rate is proportional below this error, saturated above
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
  // The roll, about the Sun line, with +X on the Sun's side (s_x > 0): when H_perp is more than one wheel may
  // hold (|H_perp| > c), it turns the body until the body Y-Z part of H lies on the nearest diagonal of the Y and
  // Z wheels (psi = atan2(H_z, H_y) at 45 deg + k 90 deg). With +X on the Sun a body turning at +w about +X sees
  // psi change at -w, so w = roll_rate sat(delta / roll_band), delta = psi - psi*; off the Sun the same rule
  // still turns psi toward psi* while s_x dominates (dpsi = -dphi (s_x - H_x (s_y H_y + s_z H_z) / (H_y^2 +
  // H_z^2))), and rolling during the slews that follow an eclipse is what lets the wheels hold the Sun at the
  // start of the next arc (gated at 10 deg, realistic4000 acquired 1500 s later). Otherwise (any roll holds H)
  // the roll serves the coils: b x grad f, whose components' magnitudes sum to the unloading rate per A m^2 of
  // saturated coil, goes on the Y-Z diagonal too (|v_x| + sqrt(2) |v_perp| at best). No hysteresis at c: a band
  // down to 0.9 c kept the roll on the wheels longer and delayed the unloading (4 of 12 seeds above 800 RPM at
  // 6 h, against 0 of 12). The roll rate comes on top of the law's saturated slew rate.
  if (pointing && p.roll_rate > 0 && s.x() > 0) {  // +X on the Sun's side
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
