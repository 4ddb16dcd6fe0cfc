// mode_manager.cpp — the transitions between the flight-software modes (see modes.hpp).
#include <cmath>
#include <cstdio>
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
  if (!(momentum_margin > 0 && momentum_margin <= 1)) bad("modes.momentum_margin", momentum_margin, "must be in (0, 1]");
  if (!(roll_rate >= 0 && std::isfinite(roll_rate))) bad("modes.roll_rate_deg_s", units::rad_to_deg(roll_rate), "must be >= 0");
  if (momentum_management && !(inertia.determinant() > 0))
    throw ConfigError("modes.momentum_management: needs the software's inertia (ModeParams::inertia, which a run "
                      "sets from spacecraft.inertia_kg_m2)");
  if (!(friction_ff_smoothing > 0 && std::isfinite(friction_ff_smoothing)))
    bad("modes.friction_ff_smoothing_rpm", units::rad_s_to_rpm(friction_ff_smoothing), "must be > 0");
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
  // The reasons are formatted only on a transition (an ostringstream per step cost ~1 800 instructions).
  const auto g3 = [](double v) {  // what an ostream at precision 3 writes: %.3g
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return std::string(b);
  };
  switch (mode_) {
    case Mode::detumble:
      if (slow) {
        go(in.sun_valid ? Mode::sun_pointing : in.sun_light ? Mode::sun_search : Mode::eclipse, t,
           "|w| < " + g3(units::rad_to_deg(p_.detumble_exit_rate)) + " deg/s for " + g3(p_.dwell) + " s");
      }
      break;
    case Mode::sun_search:
    case Mode::sun_pointing:
    case Mode::eclipse:
      if (fast) {
        go(Mode::detumble, t, "|w| > " + g3(units::rad_to_deg(p_.detumble_enter_rate)) + " deg/s for " + g3(p_.dwell) + " s");
      } else if (mode_ != Mode::sun_pointing && valid) {
        go(Mode::sun_pointing, t, "Sun vector valid for " + g3(p_.confirm) + " s");
      } else if (mode_ != Mode::eclipse && dark) {
        go(Mode::eclipse, t, "no light on any Sun sensor for " + g3(p_.confirm) + " s");
      } else if (mode_ != Mode::sun_search && lost) {
        go(Mode::sun_search, t, "light but no Sun vector for " + g3(10 * p_.confirm) + " s");
      }
      break;
  }
  return mode_;
}

}  // namespace adcs
