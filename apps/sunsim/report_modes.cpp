// report_modes.cpp — see report_modes.hpp. Text only: the numbers are the summary's; the targets are the hardware
// issue's (issue 11, Sec. 5), each marked met or not, with the orbit period from the config's TLE or elements.
#include "report_modes.hpp"

#include <cmath>
#include <cstdio>

#include "adcs/orbit.hpp"
#include "adcs/tle.hpp"

namespace sunsim {

using nlohmann::json;

bool runs_modes(const json& config) {
  const auto m = config.find("modes");
  return m != config.end() && m->is_object() && m->value("enabled", false);
}

namespace {
double get(const json& s, const char* key) {
  const auto it = s.find(key);
  return it != s.end() && it->is_number() ? it->get<double>() : std::nan("");
}
std::string num(double x, const char* f = "%.1f") {
  if (!std::isfinite(x)) return "—";
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}
const char* mark(bool ok) { return ok ? "met" : "**not met**"; }
}  // namespace

void modes_section(std::ostringstream& md, const std::string& name, const json& summary, const json& config,
                   const std::filesystem::path& fig_dir,
                   const std::function<void(std::ostringstream&, const std::filesystem::path&, const std::string&)>& figure) {
  const double det = get(summary, "t_detumbled_s"), acq = get(summary, "t_acq_1deg_sunlit_s");
  const double p99 = get(summary, "point_err_p99_sunlit_deg"), reacq = get(summary, "reacq_max_s");
  const double w6 = get(summary, "wheel_rpm_norm_6h"), w6max = get(summary, "wheel_rpm_norm_max_after_6h");
  const double wlim = get(summary, "wheel_limit_rpm");
  // the orbit period: from the TLE's mean motion (tle.hpp's parser) or the two-body semi-major axis
  double period = std::nan("");
  if (const auto o = config.find("orbit"); o != config.end() && o->is_object()) {
    if (o->contains("tle") && (*o)["tle"].is_array() && (*o)["tle"].size() >= 2) {
      const json& l = (*o)["tle"];
      try {
        period = 2 * M_PI / (adcs::parse_tle(l[l.size() - 2].get<std::string>(), l.back().get<std::string>()).mean_motion / 60);
      } catch (const std::exception&) {  // the run's own config: it parsed when the run started
      }
    } else if (o->contains("semi_major_axis_km")) {
      const double a = (*o)["semi_major_axis_km"].get<double>() * 1e3;
      period = 2 * M_PI * std::sqrt(a * a * a / adcs::earth::mu);
    }
  }
  md << "### Flight-software modes: " << name << "\n\n";
  md << "The run starts in `" << config["modes"].value("initial_mode", std::string("sun_pointing"))
     << "` and flies the mode manager (DETUMBLE, SUN_SEARCH, SUN_POINTING, ECLIPSE) on the measured readings. "
        "The hardware issue's acceptance table for it:\n\n";
  md << "| | " << name << " | target | |\n| --- | --- | --- | --- |\n";
  md << "| detumbled (end of DETUMBLE) | " << num(det) << " s (" << num(det / period, "%.2f") << " orbits) | within two orbits | "
     << mark(det >= 0 && det <= 2 * period) << " |\n";
  md << "| below 1° for good in sunlight | " << num(acq) << " s | within the first sunlit arc after detumbling | "
     << "see fig. 22 |\n";
  md << "| `point_err_p99_sunlit_deg` | " << num(p99, "%.3f") << "° | ≤ 0.5° | " << mark(p99 >= 0 && p99 <= 0.5) << " |\n";
  md << "| `reacq_max_s` | " << num(reacq) << " s | ≤ 600 s | " << mark(reacq >= 0 && reacq <= 600) << " |\n";
  md << "| wheel-speed norm at 6 h / largest from 6 h on | " << num(w6, "%.0f") << " / " << num(w6max, "%.0f")
     << " RPM | < " << num(0.2 * wlim, "%.0f") << " RPM after 6 h | " << mark(w6max >= 0 && w6max < 0.2 * wlim) << " |\n";
  md << "| mode changes | " << num(get(summary, "mode_changes"), "%.0f") << " | | |\n\n";
  md << "Fig. 19 shows the mode timeline with the eclipses shaded, the body rate and the wheel-speed norm; fig. 20 "
        "what the flight software measured against the truth; fig. 21 the total angular momentum against the "
        "least any coil law could leave from the same initial momentum (every coil saturated, the best attitude, "
        "the field's geometry: the reachable set's support function) and against what the wheels can hold: the body can point at the Sun at rest only once |H| is within the wheels' reach. Fig. 22 shows "
        "the share of each wheel that holding +X on the Sun at rest needs, max(|H·ŝ|, |H⊥|/√2) / (J_rw Ω_max), "
        "against the least that any coil law and attitude history could have left from the same initial momentum "
        "(the reachable set's support function, `scripts/plot_modes.sh`): below 1 pointing is possible, and the "
        "dashed curve marks the earliest it can be.\n\n";
  figure(md, fig_dir / "fig19_modes.png", "Fig. 19, " + name + ": modes, body rate, wheel speeds");
  figure(md, fig_dir / "fig20_sensors.png", "Fig. 20, " + name + ": measured against true");
  figure(md, fig_dir / "fig21_momentum_bound.png", "Fig. 21, " + name + ": |H| against the coils' bound");
  figure(md, fig_dir / "fig22_pointing_bound.png", "Fig. 22, " + name + ": what holding the Sun needs of the wheels, against the coils' bound");
}

}  // namespace sunsim
