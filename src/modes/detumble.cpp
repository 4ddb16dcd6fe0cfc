// detumble.cpp — DETUMBLE (modes.hpp): B-dot on the coils (bdot.hpp) with the wheels idle; or the
// momentum-exchange detumble: the wheels take the body's rate, the coils unload them.
#include "mode_steps.hpp"

namespace adcs::modes {

Commands detumble(Bdot& bdot, const SensorReadings& y) {
  Commands out;
  out.point_err = -1;
  out.m_mtq_b = bdot.step(y.b_b, y.t);
  out.tau_mtq_b = mtq_torque(out.m_mtq_b, y.b_b);
  out.tau_rw_b = Vec3::Zero();  // the wheels coast: the coils alone remove the body's momentum
  return out;
}

Commands detumble_with_wheels(const SunPointingController& law, const SensorReadings& y, const MomentumCommand* mm) {
  return law.track_rate(y, Vec3::Zero(), mm);  // u = -kd w on the wheels; the coils unload J_rw Omega
}

}  // namespace adcs::modes
