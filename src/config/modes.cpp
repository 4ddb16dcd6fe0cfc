// modes.cpp — the config section "modes" (the flight software's modes, modes.hpp) and the run's "seed"; keys,
// units, ranges and defaults as in the JSON Schema (tests/test_schema.cpp checks the agreement).
#include "adcs/units.hpp"
#include "config/sections.hpp"

namespace adcs::config_detail {

void read_modes(ObjectReader& o, Scenario& sc) {
  ModeParams& m = sc.modes;
  m.enabled = o.boolean("enabled", false);
  m.initial = mode_from_string(
      o.string("initial_mode", std::string("sun_pointing"), {"detumble", "sun_search", "sun_pointing", "eclipse"}));
  m.detumble_exit_rate = units::deg_to_rad(o.number("detumble_exit_rate_deg_s", 0, 10, "deg/s in (0, 10]", 0.5, true));
  m.detumble_enter_rate = units::deg_to_rad(o.number("detumble_enter_rate_deg_s", 0, 20, "deg/s in (0, 20]", 2.0, true));
  m.dwell = o.number("dwell_s", 0, 3600, "s in [0, 3600]", 60.0);
  m.confirm = o.number("confirm_s", 0, 600, "s in [0, 600]", 1.0);
  m.min_dwell = o.number("min_dwell_s", 0, 3600, "s in [0, 3600]", 10.0);
  m.search_rate = units::deg_to_rad(o.number("search_rate_deg_s", 0, 10, "deg/s in (0, 10]", 0.5, true));
  const Vec3 z = Vec3::UnitZ();
  m.search_axis = o.vec3("search_axis", -1, 1, "a unit vector perpendicular to +X", &z);
  m.sun_filter_tau = o.number("sun_filter_tau_s", 0, 600, "s in [0, 600]", 0.0);
  m.detumble_wheels = o.boolean("detumble_wheels", false);
  m.friction_ff_coulomb = o.number("friction_ff_coulomb_Nm", 0, 1, "N m in [0, 1]", 0.0);
  m.friction_ff_viscous = o.number("friction_ff_viscous_Nms_rad", 0, 1, "N m s/rad in [0, 1]", 0.0);
  m.friction_ff_smoothing = units::rpm_to_rad_s(o.number("friction_ff_smoothing_rpm", 0, 1000, "RPM in (0, 1000]", 10.0, true));
  m.bdot_gain = o.number("bdot_gain_Nms", 0, 1e12, "N m s in [0, 1e12] (0: Avanzini & Giulietti's rule)", 0.0);
  m.momentum_management = o.boolean("momentum_management", false);
  m.momentum_margin = o.number("momentum_margin", 0, 1, "1 in (0, 1]", 0.8, true);
  m.roll_rate = units::deg_to_rad(o.number("roll_rate_deg_s", 0, 1, "deg/s in [0, 1]", 0.1));
  o.finish();
  if (m.detumble_enter_rate <= m.detumble_exit_rate)
    throw ConfigError("modes.detumble_enter_rate_deg_s: " + show_num(units::rad_to_deg(m.detumble_enter_rate)) +
                      " is not allowed; must exceed modes.detumble_exit_rate_deg_s " +
                      show_num(units::rad_to_deg(m.detumble_exit_rate)) + " (the hysteresis)");
  if (!(std::fabs(m.search_axis.norm() - 1) < 1e-9 && std::fabs(m.search_axis.x()) < 1e-9))
    throw ConfigError("modes.search_axis: [" + show_num(m.search_axis.x()) + ", " + show_num(m.search_axis.y()) + ", " +
                      show_num(m.search_axis.z()) + "] is not allowed; must be a unit vector perpendicular to +X");
}

}  // namespace adcs::config_detail
