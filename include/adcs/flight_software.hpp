// flight_software.hpp — the moded flight software (modes.hpp): a mode manager and one function per mode
// (src/modes/), behind the AttitudeController interface. Readings in, commands out; never the true state.
//
// References: modes.hpp (the modes and their transitions), controller.hpp (the pointing law), bdot.hpp (B-dot).
// Conventions: the Sun estimate is updated on every valid measurement whatever the mode, and propagated with the
//   gyro when there is none, so that ECLIPSE always holds on the latest Sun seen.
#pragma once
#include <memory>
#include <vector>

#include "adcs/bdot.hpp"
#include "adcs/controller.hpp"
#include "adcs/modes.hpp"

namespace adcs {
namespace modes {
struct SunEstimate;
}

class ModedFlightSoftware final : public AttitudeController {
 public:
  ModedFlightSoftware(const ModeParams& p, const ControllerParams& c, const WheelParams& w, const MtqParams& m);
  ~ModedFlightSoftware() override;
  Commands step(const SensorReadings& y) override;
  int mode() const override { return static_cast<int>(manager_.mode()); }
  const std::vector<ModeTransition>& transitions() const { return manager_.transitions(); }

 private:
  Commands fly(const SensorReadings& y);  // the present mode's commands
  ModeParams p_;
  WheelParams w_;
  ModeManager manager_;
  SunPointingController law_;
  Bdot bdot_;
  std::unique_ptr<modes::SunEstimate> est_;  // the Sun estimate (src/modes/mode_steps.hpp)
  Vec3 w_prev_ = Vec3::Zero();
  double t_prev_ = 0;
  bool first_ = true;
};

}  // namespace adcs
