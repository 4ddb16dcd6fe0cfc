// flight_software.cpp — the moded flight software: the manager picks the mode, the mode's function flies it
// (see flight_software.hpp, modes.hpp).
#include "adcs/flight_software.hpp"

#include "modes/mode_steps.hpp"

namespace adcs {

ModedFlightSoftware::ModedFlightSoftware(const ModeParams& p, const ControllerParams& c, const WheelParams& w,
                                         const MtqParams& m)
    : p_(p), w_(w), manager_(p), law_(c, w, m), bdot_(BdotParams{p.bdot_gain, m.m_max}), est_(std::make_unique<modes::SunEstimate>()) {}

ModedFlightSoftware::~ModedFlightSoftware() = default;

Commands ModedFlightSoftware::step(const SensorReadings& y) {
  Commands c = fly(y);
  // the wheels idle in the coils-only DETUMBLE: nothing to compensate there
  if (manager_.mode() == Mode::detumble && !p_.detumble_wheels) return c;
  return modes::add_friction_feedforward(c, p_, w_, y);
}

Commands ModedFlightSoftware::fly(const SensorReadings& y) {
  const double dt = first_ ? 0.0 : y.t - t_prev_;
  const Vec3 w_mean = 0.5 * (w_prev_ + y.w_b_bi);
  first_ = false;
  t_prev_ = y.t;
  w_prev_ = y.w_b_bi;
  const Mode before = manager_.mode();
  const Mode m = manager_.update({y.t, y.w_b_bi.norm(), y.sun_valid, y.sun_light});
  if (m == Mode::detumble && before != Mode::detumble) bdot_.reset();  // no derivative across the gap
  // the momentum management (off: null, the assignment's unloading); it uses the Sun estimate of the last step
  // (0.1 s old: immaterial for the momentum, which the coils change over minutes)
  MomentumCommand mm_cmd;
  const MomentumCommand* mm = nullptr;
  if (p_.momentum_management) {
    mm_cmd = modes::manage_momentum(p_, w_, y, *est_, m == Mode::sun_pointing || m == Mode::eclipse);
    mm = &mm_cmd;
  }
  switch (m) {
    case Mode::detumble:
      if (y.sun_valid) est_->measure(y.s_b, dt, 0); else if (est_->have) est_->propagate(w_mean, dt);
      return p_.detumble_wheels ? modes::detumble_with_wheels(law_, y, mm) : modes::detumble(bdot_, y);
    case Mode::sun_search:
      if (y.sun_valid) est_->measure(y.s_b, dt, 0); else if (est_->have) est_->propagate(w_mean, dt);
      return modes::sun_search(law_, p_, y, mm);
    case Mode::sun_pointing:
      if (!y.sun_valid) return modes::eclipse(law_, *est_, w_mean, dt, y, mm);  // until the manager confirms a loss
      return modes::sun_pointing(law_, p_, *est_, dt, y, mm);
    case Mode::eclipse:
      if (y.sun_valid) {  // until the manager confirms the Sun: take it, keep holding
        est_->measure(y.s_b, dt, 0);
        SensorReadings z = y;
        z.s_b = est_->s_b;
        return law_.compute(z, mm);
      }
      return modes::eclipse(law_, *est_, w_mean, dt, y, mm);
  }
  return law_.compute(y);
}

}  // namespace adcs
