// mode_steps.hpp — one function per flight-software mode (src/modes/<mode>.cpp), called by the moded flight
// software (flight_software.cpp) in the mode the manager chose. Private to the library. Readings in, commands out.
#pragma once
#include "adcs/bdot.hpp"
#include "adcs/controller.hpp"
#include "adcs/modes.hpp"

namespace adcs::modes {

/// The software's Sun vector: the last measurement (low-passed), propagated with the gyro when none comes.
struct SunEstimate {
  bool have = false;
  Vec3 s_b = Vec3::UnitX();
  /// A measurement at t: taken (first one), or low-passed with time constant tau over dt.
  void measure(const Vec3& s_meas_b, double dt, double tau);
  /// No measurement: a fixed inertial direction turns by -w over dt (exact for the rate held; w the mean of the
  /// two gyro readings), ds_b/dt = -w x s_b.
  void propagate(const Vec3& w_mean, double dt);
};

/// The momentum management of modes.hpp (src/modes/momentum_management.cpp): the momentum the coils unload (the
/// total, its excesses over what pointing can hold first) and, when `pointing`, the roll about the Sun line.
MomentumCommand manage_momentum(const ModeParams& p, const WheelParams& w, const SensorReadings& y,
                                const SunEstimate& est, bool pointing);

// mm: the momentum management's command (null: the assignment's unloading, no roll)
Commands detumble(Bdot& bdot, const SensorReadings& y);
Commands detumble_with_wheels(const SunPointingController& law, const SensorReadings& y,
                              const MomentumCommand* mm = nullptr);
/// The wheel-friction feed-forward of modes.hpp on commands `c` (the tachometer speeds y.Omega_rw), limits again.
Commands add_friction_feedforward(Commands c, const ModeParams& p, const WheelParams& w, const SensorReadings& y);
Commands sun_search(const SunPointingController& law, const ModeParams& p, const SensorReadings& y,
                    const MomentumCommand* mm = nullptr);
Commands sun_pointing(const SunPointingController& law, const ModeParams& p, SunEstimate& est, double dt,
                      const SensorReadings& y, const MomentumCommand* mm = nullptr);
Commands eclipse(const SunPointingController& law, SunEstimate& est, const Vec3& w_mean, double dt,
                 const SensorReadings& y, const MomentumCommand* mm = nullptr);

}  // namespace adcs::modes
