// modes.hpp — the flight software's modes and the manager that switches between them (STYLE.md step 3: modes
// live in the flight software, which sees only the sensor readings).
//
// References: [1] Avanzini & Giulietti (2012), JGCD 35(4) (B-dot detumbling, bdot.hpp); [2] Markley & Crassidis
//   (2014) Sec. 7.2 (pointing), Sec. 3.1 (propagating a direction with the gyro); [3] the environment and hardware
//   issues of sunsim (the modes' definitions).
// Modes (the integers are the CSV's `mode` column: `# modes = 0:DETUMBLE 1:SUN_SEARCH 2:SUN_POINTING 3:ECLIPSE`):
//   DETUMBLE      B-dot on the coils, wheels idle, until |w| stays below detumble_exit_rate for `dwell`; or, with
//                 detumble_wheels, a momentum-exchange detumble: the wheels take the body's rate (the law's rate
//                 loop toward w = 0, within their torque and speed limits) while the coils unload the wheels (the
//                 law's unloading): the body stops as soon as its momentum fits in the wheels, and the coils then
//                 work on a body at rest, whose field turns slowly (issue 11: 0.9 orbit instead of 3.5);
//   SUN_SEARCH    in light but with no Sun vector: turn at search_rate about search_axis (perpendicular to +X)
//                 on the wheels, unloading on, until a Sun vector is valid for `confirm`;
//   SUN_POINTING  the assignment's law on the measured Sun vector, low-passed with time constant sun_filter_tau,
//                 the gyro's rate in the rate loop;
//   ECLIPSE       no light: hold on the last measured Sun vector propagated with the gyro (it drifts with the
//                 gyro's bias: |b| t over the eclipse), unloading on; back to pointing when a Sun vector is valid
//                 for `confirm`.
// Wheel friction feed-forward (friction_ff_*): in every mode that drives the wheels, the software adds its model
//   of the bearing friction at the tachometer's speed to the wheel torque command (wheel_model.hpp's form,
//   f = c tanh(Omega / Omega_s) + b Omega), so that the body feels the torque the law asked for; the limits are
//   applied again after it. Without it the Coulomb torque (2 mN m per wheel) is a body disturbance that the
//   proportional law holds against with an offset of about sqrt(3) c / kp (0.66 deg for the realistic wheel).
// Momentum management (momentum_management, src/modes/momentum_management.cpp): the coils unload the software's
//   total momentum H = J w + J_rw Omega (not only the wheels'), and first what keeps +X from being held on the Sun
//   with the body at rest: H.s beyond c = momentum_margin J_rw Omega_max (the X wheel), |H_perp| beyond sqrt(2) c
//   (the Y and Z wheels along their diagonal); while pointing (SUN_POINTING, ECLIPSE) the body rolls about the Sun
//   line at up to roll_rate to put H_perp on the diagonal of the Y-Z wheels when it exceeds c.
// Transitions: a condition must hold for its persistence (confirm for the Sun, dwell for the rate), and a mode is
//   kept at least min_dwell before it may be left; the rate thresholds have hysteresis (enter above
//   detumble_enter_rate, leave below detumble_exit_rate). Every transition is recorded with its time and reason.
#pragma once
#include <string>
#include <vector>

#include "adcs/types.hpp"

namespace adcs {

enum class Mode : int { detumble = 0, sun_search = 1, sun_pointing = 2, eclipse = 3 };
inline constexpr const char* mode_legend = "0:DETUMBLE 1:SUN_SEARCH 2:SUN_POINTING 3:ECLIPSE";
const char* to_string(Mode m);                       // "DETUMBLE", ...
Mode mode_from_string(const std::string& name);      // "detumble", ... ; ConfigError listing the choices

struct ModeParams {
  bool enabled = false;                 // modes.enabled: off = the assignment's law alone (controller.hpp)
  Mode initial = Mode::sun_pointing;    // modes.initial_mode
  double detumble_exit_rate = 0.5 * 3.14159265358979323846 / 180;   // rad/s, |w| below it for dwell: detumbled
  double detumble_enter_rate = 2.0 * 3.14159265358979323846 / 180;  // rad/s, |w| above it for dwell: detumble again
  double dwell = 60;                    // s, how long a rate condition must hold
  double confirm = 1;                   // s, how long a Sun condition must hold
  double min_dwell = 10;                // s, the least time in a mode
  double search_rate = 0.5 * 3.14159265358979323846 / 180;  // rad/s, the Sun search's turn rate
  Vec3 search_axis = Vec3::UnitZ();     // unit, perpendicular to +X
  double sun_filter_tau = 0;            // s, low-pass of the measured Sun vector in SUN_POINTING (0: none)
  bool detumble_wheels = false;         // modes.detumble_wheels: DETUMBLE with the wheels (momentum exchange)
  double friction_ff_coulomb = 0;       // N m, modes.friction_ff_coulomb_Nm: the software's Coulomb friction (0: none)
  double friction_ff_viscous = 0;       // N m s/rad, modes.friction_ff_viscous_Nms_rad
  double friction_ff_smoothing = 10 * 2 * 3.14159265358979323846 / 60;  // rad/s, modes.friction_ff_smoothing_rpm
  double bdot_gain = 0;                 // N m s, the B-dot gain k_w of bdot.hpp (0: its gain rule, resolved by the run)
  bool momentum_management = false;     // modes.momentum_management: unload the total momentum, pointing's excess first
  double momentum_margin = 0.8;         // 1, modes.momentum_margin: the share of one wheel's capacity pointing may use
  double roll_rate = 0.1 * 3.14159265358979323846 / 180;  // rad/s, modes.roll_rate_deg_s: the roll about the Sun line (0: none)
  Mat3 inertia = Mat3::Zero();          // kg m^2, the software's inertia (the spacecraft's: resolved by the run)
  bool friction_ff() const { return friction_ff_coulomb > 0 || friction_ff_viscous > 0; }
  void validate() const;                // ConfigError naming the key path
};

struct ModeTransition {
  double t;          // s
  Mode from, to;
  std::string why;   // e.g. "|w| < 0.5 deg/s for 60 s"
};

/// What the manager decides from: the readings' summary (never the truth).
struct ModeInputs {
  double t;         // s
  double rate;      // rad/s, |w| measured by the gyro
  bool sun_valid;   // a Sun vector is measured
  bool sun_light;   // some Sun sensor sees light
};

/// The state machine of the modes (pure logic: no physics).
class ModeManager {
 public:
  explicit ModeManager(const ModeParams& p);
  /// The mode for this step (after any transition the inputs call for).
  Mode update(const ModeInputs& in);
  Mode mode() const { return mode_; }
  const std::vector<ModeTransition>& transitions() const { return log_; }

 private:
  bool held(double& since, bool cond, double t, double need) const;
  void go(Mode to, double t, const std::string& why);
  ModeParams p_;
  Mode mode_;
  double entered_ = 0;  // s, when the present mode began
  double slow_since_ = -1, fast_since_ = -1, valid_since_ = -1, dark_since_ = -1, lost_since_ = -1;
  std::vector<ModeTransition> log_;
};

}  // namespace adcs
