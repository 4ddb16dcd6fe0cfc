// sun_pointing.cpp — SUN_POINTING: the assignment's law (controller.hpp) on the measured Sun vector, low-passed
// (first order, time constant tau: s <- unit(s + dt / (tau + dt) (s_meas - s))), the gyro's rate in the rate
// loop (modes.hpp). Also the Sun estimate's update and propagation used by the other modes.
#include <cmath>

#include "mode_steps.hpp"

namespace adcs::modes {

void SunEstimate::measure(const Vec3& s_meas_b, double dt, double tau) {
  if (!have || tau <= 0) {
    s_b = s_meas_b;
  } else {
    const double a = dt / (tau + dt);
    s_b = (s_b + a * (s_meas_b - s_b)).normalized();
  }
  have = true;
}

void SunEstimate::propagate(const Vec3& w_mean, double dt) { s_b = propagate_direction_b(s_b, w_mean, dt); }

Commands sun_pointing(const SunPointingController& law, const ModeParams& p, SunEstimate& est, double dt,
                      const SensorReadings& y, const MomentumCommand* mm) {
  est.measure(y.s_b, dt, p.sun_filter_tau);
  SensorReadings z = y;
  z.s_b = est.s_b;
  return law.compute(z, mm);
}

}  // namespace adcs::modes
