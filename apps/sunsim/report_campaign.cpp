// report_campaign.cpp — the campaign section of `sunsim report` (report_campaign.hpp): success rates, the key
// metrics' statistics and the figures of each campaign, quoted from OUTDIR/NAME.campaign.json.
#include "report_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "adcs/error.hpp"

namespace sunsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The metrics of the statistics table, in this order (those a campaign.json holds; then any criterion's metric).
const char* const key_metrics[] = {
    "t_acq_1deg_s",         "t_acq_0p1deg_s",       "t_first_0p01deg_s",     "max_point_err_after_acq_deg",
    "final_point_err_deg",  "max_wheel_rpm",        "wheel_saturated_s",     "wheel_rpm_norm_6h",
    "wheel_rpm_norm_end",   "initial_momentum_Nms", "initial_sun_angle_deg"};

/// The figures of scripts/plot_campaign.sh, in its order (heat maps: whatever heat_*.png the folder holds).
struct CampaignFigure {
  const char* file;  // base name
  const char* title;
};
const CampaignFigure campaign_figures[] = {
    {"t_acq_hist", "histogram of the acquisition time (1°), the criterion's limit marked"},
    {"t_acq_cdf", "empirical CDF of the acquisition time"},
    {"t_acq_vs_momentum", "acquisition time against the initial momentum |H0|"},
    {"t_acq_vs_sun_angle", "acquisition time against the angle between +X and the Sun at t = 0"},
    {"envelope_point_err", "envelope of the Sun-pointing error (P5–P95, median, worst case)"},
    {"envelope_wheel", "envelope of the wheel-speed norm (P5–P95, median, worst case)"},
};

std::string fmt(const json& v, int sig = 5) {
  if (!v.is_number()) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", sig, v.get<double>());
  return buf;
}

std::string percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", 100 * x);
  return buf;
}

/// The unit a metric's name ends with (STYLE.md: units last), as table text.
std::string unit_of(const std::string& key) {
  const std::pair<const char*, const char*> suffixes[] = {{"_Nms", "N m s"}, {"_Nm", "N m"}, {"_Am2", "A m²"},
                                                          {"_deg", "deg"},   {"_rpm", "RPM"}, {"_s", "s"}};
  if (key.find("_rpm") != std::string::npos) return "RPM";  // wheel_rpm_norm_6h
  for (const auto& [suffix, unit] : suffixes) {
    const std::string s = suffix;
    if (key.size() > s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0) return unit;
  }
  return "—";
}

std::string path_from(const fs::path& target, const fs::path& base_dir) {
  std::error_code ec;
  const fs::path rel =
      fs::absolute(target, ec).lexically_normal().lexically_relative(fs::absolute(base_dir, ec).lexically_normal());
  return rel.empty() ? target.generic_string() : rel.generic_string();
}

json read_campaign_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in)
    throw adcs::DataError("report: --campaign: missing campaign results \"" + path.string() +
                          "\" (made by `sunsim campaign --config FILE --output-dir DIR`)");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw adcs::DataError("report: --campaign: \"" + path.string() + "\" is not valid JSON: " + e.what());
  }
  for (const char* key : {"cases", "metrics", "criteria"})
    if (!j.is_object() || !j.contains(key))
      throw adcs::DataError("report: --campaign: \"" + path.string() + "\" has no \"" + key +
                            "\" (not a campaign.json of `sunsim campaign`)");
  return j;
}

/// "t_acq_1deg_s < 3600 and ..." from a criterion's conditions {metric: [op, value]}.
std::string conditions_text(const json& conds) {
  std::string s;
  for (auto it = conds.begin(); it != conds.end(); ++it) {
    if (!s.empty()) s += " and ";
    const json& c = it.value();
    s += "`" + it.key() + "` " + (c.is_array() && c.size() == 2 ? c[0].get<std::string>() + " " + fmt(c[1], 6) : "?");
  }
  return s;
}

void one_campaign(std::ostringstream& md, const fs::path& dir, const std::string& name, const fs::path& report_dir,
                  std::vector<std::string>& missing) {
  const fs::path file = dir / (name + ".campaign.json");
  const json j = read_campaign_json(file);
  const json& cf = j.value("campaign_file", json::object());
  md << "### Campaign " << name << "\n\n";
  if (cf.is_object() && cf.contains("description") && cf["description"].is_string())
    md << cf["description"].get<std::string>() << "\n\n";
  md << "From `" << path_from(file, report_dir) << "` (sunsim " << j.value("sunsim_version", std::string("?"))
     << "): **" << j["cases"].get<long>() << " cases**";
  if (j.contains("base_config") && j["base_config"].contains("name"))
    md << " around the run config `" << j["base_config"]["name"].get<std::string>() << "`";
  if (j.contains("seed")) md << ", seed " << j["seed"].dump();
  if (j.contains("status") && j["status"].is_object()) {
    md << "; status:";
    bool first = true;
    for (auto it = j["status"].begin(); it != j["status"].end(); ++it, first = false)
      md << (first ? " " : ", ") << it.key() << " " << it.value().dump();
  }
  md << ".";
  if (cf.is_object() && cf.contains("sweep") && cf["sweep"].is_object()) {
    md << " A sweep over";
    bool first = true;
    for (auto it = cf["sweep"].begin(); it != cf["sweep"].end(); ++it, first = false)
      md << (first ? " " : " × ") << "`" << it.key() << "` (" << it.value().size() << ")";
    md << ".";
  }
  if (cf.is_object() && cf.contains("set") && cf["set"].is_object() && !cf["set"].empty()) {
    md << " Set for every case:";
    bool first = true;
    for (auto it = cf["set"].begin(); it != cf["set"].end(); ++it, first = false)
      md << (first ? " " : ", ") << "`" << it.key() << "` = " << it.value().dump();
    md << ".";
  }
  md << "\n\n";

  md << "#### Success rates\n\n"
        "A case succeeds when every condition holds; a failed case, or a metric that never happened, fails. "
        "Interval: Wilson score, 95 %.\n\n"
        "| criterion | conditions | successes | rate | 95 % interval |\n| --- | --- | ---: | ---: | ---: |\n";
  if (j["criteria"].empty()) md << "| (none in the campaign file) | | | | |\n";
  for (auto it = j["criteria"].begin(); it != j["criteria"].end(); ++it) {
    const json& k = it.value();
    const json w = k.value("wilson95", json::array());
    md << "| `" << it.key() << "` | " << conditions_text(k.value("conditions", json::object())) << " | "
       << k.value("successes", 0L) << " / " << k.value("trials", 0L) << " | "
       << (k.contains("rate") && k["rate"].is_number() ? percent(k["rate"].get<double>()) + " %" : "—") << " | "
       << (w.size() == 2 && w[0].is_number() && w[1].is_number()
               ? percent(w[0].get<double>()) + "–" + percent(w[1].get<double>()) + " %"
               : "—")
       << " |\n";
  }
  md << "\n";

  md << "#### Statistics of the key metrics\n\n"
        "Over the cases that ran (`ok`); \"never\" counts those whose metric never happened (e.g. no "
        "acquisition), left out of the statistics. Percentiles: linear between order statistics (Hyndman–Fan "
        "7).\n\n"
        "| metric | unit | count | never | mean | P50 | P95 | P99 | max |\n"
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::vector<std::string> shown;
  std::set<std::string> seen;
  for (const char* m : key_metrics)
    if (j["metrics"].contains(m) && seen.insert(m).second) shown.push_back(m);
  for (auto it = j["criteria"].begin(); it != j["criteria"].end(); ++it) {
    const json conds = it.value().value("conditions", json::object());
    for (auto c = conds.begin(); c != conds.end(); ++c)
      if (j["metrics"].contains(c.key()) && seen.insert(c.key()).second) shown.push_back(c.key());
  }
  for (const auto& m : shown) {
    const json& s = j["metrics"][m];
    md << "| `" << m << "` | " << unit_of(m) << " | " << s.value("count", 0L) << " | " << s.value("never", 0L);
    const bool none = s.value("count", 0L) == 0;  // no statistics (campaign.json writes zeros)
    for (const char* f : {"mean", "p50", "p95", "p99", "max"}) md << " | " << (none ? "—" : fmt(s.value(f, json())));
    md << " |\n";
  }
  md << "\n";

  const fs::path figdir = dir / "figures" / name;
  md << "#### Figures\n\n"
        "Made by `scripts/plot_campaign.sh "
     << dir.generic_string() << " " << name << "` (gnuplot, PNG) in `" << path_from(figdir, report_dir) << "/`.\n\n";
  auto figure = [&](const fs::path& png, const std::string& title) {
    const bool have = fs::exists(png);
    if (!have) missing.push_back(png.string());
    md << "![" << name << ": " << title << "](" << path_from(png, report_dir) << ")\n*" << name << ": " << title << "*"
       << (have ? "" : " — **figure missing: run `scripts/plot_campaign.sh`**") << "\n\n";
  };
  for (const auto& f : campaign_figures) figure(figdir / (std::string(f.file) + ".png"), f.title);
  std::vector<fs::path> heat;  // heat maps of a sweep: one per value of its third key (plot_campaign.sh's names)
  std::error_code ec;
  if (fs::is_directory(figdir, ec))
    for (const auto& e : fs::directory_iterator(figdir, ec)) {
      const std::string f = e.path().filename().string();
      if (f.rfind("heat_", 0) == 0 && e.path().extension() == ".png") heat.push_back(e.path());
    }
  std::sort(heat.begin(), heat.end());
  for (const auto& h : heat) figure(h, "mean acquisition time over the grid (" + h.stem().string().substr(5) + ")");
  if (heat.empty() && cf.is_object() && cf.contains("sweep") && cf["sweep"].size() >= 2)
    md << "No heat map: make one with `scripts/plot_campaign.sh " << dir.generic_string() << " " << name
       << " LIMIT_S HEAT_X HEAT_Y [HEAT_BY]` (two of the sweep's keys).\n\n";
}

}  // namespace

CampaignSection campaign_section(const fs::path& dir, const std::vector<std::string>& names,
                                 const fs::path& report_dir) {
  CampaignSection out;
  if (names.empty()) return out;
  std::ostringstream md;
  md << "## Campaigns\n\n"
        "Monte Carlo campaigns and sweeps (`sunsim campaign`; the README's \"Campaigns\" has the file format and "
        "the statistics' definitions), quoted from each `NAME.campaign.json`.\n\n";
  std::set<std::string> done;
  for (const auto& name : names)
    if (done.insert(name).second) one_campaign(md, dir, name, report_dir, out.missing_figures);
  out.markdown = md.str();
  return out;
}

}  // namespace sunsim
