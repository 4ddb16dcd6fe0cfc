// cmd_report.cpp — `sunsim report --dir OUTDIR --runs case4000,case6000`: writes OUTDIR/report.md, the generated
// report of the runs: models and conventions, the parameters of each run (from the resolved configs
// OUTDIR/NAME.config.json), the summary metrics side by side (OUTDIR/NAME.summary.json) and every figure made by
// scripts/plot.sh (OUTDIR/figures/NAME/figNN_*.png, OUTDIR/figures/compare_*.png), embedded by relative path.
// Text only: nothing physical is computed here beyond two products quoted as "derived" in the parameter table.
//
// Errors: a missing or malformed summary or config -> adcs::DataError naming the file (exit 4); an output that
// cannot be written -> adcs::IoError (exit 6). A missing figure is not an error: it is listed in the report and
// reported on stderr (run scripts/plot.sh first). The report is written to report.md.tmp, then renamed.
// --html also writes report.html (report_html.hpp: the same text up to the figures, the CSV data, charts, 3-D).
// --campaign NAME[,NAME...] appends a "Campaigns" section (report_campaign.hpp; report.md only).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "adcs/error.hpp"
#include "adcs/output.hpp"
#include "adcs/units.hpp"
#include "commands.hpp"
#include "report_campaign.hpp"
#include "report_html.hpp"
#include "report_modes.hpp"

namespace sunsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ReportOpts {
  std::string dir;
  std::vector<std::string> runs;
  std::vector<std::string> campaigns;  // --campaign: NAME.campaign.json in dir (report_campaign.hpp)
  std::string output;  // default <dir>/report.md
  bool html = false;   // also <report>.html (report_html.hpp)
};

struct Run {
  std::string name;
  json summary;
  json config;
};

/// The figures of one run, in the assignment's order (names as written by scripts/plot.sh).
struct FigureInfo {
  const char* file;     // base name, without extension
  const char* title;
  const char* caption;  // what to look at
};

const FigureInfo run_figures[] = {
    {"fig01_sun_eci", "Sun unit vector in ECI at the start",
     "3-D view of s_i with the ECI axes, the equator and the first orbit (r_i/|r_i|); the components, right "
     "ascension and declination are printed. s_i is held constant for the whole run with the assignment's "
     "fixed Sun (a moving Sun: its start)."},
    {"fig02_true_anomaly", "True anomaly",
     "Two-body orbit (with SGP4: the osculating anomaly); ν wraps at 360° once per revolution."},
    {"fig03_sun_body", "Sun vector in body frame",
     "s_b converges to [1, 0, 0]; the dotted line marks the acquisition to 1°."},
    {"fig04_point_err", "Sun-pointing error",
     "Angle between +X_b and s_b, linear (left) and log (right) scale; dotted: acquisition to 1°, with the 1° "
     "and 0.1° levels. The log scale shows the settling to the numerical floor and that it is held."},
    {"fig05_body_rate", "Body angular rate",
     "Gyro rate w_b_bi (mrad/s); it goes to zero once the Sun is acquired."},
    {"fig06_wheel_torque", "Wheel control torque",
     "Torque applied to the rotors (mN m; the body feels the opposite), torque limit dashed. A wheel at its speed "
     "limit takes no torque that would push it further, hence the stretches at zero."},
    {"fig07_wheel_speed", "Wheel speeds",
     "Speed limit dashed; bottom: the norm |Omega| on a log scale, showing the momentum unloading."},
    {"fig08_wheel_momentum", "Norm of the wheel-cluster angular momentum",
     "The norm of h_rw = J_rw Omega, linear and log."},
    {"fig09_field_body", "Geomagnetic field in body frame", "IGRF-13, magnetometer reading b_b (µT)."},
    {"fig10_field_norm", "Norm of the geomagnetic field", "|b| along the orbit, with b_avg of the unloading law."},
    {"fig11_mtq_torque", "Magnetorquer control torque", "tau_mtq = m x b (mN m)."},
    {"fig12_mtq_dipole", "Magnetorquer dipole",
     "Dipole of each coil, saturation dashed; the coils work at their limit while the momentum is large."},
    {"fig13_euler_eci", "Euler angles w.r.t. ECI",
     "ZYX (yaw, pitch, roll) of D_b_i; lines are broken where an angle wraps at ±180°."},
    {"fig14_euler_pef", "Euler angles w.r.t. PEF",
     "ZYX of D_b_e = D_b_i D_i_e: once the attitude is inertially fixed, yaw follows the Earth's rotation."},
    {"fig15_saturation", "Saturation timeline (extra)",
     "Intervals with a wheel at its speed limit or a coil at its dipole limit, found at every sample; total "
     "time per actuator on the left."},
    {"fig16_momentum_total", "Total angular momentum (extra)",
     "|H| = |J w + h_rw| with its body and wheel parts, and H in ECI: only the coils change H."},
};

const FigureInfo compare_figures[] = {
    {"compare_point_err", "Pointing error, runs overlaid", "Log scale; dotted: each run's acquisition to 1°."},
    {"compare_wheel_speed_norm", "Wheel speed norm, runs overlaid", "Dashed: each run's speed limit."},
    {"compare_wheel_momentum", "Wheel-cluster momentum norm, runs overlaid", ""},
    {"compare_momentum_total", "Total angular momentum, runs overlaid", ""},
    {"compare_saturation", "Saturation timelines, runs together", ""},
};

json read_json(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) throw adcs::DataError(std::string("report: missing ") + what + " \"" + path + "\" (made by `sunsim run`)");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw adcs::DataError("report: \"" + path + "\" is not valid JSON: " + e.what());
  }
}

std::string fmt(double x, int sig = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", sig, x);
  return buf;
}

/// A JSON value as table text: numbers as written, arrays with ", ", strings bare.
std::string cell(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string s = "[";
    for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + cell(v[k]);
    return s + "]";
  }
  if (v.is_null()) return "—";
  return v.dump();
}

/// Flattens an object into dotted key paths (arrays are leaves).
void flatten(const json& j, const std::string& prefix, std::vector<std::pair<std::string, json>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object())
      flatten(*it, key, out);
    else
      out.emplace_back(key, *it);
  }
}

const json* find_path(const json& j, const std::string& dotted) {
  const json* p = &j;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!p->is_object() || !p->contains(part)) return nullptr;
    p = &(*p)[part];
    if (dot == std::string::npos) return p;
    start = dot + 1;
  }
}

/// A number of the summary, or NaN when absent / not a number.
double num(const json& j, const char* key) {
  const auto it = j.find(key);
  return (it != j.end() && it->is_number()) ? it->get<double>() : std::nan("");
}

// --- the metrics table ------------------------------------------------------------------------------------------
enum class Kind { time, value, sentinel };  // sentinel: < 0 means "not reached" / "not applicable"
struct MetricInfo {
  const char* key;
  const char* label;
  const char* unit;
  Kind kind;
  int sig;
};
const MetricInfo metrics[] = {
    {"t_acq_1deg_s", "acquisition: error stays below 1° from", "s", Kind::time, 6},
    {"t_acq_0p1deg_s", "error stays below 0.1° from", "s", Kind::time, 6},
    {"t_first_0p01deg_s", "error first below 0.01° at", "s", Kind::time, 6},
    {"max_point_err_after_acq_deg", "largest error after that (hold)", "deg", Kind::sentinel, 4},
    {"final_point_err_deg", "final pointing error", "deg", Kind::value, 3},
    {"max_wheel_rpm", "largest wheel speed", "RPM", Kind::value, 6},
    {"wheel_limit_rpm", "wheel speed limit", "RPM", Kind::value, 6},
    {"wheel_saturated_s", "time with a wheel held at its speed limit by the limiter", "s", Kind::value, 6},
    {"wheel_rpm_norm_6h", "wheel speed norm |Omega| at 6 h", "RPM", Kind::sentinel, 3},
    {"wheel_rpm_norm_max_after_6h", "largest wheel speed norm from 6 h on", "RPM", Kind::sentinel, 3},
    {"wheel_rpm_norm_12h", "wheel speed norm at 12 h", "RPM", Kind::sentinel, 3},
    {"wheel_rpm_norm_end", "wheel speed norm at the end", "RPM", Kind::sentinel, 3},
    {"h_rw_norm_end_Nms", "wheel momentum norm at the end", "N m s", Kind::value, 3},
    {"max_wheel_torque_Nm", "largest wheel torque", "N m", Kind::value, 4},
    {"wheel_torque_limit_Nm", "wheel torque limit", "N m", Kind::value, 4},
    {"max_dipole_Am2", "largest coil dipole", "A m²", Kind::value, 4},
    {"dipole_limit_Am2", "coil dipole limit", "A m²", Kind::value, 4},
    {"max_quat_norm_error", "largest quaternion norm error before renormalisation", "—", Kind::value, 3},
    {"max_wheel_overshoot_rpm", "largest wheel overshoot of the limit (rounding)", "RPM", Kind::value, 3},
    {"duration_s", "simulated time", "s", Kind::value, 8},
    {"control_steps", "control steps", "—", Kind::value, 10},
    {"steps", "integrator steps", "—", Kind::value, 10},
    {"rhs_evals", "right-hand-side evaluations", "—", Kind::value, 10},
    {"restarts", "integrator restarts", "—", Kind::value, 10},
    {"integrator", "integrator", "—", Kind::value, 0},
    {"wall_s", "wall time of the run", "s", Kind::value, 3},
    {"s_i", "Sun unit vector in ECI (constant)", "—", Kind::value, 0},
};

std::string metric_cell(const json& summary, const MetricInfo& m) {
  const auto it = summary.find(m.key);
  if (it == summary.end()) return "—";
  if (!it->is_number()) return cell(*it);
  const double v = it->get<double>();
  if ((m.kind == Kind::time || m.kind == Kind::sentinel) && v < 0) return "not reached";
  if (m.kind == Kind::time) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f (%.1f min)", v, v / 60.0);
    return buf;
  }
  return fmt(v, m.sig);
}

// --- text blocks ------------------------------------------------------------------------------------------------
const char* models_text = R"(## Models and conventions

| part | model |
| --- | --- |
| frames | `i` = **TEME** (inertial; the orbit is expressed in it), `e` = **PEF** = TEME turned about Z by GMST only (`D_e_i = [[c, s, 0], [−s, c, 0], [0, 0, 1]]`, GMST from Vallado 2013 p. 188, UT1 = UTC), `n` = local **NED** at the satellite's geodetic point, `b` = **body** (+X is the axis to point at the Sun). |
| attitude | Hamilton quaternion **q_b_i**, scalar first (w, x, y, z), propagated with q̇ = ½ q ⊗ (0, ω_b/i) and renormalised at every control sample. **D_b_i rotates inertial components into body**: x_b = D_b_i x_i; chains cancel inner letters (D_b_e = D_b_i D_i_e). |
| Euler angles | **ZYX**: yaw about Z, then pitch about Y, then roll about X, describing **D_b_i** (w.r.t. ECI, fig. 13) and **D_b_e** (w.r.t. PEF, fig. 14). |
| orbit | **two-body** (Keplerian, spherical Earth, μ = 3.986004418e14 m³/s²): elements constant, M(t) = M0 + n t, Kepler's equation solved numerically, tan(ν/2) = √((1+e)/(1−e)) tan(E/2) with ν/2 and E/2 in the same quadrant. |
| geomagnetic field | **IGRF-13**, a port of the official `igrf13syn` reading `igrf13coeffs.txt`, at the geodetic WGS84 latitude, longitude and altitude of the satellite (ECI → PEF → geodetic); the NED field is rotated NED → PEF → TEME → body (the magnetometer reading). SI (tesla) in the control law; plotted in µT. |
| Sun | unit vector in ECI from the **Astronomical Almanac** low-precision formula (Vallado 2013 Alg. 29) at the start epoch, **held constant in ECI**; no eclipse. Sensors are ideal (Sun sensors over 4π sr, gyro, magnetometer). |
| dynamics | rigid body with three reaction wheels on its body axes (**gyrostat**): H_b = J ω + h_rw, h_rw = J_rw Ω; dH_b/dt = τ_mtq − ω × H_b; each rotor J_rw (Ω̇_k + ω̇_k) = τ_rw,k. J includes the rotors. |
| reaction wheels | no friction; the commanded torque acts on the rotor (the body feels the opposite); **\|τ_rw\| ≤ 0.075 N m** per wheel; **\|Ω\| ≤ the speed limit**: a wheel at its limit takes no torque that would push it further (it is held exactly at the limit; the integration stops at the instant a wheel reaches it) and can be torqued back at once. |
| magnetorquers | unloading law **t̂ = k_mtr h_rw** (k_mtr < 0: the external torque opposes the wheel momentum), dipole **d = (b × t̂) / b_avg²**, each coil **saturated at ±30 A m²**, applied torque **τ_mtq = d × b**; all in SI (b in tesla, d in A m², torque in N m). |
| controller | flight software that sees only the sensor readings, run at the control rate with zero-order hold: axis error **e = θ · unit(x̂ × s_b)**, θ the angle between +X and s_b (x̂ × s_b turns +X toward the Sun); rate command **ω_ref = sat(kp/kd · e, ω_max)** (norm limited); body torque **u = kd (ω_ref − ω)** (a PD near the target); wheel torque **τ_rw = τ_mtq − u**, so that the body feels τ_mtq − τ_rw = u (the coils' torque, known to the software, is compensated); τ_rw is scaled by **one factor** so that no wheel exceeds the torque limit (direction kept), then the speed limit applies. |
| integration | the integrator and tolerances of the config below, restarted at every control sample. |
)";

/// A table cell: a bare "|" would end the cell.
std::string esc(const std::string& s) {
  std::string o;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k] == '|' && (k == 0 || s[k - 1] != '\\')) o += '\\';
    o += s[k];
  }
  return o;
}

void table_row(std::ostringstream& md, const std::string& first, const std::vector<std::string>& cells) {
  md << "| " << esc(first);
  for (const auto& c : cells) md << " | " << esc(c);
  md << " |\n";
}

void table_head(std::ostringstream& md, const std::string& first, const std::vector<Run>& runs,
                const std::string& last = "") {
  md << "| " << first;
  for (const auto& r : runs) md << " | " << r.name;
  if (!last.empty()) md << " | " << last;
  md << " |\n| ---";
  for (std::size_t k = 0; k < runs.size(); ++k) md << " | ---:";
  if (!last.empty()) md << " | ---";
  md << " |\n";
}

std::string minutes(double t_s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f s (%.1f min)", t_s, t_s / 60.0);
  return buf;
}

/// One paragraph per run: what the metrics say.
std::string findings(const Run& r) {
  const json& s = r.summary;
  std::ostringstream o;
  o << "- **" << r.name << "** (wheel limit " << fmt(num(s, "wheel_limit_rpm"), 6) << " RPM): ";
  const double t1 = num(s, "t_acq_1deg_s"), t01 = num(s, "t_acq_0p1deg_s"), t001 = num(s, "t_first_0p01deg_s");
  if (t1 >= 0) {
    o << "+X stays within 1° of the Sun from t = " << minutes(t1);
    if (t01 >= 0) o << ", within 0.1° from " << minutes(t01);
    if (t001 >= 0)
      o << "; after the error first fell below 0.01° (" << fmt(t001, 6) << " s) it never exceeded "
        << fmt(num(s, "max_point_err_after_acq_deg"), 4) << "°";
    o << "; final error " << fmt(num(s, "final_point_err_deg"), 3) << "°. ";
  } else {
    o << "the Sun was **not acquired** to 1° (final error " << fmt(num(s, "final_point_err_deg"), 3) << "°). ";
  }
  o << "Largest wheel speed " << fmt(num(s, "max_wheel_rpm"), 5) << " RPM; a wheel was held at its limit for "
    << fmt(num(s, "wheel_saturated_s"), 5) << " s. ";
  const double n6 = num(s, "wheel_rpm_norm_6h"), n12 = num(s, "wheel_rpm_norm_12h"), ne = num(s, "wheel_rpm_norm_end");
  o << "Wheel speed norm";
  if (n6 >= 0) o << " " << fmt(n6, 3) << " RPM at 6 h,";
  if (n12 >= 0) o << " " << fmt(n12, 3) << " RPM at 12 h,";
  o << " " << fmt(ne, 3) << " RPM at the end (" << fmt(num(s, "duration_s") / 3600.0, 4) << " h)";
  o << ": the magnetorquers " << (ne < 0.01 * num(s, "wheel_limit_rpm") ? "unloaded the wheels." : "are still unloading.")
    << "\n";
  return o.str();
}

std::string relative_to(const fs::path& target, const fs::path& base_dir) {
  std::error_code ec;
  const fs::path a = fs::absolute(target, ec), b = fs::absolute(base_dir, ec);
  fs::path rel = a.lexically_normal().lexically_relative(b.lexically_normal());
  return rel.empty() ? target.generic_string() : rel.generic_string();
}

void execute(const ReportOpts& o, const Context& ctx) {
  const fs::path dir(o.dir);
  if (!fs::is_directory(dir)) throw adcs::DataError("report: the folder \"" + o.dir + "\" does not exist");
  if (o.runs.empty()) throw adcs::ConfigError("report: --runs: give at least one run name");
  const fs::path out = o.output.empty() ? dir / "report.md" : fs::path(o.output);
  const fs::path out_dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (o.html && !html_report_available()) build_html_report({});  // throws: how to get the page (before any work)

  std::vector<Run> runs;
  for (const auto& name : o.runs) {
    Run r;
    r.name = name;
    r.summary = read_json((dir / (name + ".summary.json")).string(), "summary");
    r.config = read_json((dir / (name + ".config.json")).string(), "resolved config");
    if (!r.summary.is_object()) throw adcs::DataError("report: \"" + name + ".summary.json\" is not a JSON object");
    if (!r.config.is_object()) throw adcs::DataError("report: \"" + name + ".config.json\" is not a JSON object");
    runs.push_back(std::move(r));
  }

  std::vector<std::string> missing;
  auto figure = [&](std::ostringstream& md, const fs::path& png, const std::string& alt) {
    const fs::path pdf = fs::path(png).replace_extension(".pdf");
    if (!fs::exists(png)) missing.push_back(png.string());
    md << "![" << alt << "](" << relative_to(png, out_dir) << ")\n";
    md << "*" << alt << "* — [PDF](" << relative_to(pdf, out_dir) << ")"
       << (fs::exists(png) ? "" : " — **figure missing: run `scripts/plot.sh`**") << "\n\n";
  };

  std::ostringstream md;
  std::string names;
  for (std::size_t k = 0; k < runs.size(); ++k) names += (k ? (k + 1 == runs.size() ? " and " : ", ") : "") + runs[k].name;
  md << "# sunsim — Sun-acquisition mode: report of " << names << "\n\n";
  md << "Generated by `sunsim report` (sunsim " << ctx.version << ") from the outputs in `" << o.dir
     << "`: the resolved configs (`NAME.config.json`), the run summaries (`NAME.summary.json`) and the figures of "
        "`scripts/plot.sh` (`figures/`). Regenerate with `scripts/plot.sh "
     << o.dir;
  for (const auto& r : runs) md << " " << r.name;
  md << "` then `sunsim report --dir " << o.dir << " --runs ";
  for (std::size_t k = 0; k < runs.size(); ++k) md << (k ? "," : "") << runs[k].name;
  md << "`.\n\n";

  md << "**The job.** Starting from a slow tumble, the attitude control must point the body +X axis at the Sun, "
        "hold it there, and unload the momentum stored in the reaction wheels with the magnetorquers so that the "
        "wheel speeds tend to zero. The runs differ in the wheel speed limit only.\n\n";

  md << "## Results in short\n\n";
  for (const auto& r : runs) md << findings(r);
  md << "\n";
  // The initial momentum against the wheel capacity: why the runs differ (from the configs and the summaries).
  {
    bool any = false;
    std::ostringstream why;
    for (const auto& r : runs) {
      if (!r.summary.contains("initial_momentum_Nms") || !r.summary.contains("wheel_capacity_Nms")) continue;
      const double H0 = num(r.summary, "initial_momentum_Nms"), cap = num(r.summary, "wheel_capacity_Nms");
      const double top = num(r.summary, "max_wheel_rpm"), lim = num(r.summary, "wheel_limit_rpm");
      const double t1 = num(r.summary, "t_acq_1deg_s");
      why << (any ? "; " : "") << "**" << r.name << "**: |J ω0| = " << fmt(H0, 4) << " N m s against "
          << fmt(cap, 4) << " N m s per wheel; "
          << (top >= lim * (1 - 1e-6) ? "its wheels reach the speed limit" : "no wheel reaches the speed limit")
          << " (largest speed " << fmt(top, 5) << " RPM) and "
          << (t1 >= 0 ? "acquisition to 1° takes " + fmt(t1, 5) + " s" : "the Sun is not acquired to 1°");
      any = true;
    }
    if (any)
      md << "**Why the runs differ.** The body starts with momentum |J ω0|, which the wheels must take up while "
            "the body is slewed and despun; each wheel holds at most J_rw Ω_max. "
         << why.str()
         << ". A wheel at its limit leaves the controller short of authority on that axis (figs. 6, 7, 15). "
            "Meanwhile the magnetorquers remove the momentum from the whole system (fig. 16), and the wheel "
            "speeds decay to zero.\n\n";
  }

  md << models_text << "\n";
  // The table above is the assignment's; what each run's config switches on instead (the resolved configs).
  {
    const auto str = [](const json& c, const char* sec, const char* key, const char* dflt) {
      const auto it = c.find(sec);
      return it != c.end() && it->is_object() && it->contains(key) && (*it)[key].is_string()
                 ? (*it)[key].get<std::string>() : std::string(dflt);
    };
    const auto on = [](const json& c, const char* sec, const char* key) {
      const auto it = c.find(sec);
      return it != c.end() && it->is_object() && it->value(key, false);
    };
    md << "What each run's config switches on beyond the assignment's models (every other model off):\n\n";
    table_head(md, "model", runs);
    const auto row = [&](const char* label, const std::function<std::string(const json&)>& f) {
      std::vector<std::string> cells;
      for (const auto& r : runs) cells.push_back(f(r.config));
      table_row(md, label, cells);
    };
    row("orbit", [&](const json& c) { return str(c, "orbit", "model", "two_body") == "sgp4" ? std::string("SGP4 (TLE)") : std::string("two-body"); });
    row("Sun", [&](const json& c) {
      const std::string m = str(c, "sun", "model", "fixed_at_epoch");
      return m == "fixed_at_epoch" ? std::string("fixed at the epoch") : m + ", moving, seen from the satellite";
    });
    row("eclipse", [&](const json& c) { return str(c, "eclipse", "model", "none"); });
    row("disturbance torques", [&](const json& c) {
      std::string d;
      for (const char* k : {"gravity_gradient", "residual_dipole", "aero_drag", "srp"})
        if (on(c, "disturbances", k)) d += (d.empty() ? "" : ", ") + std::string(k);
      return d.empty() ? std::string("none") : d;
    });
    row("sensors", [&](const json& c) { return str(c, "sensors", "model", "ideal"); });
    row("wheel imperfections", [&](const json& c) {
      const auto w = c.find("wheels");
      if (w == c.end() || !w->is_object() || !w->contains("imperfections")) return std::string("none");
      std::string d;
      const json& im = (*w)["imperfections"];
      for (const char* k : {"coulomb_Nm", "viscous_Nms_rad", "stribeck_Nm", "torque_noise_Nm", "command_quantum_Nm"})
        if (im.contains(k) && im[k].is_number() && im[k].get<double>() != 0) d += (d.empty() ? "" : ", ") + std::string(k);
      bool misaligned = false;
      if (im.contains("axes_misalignment_deg") && im["axes_misalignment_deg"].is_array())
        for (const auto& r : im["axes_misalignment_deg"])
          if (r.is_array())
            for (const auto& v : r) misaligned = misaligned || (v.is_number() && v.get<double>() != 0);
      if (misaligned) d += (d.empty() ? "" : ", ") + std::string("axes_misalignment_deg");
      return d.empty() ? std::string("none") : d;
    });
    row("flight-software modes", [&](const json& c) { return on(c, "modes", "enabled") ? std::string("on") : std::string("off"); });
    md << "\n";
  }

  // Parameters
  md << "## Parameters of the runs (resolved configs)\n\n";
  md << "Every key of `NAME.config.json` (defaults filled in; `output_dir` left out); values that differ between "
        "the runs are in bold.\n\n";
  std::vector<std::string> keys;
  std::set<std::string> seen;
  std::vector<std::vector<std::pair<std::string, json>>> flat(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    flatten(runs[k].config, "", flat[k]);
    for (const auto& kv : flat[k])
      if (kv.first != "output_dir" && kv.first != "name" && seen.insert(kv.first).second) keys.push_back(kv.first);
  }
  table_head(md, "key", runs);
  for (const auto& key : keys) {
    std::vector<std::string> cells;
    for (const auto& r : runs) {
      const json* v = find_path(r.config, key);
      cells.push_back(v ? cell(*v) : "—");
    }
    bool differ = false;
    for (const auto& c : cells) differ = differ || c != cells.front();
    if (differ)
      for (auto& c : cells) c = "**" + c + "**";
    table_row(md, "`" + key + "`", cells);
  }
  md << "\n";

  // Metrics
  md << "## Summary metrics\n\n";
  md << "From `NAME.summary.json` (computed by the simulation at every control sample). \"Acquisition\" times "
        "are the first instants after which the error stays below the level for the rest of the run.\n\n";
  table_head(md, "metric", runs, "unit");
  std::set<std::string> shown;
  for (const auto& m : metrics) {
    bool present = false;
    for (const auto& r : runs) present = present || r.summary.contains(m.key);
    if (!present) continue;
    shown.insert(m.key);
    std::vector<std::string> cells;
    for (const auto& r : runs) cells.push_back(metric_cell(r.summary, m));
    cells.push_back(m.unit);
    table_row(md, std::string(m.label) + " (`" + m.key + "`)", cells);
  }
  // Anything else the summary holds (new keys), as written.
  std::set<std::string> rest;
  for (const auto& r : runs)
    for (auto it = r.summary.begin(); it != r.summary.end(); ++it)
      if (!shown.count(it.key()) && it.key() != "name") rest.insert(it.key());
  for (const auto& key : rest) {
    std::vector<std::string> cells;
    for (const auto& r : runs) cells.push_back(r.summary.contains(key) ? cell(r.summary[key]) : "—");
    cells.push_back("");
    table_row(md, "`" + key + "`", cells);
  }
  md << "\n";

  const std::string text_before_figures = md.str();

  // Figures
  md << "## Figures\n\n";
  md << "Made by `scripts/plot.sh` (gnuplot), PNG and PDF, under `figures/NAME/`. Time series have two panels "
        "(three for figs. 7 and 8): on top the first hour at every 1-s sample, t in seconds (longer when "
        "acquisition comes later); below the whole run, t in hours, decimated to at most 4320 rows. Components: "
        "x blue, y orange, z green. Figures 1–14 are the assignment's, in its order; 15 and 16 are extras; the "
        "comparison figures overlay the runs.\n\n";
  int n = 0;
  for (const auto& f : run_figures) {
    ++n;
    md << "### Fig. " << n << " — " << f.title << "\n\n";
    if (*f.caption) md << f.caption << "\n\n";
    for (const auto& r : runs)
      figure(md, dir / "figures" / r.name / (std::string(f.file) + ".png"), "Fig. " + std::to_string(n) + ", " + r.name);
  }
  for (const auto& r : runs)
    if (runs_modes(r.config)) modes_section(md, r.name, r.summary, r.config, dir / "figures" / r.name, figure);
  if (runs.size() >= 2) {
    md << "### Comparison of the runs\n\n";
    for (const auto& f : compare_figures) {
      md << "#### " << f.title << "\n\n";
      if (*f.caption) md << f.caption << "\n\n";
      figure(md, dir / "figures" / (std::string(f.file) + ".png"), f.title);
    }
  }

  // Campaigns (read before anything is written: a missing campaign.json leaves the report as it was)
  const CampaignSection campaigns = campaign_section(dir, o.campaigns, out_dir);
  md << campaigns.markdown;

  // The page is made before anything is written: a bad CSV leaves neither file half-updated.
  std::string page;
  const fs::path html = fs::path(out).replace_extension(".html");
  if (o.html) {
    HtmlReportInput in;
    in.dir_label = o.dir;
    in.version = ctx.version;
    in.markdown = text_before_figures;
    for (const auto& f : run_figures) in.figures.push_back({f.file, f.title, f.caption});
    for (const auto& r : runs)
      in.runs.push_back({r.name, (dir / (r.name + ".csv")).string(), &r.summary, &r.config});
    page = build_html_report(in);
  }
  adcs::write_file_atomic(out.string(), md.str());
  if (o.html) {
    adcs::write_file_atomic(html.string(), page);
    if (!ctx.quiet) std::cerr << "sunsim report: wrote " << html.string() << "\n";
  }
  if (!missing.empty()) {
    std::cerr << "sunsim report: warning: " << missing.size() << " figure(s) missing, e.g. " << missing.front()
              << " (run scripts/plot.sh " << o.dir;
    for (const auto& r : runs) std::cerr << " " << r.name;
    std::cerr << ")\n";
  }
  if (!campaigns.missing_figures.empty()) {
    std::cerr << "sunsim report: warning: " << campaigns.missing_figures.size() << " campaign figure(s) missing, e.g. "
              << campaigns.missing_figures.front() << " (run scripts/plot_campaign.sh " << o.dir << " NAME)\n";
  }
  if (!ctx.quiet) std::cerr << "sunsim report: wrote " << out.string() << "\n";
}

}  // namespace

void add_report_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<ReportOpts>();
  CLI::App* sub = app.add_subcommand(
      "report", "Write OUTDIR/report.md: models, parameters and metrics of the runs side by side, every figure");
  sub->add_option("-d,--dir", o->dir, "Output folder of the runs (NAME.summary.json, NAME.config.json, figures/)")
      ->required();
  sub->add_option("-r,--runs", o->runs, "Run names, comma separated, e.g. case4000,case6000")
      ->required()
      ->delimiter(',');
  sub->add_option("--campaign", o->campaigns,
                  "Campaign names (repeatable or comma separated): a section with each one's success rates, "
                  "statistics and figures, from OUTDIR/NAME.campaign.json and OUTDIR/figures/NAME/")
      ->delimiter(',');
  sub->add_option("-o,--output", o->output, "Report file (default OUTDIR/report.md; figure paths are relative to it)");
  sub->add_flag("--html", o->html,
                "Also write the interactive report beside it (OUTDIR/report.html): one self-contained page, no "
                "network needed, with the report's text, every figure as a zoomable chart and a 3-D replay; "
                "reads OUTDIR/NAME.csv");
  sub->footer("Make the figures first: scripts/plot.sh OUTDIR NAME [NAME...] (and scripts/plot_campaign.sh OUTDIR "
              "NAME for each --campaign)\n" + sub->get_footer());
  sub->callback([o, &ctx] { execute(*o, ctx); });
}

}  // namespace sunsim
