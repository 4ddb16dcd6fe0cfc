// sun_search.cpp — SUN_SEARCH: turn at a constant rate about an axis perpendicular to +X, so that +X sweeps the
// sky, until a Sun sensor gives a Sun vector (modes.hpp). The rate loop and the unloading are the law's.
#include "mode_steps.hpp"

namespace adcs::modes {

Commands sun_search(const SunPointingController& law, const ModeParams& p, const SensorReadings& y,
                    const MomentumCommand* mm) {
  return law.track_rate(y, p.search_rate * p.search_axis, mm);
}

}  // namespace adcs::modes
