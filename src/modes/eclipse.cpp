// eclipse.cpp — ECLIPSE: hold the attitude on the last measured Sun vector propagated with the gyro and keep
// unloading (modes.hpp). With a real gyro the estimate drifts by the bias: |b| t (e.g. 1 deg/h over a 35-min
// eclipse: 0.6 deg); with none seen yet it damps the rate.
#include "mode_steps.hpp"

namespace adcs::modes {

Commands eclipse(const SunPointingController& law, SunEstimate& est, const Vec3& w_mean, double dt,
                 const SensorReadings& y, const MomentumCommand* mm) {
  if (!est.have) return law.track_rate(y, Vec3::Zero(), mm);
  est.propagate(w_mean, dt);
  SensorReadings z = y;
  z.s_b = est.s_b;
  z.sun_valid = true;
  return law.compute(z, mm);
}

}  // namespace adcs::modes
