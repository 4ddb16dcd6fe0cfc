// mode_manager.cpp — the transitions between the flight-software modes (see modes.hpp).
#include <cmath>
#include <sstream>

#include "adcs/error.hpp"
#include "adcs/modes.hpp"
#include "adcs/units.hpp"

namespace adcs {

const char* to_string(Mode m) {
  switch (m) {
    case Mode::detumble: return "DETUMBLE";
    case Mode::sun_search: return "SUN_SEARCH";
    case Mode::sun_pointing: return "SUN_POINTING";
    case Mode::eclipse: return "ECLIPSE";
  }
  return "?";
}

Mode mode_from_string(const std::string& name) {
  if (name == "detumble") return Mode::detumble;
  if (name == "sun_search") return Mode::sun_search;
  if (name == "sun_pointing") return Mode::sun_pointing;
  if (name == "eclipse") return Mode::eclipse;
  throw ConfigError("modes.initial_mode: \"" + name +
                    "\" is not allowed; one of \"detumble\", \"sun_search\", \"sun_pointing\", \"eclipse\"");
}

void ModeParams::validate() const {
  auto bad = [](const char* key, double v, const char* allowed) {
    std::ostringstream os;
    os << key << ": " << v << " is not allowed; " << allowed;
    throw ConfigError(os.str());
  };
  if (!(detumble_exit_rate > 0 && std::isfinite(detumble_exit_rate)))
    bad("modes.detumble_exit_rate_deg_s", units::rad_to_deg(detumble_exit_rate), "must be > 0");
  if (!(detumble_enter_rate > detumble_exit_rate && std::isfinite(detumble_enter_rate)))
    bad("modes.detumble_enter_rate_deg_s", units::rad_to_deg(detumble_enter_rate),
        "must exceed modes.detumble_exit_rate_deg_s (the hysteresis)");
  if (!(dwell >= 0 && std::isfinite(dwell))) bad("modes.dwell_s", dwell, "must be >= 0");
  if (!(confirm >= 0 && std::isfinite(confirm))) bad("modes.confirm_s", confirm, "must be >= 0");
  if (!(min_dwell >= 0 && std::isfinite(min_dwell))) bad("modes.min_dwell_s", min_dwell, "must be >= 0");
  if (!(search_rate > 0 && std::isfinite(search_rate)))
    bad("modes.search_rate_deg_s", units::rad_to_deg(search_rate), "must be > 0");
  if (!(std::fabs(search_axis.norm() - 1) < 1e-9 && std::fabs(search_axis.x()) < 1e-9))
    throw ConfigError("modes.search_axis: must be a unit vector perpendicular to +X (its x component 0)");
  if (!(sun_filter_tau >= 0 && std::isfinite(sun_filter_tau))) bad("modes.sun_filter_tau_s", sun_filter_tau, "must be >= 0");
  if (!(bdot_gain >= 0 && std::isfinite(bdot_gain))) bad("modes.bdot_gain_Nms", bdot_gain, "must be >= 0");
  if (!(friction_ff_coulomb >= 0 && std::isfinite(friction_ff_coulomb)))
    bad("modes.friction_ff_coulomb_Nm", friction_ff_coulomb, "must be >= 0");
  if (!(friction_ff_viscous >= 0 && std::isfinite(friction_ff_viscous)))
    bad("modes.friction_ff_viscous_Nms_rad", friction_ff_viscous, "must be >= 0");
  if (!(friction_ff_smoothing > 0 && std::isfinite(friction_ff_smoothing)))
    bad("modes.friction_ff_smoothing_rpm", friction_ff_smoothing * 60 / (2 * 3.14159265358979323846), "must be > 0");
}

ModeManager::ModeManager(const ModeParams& p) : p_(p), mode_(p.initial) { p_.validate(); }

bool ModeManager::held(double& since, bool cond, double t, double need) const {
  if (!cond) {
    since = -1;
    return false;
  }
  if (since < 0) since = t;
  return t - since >= need - 1e-9;
}

void ModeManager::go(Mode to, double t, const std::string& why) {
  log_.push_back({t, mode_, to, why});
  mode_ = to;
  entered_ = t;
  slow_since_ = fast_since_ = valid_since_ = dark_since_ = lost_since_ = -1;
}

Mode ModeManager::update(const ModeInputs& in) {
  const double t = in.t;
  const bool slow = held(slow_since_, in.rate < p_.detumble_exit_rate, t, p_.dwell);
  const bool fast = held(fast_since_, in.rate > p_.detumble_enter_rate, t, p_.dwell);
  const bool valid = held(valid_since_, in.sun_valid, t, p_.confirm);
  const bool dark = held(dark_since_, !in.sun_light, t, p_.confirm);
  const bool lost = held(lost_since_, in.sun_light && !in.sun_valid, t, 10 * p_.confirm);
  if (t - entered_ < p_.min_dwell - 1e-9 && !log_.empty()) return mode_;
  std::ostringstream why;
  why.precision(3);
  switch (mode_) {
    case Mode::detumble:
      if (slow) {
        why << "|w| < " << units::rad_to_deg(p_.detumble_exit_rate) << " deg/s for " << p_.dwell << " s";
        go(in.sun_valid ? Mode::sun_pointing : in.sun_light ? Mode::sun_search : Mode::eclipse, t, why.str());
      }
      break;
    case Mode::sun_search:
    case Mode::sun_pointing:
    case Mode::eclipse:
      if (fast) {
        why << "|w| > " << units::rad_to_deg(p_.detumble_enter_rate) << " deg/s for " << p_.dwell << " s";
        go(Mode::detumble, t, why.str());
      } else if (mode_ != Mode::sun_pointing && valid) {
        why << "Sun vector valid for " << p_.confirm << " s";
        go(Mode::sun_pointing, t, why.str());
      } else if (mode_ != Mode::eclipse && dark) {
        why << "no light on any Sun sensor for " << p_.confirm << " s";
        go(Mode::eclipse, t, why.str());
      } else if (mode_ != Mode::sun_search && lost) {
        why << "light but no Sun vector for " << 10 * p_.confirm << " s";
        go(Mode::sun_search, t, why.str());
      }
      break;
  }
  return mode_;
}

}  // namespace adcs
