// config.cpp — JSON run configuration: parsing, checking, conversion to SI, the resolved echo, the summary.
// The only file besides integrator.cpp that includes a third-party library (nlohmann-json), STYLE.md.
#include "adcs/config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "adcs/attitude.hpp"
#include "adcs/controller.hpp"
#include "adcs/error.hpp"
#include "adcs/geodesy.hpp"
#include "adcs/igrf.hpp"
#include "adcs/time.hpp"
#include "adcs/units.hpp"
#include "config/actuators.hpp"
#include "config/sections.hpp"

namespace adcs {
using nlohmann::json;

namespace {
using namespace config_detail;

constexpr int max_json_depth = 16;  // the config nests 3 levels; deeper is a mistake (and would recurse)

/// json::parse, refusing what a JSON parser would otherwise accept silently: a key given twice in one object
/// (one of the two values would be dropped) and nesting deeper than max_json_depth (ConfigError naming `origin`
/// and the key path). A syntax error or a number beyond a double's range throws json::exception.
json parse_strict(const std::string& text, const std::string& origin) {
  struct Level {
    std::string path;  // key path of this object or array
    std::set<std::string> keys;
    std::string key;   // the last key read (objects)
  };
  std::vector<Level> open;
  const json::parser_callback_t check = [&](int, json::parse_event_t ev, json& parsed) {
    switch (ev) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        std::string path;
        if (!open.empty()) {
          const Level& up = open.back();
          path = up.key.empty() ? up.path + "[]" : (up.path.empty() ? up.key : up.path + "." + up.key);
        }
        if (open.size() >= std::size_t(max_json_depth))
          throw ConfigError(origin + ": " + (path.empty() ? "the config" : path) + ": nested deeper than " +
                            std::to_string(max_json_depth) + " levels");
        open.push_back(Level{path, {}, {}});
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!open.empty()) open.pop_back();
        break;
      case json::parse_event_t::key: {
        Level& l = open.back();
        l.key = parsed.get<std::string>();
        if (!l.keys.insert(l.key).second)
          throw ConfigError(origin + ": " + printable(l.path.empty() ? l.key : l.path + "." + l.key) +
                            ": duplicate key (given twice in the same object; give it once)");
        break;
      }
      case json::parse_event_t::value:
        break;
    }
    return true;
  };
  return json::parse(text, check);
}

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string json_reason(const json::exception& e) {
  const std::string w = e.what();
  const auto close = w.find("] ");
  return w.rfind("[json.exception.", 0) == 0 && close != std::string::npos ? w.substr(close + 2) : w;
}

json parse_json(const std::string& text, const std::string& origin) {
  try {
    return parse_strict(text, origin);
  } catch (const json::exception& e) {
    throw ConfigError(origin + ": not valid JSON: " + json_reason(e));
  }
}

void apply_override(json& root, const std::string& assignment) {
  try {  // keys and values end up in the config, which is JSON: UTF-8 text only
    (void)json(assignment).dump();
  } catch (const json::exception&) {
    throw ConfigError("--set \"" + printable(assignment) + "\": not valid UTF-8 text");
  }
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set \"" + printable(assignment) +
                      "\": expected key.path=value, e.g. wheels.max_speed_rpm=6000");
  const std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  json value;
  try {
    value = parse_strict(text, "--set \"" + printable(assignment) + "\"");
  } catch (const json::out_of_range& e) {
    throw ConfigError("--set \"" + printable(assignment) + "\": " + json_reason(e));
  } catch (const json::exception&) {
    value = text;  // a bare word is a string
  }
  json* node = &root;
  std::size_t start = 0;
  for (;;) {
    const auto dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty())
      throw ConfigError("--set \"" + printable(assignment) + "\": empty key in the path \"" + printable(path) + "\"");
    if (!node->is_object())
      throw ConfigError("--set \"" + printable(assignment) + "\": \"" + printable(path) +
                        "\" goes through a non-object");
    if (dot == std::string::npos) {
      (*node)[key] = value;
      return;
    }
    node = &(*node)[key];
    if (node->is_null()) *node = json::object();
    start = dot + 1;
  }
}

/// Principal moments must satisfy the triangle inequalities of a real body: each <= the sum of the other two.
void check_inertia(const Mat3& J, const std::string& key) {
  const double scale = J.cwiseAbs().maxCoeff();
  for (int r = 0; r < 3; ++r)
    for (int c = r + 1; c < 3; ++c)
      if (std::fabs(J(r, c) - J(c, r)) > 1e-12 * scale)
        throw ConfigError(key + ": not symmetric (element [" + std::to_string(r) + "][" + std::to_string(c) +
                          "] = " + show_num(J(r, c)) + " but [" + std::to_string(c) + "][" + std::to_string(r) +
                          "] = " + show_num(J(c, r)) + ")");
  Eigen::SelfAdjointEigenSolver<Mat3> es(J);
  const Vec3 l = es.eigenvalues();
  if (!(l.minCoeff() > 0))
    throw ConfigError(key + ": not positive definite (principal moments " + show_num(l[0]) + ", " + show_num(l[1]) +
                      ", " + show_num(l[2]) + " kg m^2)");
  if (l[2] > l[0] + l[1] * (1 + 1e-12))
    throw ConfigError(key + ": not a physical body (principal moments " + show_num(l[0]) + ", " + show_num(l[1]) +
                      ", " + show_num(l[2]) + " kg m^2 break the triangle inequality: the largest must not exceed "
                      "the sum of the other two)");
}

}  // namespace

RunConfig parse_run_config(const std::string& text, const std::string& origin,
                           const std::vector<std::string>& overrides, const std::string& data_dir) {
  json root = parse_json(text, origin);
  if (!root.is_object())  // before the overrides, which would otherwise be blamed
    throw ConfigError(origin + ": the config: " + show(root) + " is not allowed; must be a JSON object");
  for (const auto& o : overrides) apply_override(root, o);
  RunConfig rc;
  Scenario& sc = rc.scenario;
  // A relative orbit.tle_file is read from the config file's folder (from the working folder for stdin).
  std::string config_dir;
  if (const auto slash = origin.find_last_of('/'); slash != std::string::npos) config_dir = origin.substr(0, slash);
  json resolved;
  try {
    ObjectReader top(root, "", resolved);
    std::string stem = origin;
    if (auto s = stem.find_last_of('/'); s != std::string::npos) stem = stem.substr(s + 1);
    if (auto d = stem.rfind(".json"); d != std::string::npos && d + 5 == stem.size()) stem = stem.substr(0, d);
    if (stem.empty() || stem == "-" || stem == "<stdin>") stem = "run";  // `sunsim run --config -`
    const bool named = top.has("name");
    sc.name = top.string("name", stem);
    // The outputs are <output_dir>/<name>.csv ...: a portable file name (POSIX portable character set).
    const bool portable = !sc.name.empty() && sc.name.size() <= 100 && sc.name[0] != '.' && sc.name[0] != '-' &&
                          sc.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                    "0123456789._-") == std::string::npos;
    if (!portable)
      throw ConfigError("name: \"" + printable(sc.name.size() > 60 ? sc.name.substr(0, 57) + "..." : sc.name) +
                        "\"" +
                        (named ? "" : " (taken from the file name)") +
                        " is not allowed; must be 1 to 100 of A-Z a-z 0-9 . _ - (a portable file name), not "
                        "starting with '.' or '-'" + (named ? "" : "; set \"name\" in the config"));
    const std::string epoch = top.string("epoch_utc", nullptr);
    try {
      sc.epoch_utc = parse_utc(epoch);
    } catch (const ConfigError& e) {
      throw ConfigError(std::string("epoch_utc: ") + e.what());
    }
    sc.duration = top.number("duration_s", 0, 366 * 86400.0, "seconds in (0, 31622400] (366 days)", 86400.0, true);
    const double rate = top.number("control_rate_hz", 0.1, 1000, "Hz in [0.1, 1000]", 10.0);
    sc.control_dt = 1.0 / rate;
    sc.output_dt = top.number("output_interval_s", 0, 86400, "seconds in (0, 86400], a whole multiple of the control period", 1.0, true);
    sc.env_interval = top.number("environment_interval_s", 0, 5, "seconds in [0, 5], 0 or a whole multiple of the control period that divides duration_s", 0.0);
    rc.output_dir = top.string("output_dir", std::string("out"));
    if (rc.output_dir.empty()) ObjectReader::fail("output_dir", json(""), "must name a folder (default \"out\")");

    {
      ObjectReader o = top.object("orbit");
      read_orbit(o, sc, config_dir);
    }
    {
      ObjectReader o = top.object("attitude");
      sc.attitude0.yaw = units::deg_to_rad(o.number("yaw_deg", -360, 360, "degrees in [-360, 360]"));
      sc.attitude0.pitch = units::deg_to_rad(o.number("pitch_deg", -90, 90, "degrees in [-90, 90]"));
      sc.attitude0.roll = units::deg_to_rad(o.number("roll_deg", -360, 360, "degrees in [-360, 360]"));
      sc.w0_b_bi = o.vec3("w_b_bi_rad_s", -1, 1, "rad/s, each in [-1, 1]");
      o.finish();
    }
    {
      ObjectReader o = top.object("spacecraft");
      sc.J_b = o.mat3("inertia_kg_m2", 1e9, "kg m^2, symmetric positive definite, each |element| <= 1e9");
      check_inertia(sc.J_b, "spacecraft.inertia_kg_m2");
      o.finish();
    }
    {
      ObjectReader o = top.object("wheels");
      sc.wheels.J_rw = o.number("rotor_inertia_kg_m2", 0, 10, "kg m^2 in (0, 10]", nullptr, true);
      sc.wheels.tau_max = o.number("max_torque_Nm", 0, 10, "N m in (0, 10]", nullptr, true);
      const double rpm = o.number("max_speed_rpm", 0, 100000, "RPM in (0, 100000]", nullptr, true);
      sc.wheels.Omega_max = units::rpm_to_rad_s(rpm);
      const Vec3 zero = Vec3::Zero();
      sc.Omega0_rw = o.vec3("initial_speed_rpm", -rpm, rpm, "RPM, each within +-max_speed_rpm", &zero) * units::rpm;
      {
        ObjectReader r = o.object("imperfections", true);
        read_wheel_imperfections(r, sc.wheel_imperfections);
      }
      o.finish();
      const double min_moment = Eigen::SelfAdjointEigenSolver<Mat3>(sc.J_b).eigenvalues().minCoeff();
      if (!(sc.wheels.J_rw < min_moment))
        throw ConfigError("wheels.rotor_inertia_kg_m2: " + show_num(sc.wheels.J_rw) +
                          " is not allowed; must be smaller than the spacecraft's smallest principal moment " +
                          show_num(min_moment) + " kg m^2 (the rotors are part of the body)");
    }
    {
      ObjectReader o = top.object("magnetorquers");
      sc.mtq.m_max = o.number("max_dipole_Am2", 0, 1e4, "A m^2 in (0, 10000]", nullptr, true);
      sc.mtq.b_avg = units::nT_to_T(o.number("b_avg_nT", 0, 1e6, "nT in (0, 1e6]", nullptr, true));
      sc.mtq.k_mtr = o.number("k_mtr_1_s", -10, 10, "1/s in [-10, 10] (negative unloads the wheels)");
      sc.controller.unloading = o.boolean("enabled", true);
      {
        ObjectReader r = o.object("imperfections", true);
        read_coil_imperfections(r, sc.coil_imperfections);
      }
      o.finish();
    }
    {
      ObjectReader o = top.object("controller");
      sc.controller.kp = o.number("kp_Nm_rad", 0, 1e3, "N m/rad in (0, 1000]", nullptr, true);
      sc.controller.kd = o.number("kd_Nms_rad", 0, 1e5, "N m s/rad in (0, 1e5]", nullptr, true);
      sc.controller.w_max = o.number("max_rate_rad_s", 0, 1, "rad/s in (0, 1]", nullptr, true);
      sc.controller.compensate_mtq = o.boolean("compensate_mtq", true);
      o.finish();
    }
    {
      ObjectReader o = top.object("igrf", true);
      const std::string model = o.string("model", std::string("igrf13"), {"igrf13", "igrf14"});
      rc.igrf_coeffs = data_dir + "/" + model + "coeffs.txt";
      if (o.has("coeffs_file")) rc.igrf_coeffs = o.string("coeffs_file", nullptr);
      o.finish();
    }
    {
      ObjectReader o = top.object("integrator", true);
      IntegratorSettings& is = sc.integrator;
      is.method = integrator_method_from_string(
          o.string("method", std::string("rk4"), {"cvode_adams", "cvode_bdf", "arkode_erk", "arkode_rk4", "rk4"}));
      is.rtol = o.number("rtol", 1e-15, 1e-2, "in [1e-15, 1e-2]", 1e-10);
      is.atol = o.number("atol", 0, 1, "in (0, 1]", 1e-12, true);
      is.rk4_step = o.number("rk4_step_s", 0, 10, "seconds in (0, 10]", 0.1, true);
      const double max_steps = o.number("max_steps", 10, 1e9, "an integer in [10, 1e9]", 100000);
      if (max_steps != std::floor(max_steps))
        ObjectReader::fail("integrator.max_steps", json(max_steps), "an integer in [10, 1e9]");
      is.max_steps = static_cast<long>(max_steps);
      o.finish();
    }
    {
      ObjectReader o = top.object("sun", true);
      read_sun(o, sc);
    }
    {
      ObjectReader o = top.object("eclipse", true);
      read_eclipse(o, sc);
    }
    {
      ObjectReader o = top.object("disturbances", true);
      read_disturbances(o, sc);
    }
    {
      ObjectReader o = top.object("sensors", true);
      read_sensors(o, sc.sensors);
    }
    {
      ObjectReader o = top.object("modes", true);
      read_modes(o, sc);
    }
    {
      const double seed = top.number("seed", 0, 9007199254740992.0, "an integer in [0, 2^53]", 1.0);
      if (seed != std::floor(seed)) ObjectReader::fail("seed", json(seed), "an integer in [0, 2^53]");
      sc.seed = static_cast<std::uint64_t>(seed);
    }
    top.finish();
  } catch (const ConfigError& e) {
    throw ConfigError(origin + ": " + e.what());
  }
  // Consistency of the time grid.
  const double ratio = sc.output_dt / sc.control_dt;
  if (std::fabs(ratio - std::round(ratio)) > 1e-6 || ratio < 1 - 1e-9)
    throw ConfigError(origin + ": output_interval_s: " + show_num(sc.output_dt) +
                      " is not allowed; must be a whole multiple (>= 1) of the control period " +
                      show_num(sc.control_dt) + " s (1 / control_rate_hz)");
  if (sc.env_interval > 0) {
    const double r = sc.env_interval / sc.control_dt, q = sc.duration / sc.env_interval;
    if (std::fabs(r - std::round(r)) > 1e-6 || r < 1 - 1e-9 || std::fabs(q - std::round(q)) > 1e-6)
      throw ConfigError(origin + ": environment_interval_s: " + show_num(sc.env_interval) +
                        " is not allowed; must be 0 or a whole multiple (>= 1) of the control period " +
                        show_num(sc.control_dt) + " s that divides duration_s " + show_num(sc.duration) + " s");
  }
  const double steps = sc.duration / sc.control_dt;
  if (steps < 1 - 1e-9)
    throw ConfigError(origin + ": duration_s: " + show_num(sc.duration) +
                      " is not allowed; must be at least one control period " + show_num(sc.control_dt) + " s");
  if (std::fabs(steps - std::round(steps)) > 1e-6)
    throw ConfigError(origin + ": duration_s: " + show_num(sc.duration) +
                      " is not allowed; must be a whole multiple of the control period " + show_num(sc.control_dt) + " s");
  rc.resolved_json = resolved.dump(2) + "\n";
  return rc;
}

RunConfig load_run_config(const std::string& path, const std::vector<std::string>& overrides,
                          const std::string& data_dir) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open the config file \"" + path + "\"");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_run_config(ss.str(), path, overrides, data_dir);
}

namespace {

/// The metrics whose -1 means "never happened" (metrics.hpp).
constexpr const char* never_metrics[] = {
    "t_acq_1deg_s", "t_acq_0p1deg_s", "t_first_0p01deg_s", "max_point_err_after_acq_deg",
    "max_point_err_hold_deg", "wheel_rpm_norm_6h", "wheel_rpm_norm_max_after_6h", "wheel_rpm_norm_12h", "t_acq_1deg_sunlit_s",
    "t_acq_0p1deg_sunlit_s", "t_first_0p1deg_sunlit_s", "max_point_err_sunlit_deg"};

json summary_json(const Summary& s, const Scenario& sc) {
  auto deg = [](double rad) { return rad < 0 ? -1.0 : units::rad_to_deg(rad); };
  auto rpm = [](double w) { return w < 0 ? -1.0 : units::rad_s_to_rpm(w); };
  json j;
  j["name"] = sc.name;
  j["t_acq_1deg_s"] = s.t_acq_1deg;
  j["t_acq_0p1deg_s"] = s.t_acq_0p1deg;
  j["t_first_0p01deg_s"] = s.t_first_0p01deg;
  j["max_point_err_after_acq_deg"] = deg(s.max_point_err_after_acq);
  j["max_point_err_hold_deg"] = deg(s.max_point_err_hold);
  j["final_point_err_deg"] = deg(s.final_point_err);
  j["max_wheel_rpm"] = rpm(s.max_wheel_speed);
  j["wheel_limit_rpm"] = rpm(sc.wheels.Omega_max);
  j["max_wheel_overshoot_rpm"] = rpm(s.max_speed_overshoot);
  j["wheel_rpm_norm_6h"] = rpm(s.wheel_speed_norm_6h);
  j["wheel_rpm_norm_12h"] = rpm(s.wheel_speed_norm_12h);
  j["wheel_rpm_norm_max_after_6h"] = rpm(s.wheel_speed_norm_max_after_6h);
  j["wheel_rpm_norm_end"] = rpm(s.wheel_speed_norm_end);
  j["wheel_saturated_s"] = s.wheel_saturated_time;
  j["max_wheel_torque_Nm"] = s.max_wheel_torque;
  j["wheel_torque_limit_Nm"] = sc.wheels.tau_max;
  j["max_dipole_Am2"] = s.max_dipole;
  j["dipole_limit_Am2"] = sc.mtq.m_max;
  j["h_rw_norm_end_Nms"] = s.h_rw_norm_end;
  j["initial_momentum_Nms"] = (sc.J_b * sc.w0_b_bi + sc.wheels.J_rw * sc.Omega0_rw).norm();  // |H| at t = 0
  // the angle between +X and the Sun at t = 0: the initial attitude's D_b_i (through its quaternion, as the run
  // starts) applied to the Sun at the epoch (0 for a summary without a Sun vector)
  const Vec3 s0_i(s.sun_i[0], s.sun_i[1], s.sun_i[2]);
  const Vec3 s0_b = dcm_from_quat(quat_from_euler_zyx(sc.attitude0)) * s0_i;
  j["initial_sun_angle_deg"] = units::rad_to_deg(pointing_error(s0_i.norm() > 0 ? s0_b.normalized() : Vec3::UnitX()));
  j["wheel_capacity_Nms"] = sc.wheels.J_rw * sc.wheels.Omega_max;  // what one wheel holds at its limit
  j["max_quat_norm_error"] = s.max_quat_norm_error;
  j["s_i"] = {s.sun_i[0], s.sun_i[1], s.sun_i[2]};
  j["shadow_s"] = s.shadow_time;
  j["umbra_s"] = s.umbra_time;
  j["eclipses"] = s.eclipses;
  j["min_sun_fraction"] = s.min_sun_fraction;
  j["t_acq_1deg_sunlit_s"] = s.t_acq_1deg_sunlit;
  j["t_acq_0p1deg_sunlit_s"] = s.t_acq_0p1deg_sunlit;
  j["t_first_0p1deg_sunlit_s"] = s.t_first_0p1deg_sunlit;
  j["sunlit_above_0p1deg_s"] = s.sunlit_above_0p1deg_time;
  j["max_point_err_sunlit_deg"] = deg(s.max_point_err_sunlit);
  j["t_detumbled_s"] = s.t_detumbled;
  j["point_err_p99_sunlit_deg"] = deg(s.point_err_p99_sunlit);
  j["reacq_max_s"] = s.reacq_max;
  j["mode_changes"] = s.mode_changes;
  j["max_tau_dist_Nm"] = s.max_dist_torque;
  j["max_tau_gg_Nm"] = s.max_dist_torque_gg;
  j["max_tau_rmd_Nm"] = s.max_dist_torque_rmd;
  j["max_tau_aero_Nm"] = s.max_dist_torque_aero;
  j["max_tau_srp_Nm"] = s.max_dist_torque_srp;
  j["duration_s"] = sc.duration;
  j["control_steps"] = s.control_steps;
  j["steps"] = s.steps;
  j["rhs_evals"] = s.rhs_evals;
  j["restarts"] = s.restarts;
  j["integrator"] = to_string(sc.integrator.method);
  j["wall_s"] = s.wall_s;
  return j;
}

}  // namespace

std::string summary_to_json(const Summary& s, const Scenario& sc) { return summary_json(s, sc).dump(2) + "\n"; }

std::vector<MetricValue> summary_metrics(const Summary& s, const Scenario& sc) {
  std::vector<MetricValue> out;
  const json j = summary_json(s, sc);
  for (const auto& item : j.items()) {
    const std::string key = item.key();  // not a structured binding: C++17 lambdas cannot capture those
    const json& v = item.value();
    if (key == "wall_s") continue;
    if (v.is_number()) {
      const double x = v.get<double>();
      const bool sentinel = std::find_if(std::begin(never_metrics), std::end(never_metrics), [&](const char* n) {
                              return key == n;
                            }) != std::end(never_metrics);
      out.push_back({key, x, !(sentinel && x == -1)});
    } else if (v.is_array()) {
      for (std::size_t i = 0; i < v.size(); ++i)
        if (v[i].is_number()) out.push_back({key + "[" + std::to_string(i) + "]", v[i].get<double>(), true});
    }
  }
  return out;
}

namespace {
std::string year_text(double y) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", y);
  return buf;
}
}  // namespace

std::string check_run_dates(const RunConfig& rc, const IgrfModel& igrf, const std::string& origin) {
  const Scenario& sc = rc.scenario;
  const JulianDate jd0 = utc_to_jd(sc.epoch_utc);
  const JulianDate jd1 = jd_add_seconds(jd0, sc.duration);
  const double y0 = decimal_year(jd0), y1 = decimal_year(jd1);
  const std::string allowed = "; allowed: a run within decimal years " + year_text(igrf.first_epoch()) + " to " +
                              year_text(igrf.max_date()) + ", the range of \"" + rc.igrf_coeffs + "\"";
  const std::string epoch = "\"" + format_utc(sc.epoch_utc) + "\" (decimal year " + year_text(y0) + ")";
  if (y0 < igrf.first_epoch())
    throw ConfigError(origin + ": epoch_utc: " + epoch + " is before the table's first epoch" + allowed);
  if (y0 > igrf.max_date())
    throw ConfigError(origin + ": epoch_utc: " + epoch + " is after the table's last date" + allowed);
  if (y1 > igrf.max_date())
    throw ConfigError(origin + ": epoch_utc + duration_s: the run from " + epoch + " ends at \"" +
                      format_utc(jd_to_utc(jd1)) + "\" (decimal year " + year_text(y1) +
                      "), after the table's last date" + allowed);
  if (!igrf.in_extrapolation(y1)) return "";
  std::ostringstream w;
  w << "the run reaches " << y1 << ", beyond the table's secular-variation interval; the field is extrapolated";
  return w.str();
}

}  // namespace adcs
