// test_report_campaign.cpp — the campaign section of `sunsim report` (apps/sunsim/report_campaign.hpp) and the
// campaign figures (scripts/plot_campaign.sh), end to end with the real binary and gnuplot.
//
// 1. A Monte Carlo campaign (6 cases of 1 h around case4000, the shipped dispersions) and a 2 x 2 sweep (kp x
//    max_rate, 30 min): plot_campaign.sh draws every figure, t_acq_vs_sun_angle.png (against the cases table's
//    initial_sun_angle_deg) and the sweep's heat map included, as PNG by signature.
// 2. `sunsim report --campaign mc --campaign sweep` (repeatable; a comma list is the same): report.md has the
//    Campaigns section, each criterion's successes / trials, rate and Wilson interval as campaign.json holds
//    them (to the report's 0.1 %), the statistics rows (the count of t_acq_1deg_s checked against the cases
//    table, counted here independently), and a link to every figure by its path relative to the report.
// 3. Failures: a missing NAME.campaign.json exits 4 naming the file, report.md left as it was; a missing figure
//    is a warning naming it (exit 0) and the section says "figure missing".
// Needs gnuplot (scripts/setup.sh installs gnuplot-nox). Takes a few seconds.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "source_dir.hpp"

namespace {

using nlohmann::json;
using testutil::q;
using testutil::slurp;
using testutil::src;

/// A shell command, stdout and stderr captured.
testutil::CommandResult shell(const std::string& cmd, const std::string& scratch) {
  const std::string out = scratch + "/sh.out", err = scratch + "/sh.err";
  const int raw = std::system((cmd + " >" + q(out) + " 2>" + q(err)).c_str());
  testutil::CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(8, '\0');
  in.read(&head[0], 8);
  return in && head == "\x89PNG\r\n\x1a\n";
}

std::string pct(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", 100 * x);
  return buf;
}

/// A campaign file `name` in `dir`: campaign_acq4000's dispersions (or `sweep`) around case4000 of `duration_s`.
std::string campaign_file(const std::string& dir, const std::string& name, int cases, int duration_s,
                          const json& sweep = json()) {
  json c = json::parse(slurp(src + "/configs/campaign_acq4000.json"));
  json b = json::parse(slurp(src + "/configs/case4000.json"));
  b["duration_s"] = duration_s;
  c["base"] = b;
  c["name"] = name;
  if (sweep.is_null()) {
    c["cases"] = cases;
  } else {
    c.erase("cases");
    c.erase("dispersions");
    c["sweep"] = sweep;
  }
  const std::string path = dir + "/" + name + ".json";
  std::ofstream(path) << c.dump(1);
  return path;
}

}  // namespace

TEST_CASE("sunsim report --campaign: the success rates and statistics and figures of a campaign", "[report][campaign]") {
  testutil::TempDir tmp;
  REQUIRE(!tmp.path.empty());
  const std::string d = tmp.path;
  const auto run = testutil::run_sunsim("run -q --config " + q(src + "/configs/case4000.json") +
                                        " --set duration_s=600 -o " + q(d));
  REQUIRE(run.status == 0);
  const std::string mc = campaign_file(d, "mc", 6, 3600);
  const std::string sw = campaign_file(
      d, "sweep", 0, 1800, {{"controller.kp_Nm_rad", {0.2, 0.3}}, {"controller.max_rate_rad_s", {0.004, 0.01}}});
  for (const auto& f : {mc, sw}) {
    const auto r = testutil::run_sunsim("campaign -q --config " + q(f) + " -o " + q(d));
    INFO(r.err);
    REQUIRE(r.status == 0);
  }
  const std::string plot = src + "/scripts/plot_campaign.sh";
  const auto p1 = shell(q(plot) + " " + q(d) + " mc 3600", d);
  INFO(p1.err);
  REQUIRE(p1.status == 0);
  const auto p2 = shell(q(plot) + " " + q(d) + " sweep 3600 controller.kp_Nm_rad controller.max_rate_rad_s", d);
  INFO(p2.err);
  REQUIRE(p2.status == 0);
  const std::vector<std::string> figs = {"t_acq_hist",         "t_acq_cdf",          "t_acq_vs_momentum",
                                         "t_acq_vs_sun_angle", "envelope_point_err", "envelope_wheel"};
  for (const std::string name : {"mc", "sweep"})
    for (const auto& f : figs) {
      INFO(name << " " << f);
      CHECK(is_png(d + "/figures/" + name + "/" + f + ".png"));
    }
  CHECK(is_png(d + "/figures/sweep/heat_grid_all.png"));
  CHECK(p1.err.find("note") == std::string::npos);  // the table has initial_sun_angle_deg

  const auto r = testutil::run_sunsim("report -q --dir " + q(d) + " --runs case4000 --campaign mc --campaign sweep");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("campaign figure") == std::string::npos);  // (the run's figures were not drawn: its warning)
  const std::string md = slurp(d + "/report.md");
  const auto at = md.find("## Campaigns");
  REQUIRE(at != std::string::npos);
  const std::string section = md.substr(at);
  CHECK(section.find("### Campaign mc") != std::string::npos);
  CHECK(section.find("### Campaign sweep") != std::string::npos);
  CHECK(section.find("figure missing") == std::string::npos);
  // the campaign file's "set" (campaign_acq4000's interpolated environment), as set for every case
  CHECK(section.find("Set for every case: `environment_interval_s` = 5.") != std::string::npos);
  for (const std::string name : {"mc", "sweep"}) {
    INFO(name);
    const json j = json::parse(slurp(d + "/" + name + ".campaign.json"));
    REQUIRE(j["criteria"].size() == 3);
    for (auto it = j["criteria"].begin(); it != j["criteria"].end(); ++it) {
      const std::string crit = it.key();
      const json& k = it.value();
      INFO(crit);
      const std::string row = "| `" + crit + "` | ";
      const auto rp = section.find(row, section.find("### Campaign " + name));
      REQUIRE(rp != std::string::npos);
      const std::string line = section.substr(rp, section.find('\n', rp) - rp);
      CHECK(line.find(std::to_string(k["successes"].get<long>()) + " / " + std::to_string(k["trials"].get<long>())) !=
            std::string::npos);
      CHECK(line.find(pct(k["rate"].get<double>()) + " %") != std::string::npos);
      CHECK(line.find(pct(k["wilson95"][0].get<double>()) + "–" + pct(k["wilson95"][1].get<double>()) + " %") !=
            std::string::npos);
    }
    for (const auto& f : figs) CHECK(section.find("](figures/" + name + "/" + f + ".png)") != std::string::npos);
  }
  CHECK(section.find("](figures/sweep/heat_grid_all.png)") != std::string::npos);
  // the count of t_acq_1deg_s: the cases that acquired, counted here from the cases table
  {
    std::istringstream csv(slurp(d + "/mc.cases.csv"));
    std::string line;
    std::getline(csv, line);
    std::vector<std::string> head;
    std::stringstream hs(line);
    for (std::string f; std::getline(hs, f, ',');) head.push_back(f);
    const auto col = std::find(head.begin(), head.end(), "t_acq_1deg_s") - head.begin();
    REQUIRE(static_cast<std::size_t>(col) < head.size());
    REQUIRE(std::find(head.begin(), head.end(), "initial_sun_angle_deg") != head.end());
    long acquired = 0, rows = 0;
    while (std::getline(csv, line)) {
      std::vector<std::string> f;
      std::stringstream ls(line);
      for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
      ++rows;
      if (std::stod(f.at(static_cast<std::size_t>(col))) >= 0) ++acquired;
    }
    CHECK(rows == 6);
    const std::string stats_row = "| `t_acq_1deg_s` | s | " + std::to_string(acquired) + " | " +
                                  std::to_string(rows - acquired) + " | ";
    CHECK(section.find(stats_row) != std::string::npos);
  }
  CHECK(section.find("| `initial_sun_angle_deg` | deg | 6 | 0 | ") != std::string::npos);

  SECTION("a missing campaign.json: exit 4 naming it, report.md as it was") {
    const auto bad = testutil::run_sunsim("report -q --dir " + q(d) + " --runs case4000 --campaign mc,nosuch");
    CHECK(bad.status == 4);
    CHECK(bad.err.find(d + "/nosuch.campaign.json") != std::string::npos);
    CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
    CHECK(slurp(d + "/report.md") == md);
  }
  SECTION("a missing figure: a warning naming it, and the section says so") {
    REQUIRE(std::remove((d + "/figures/mc/t_acq_cdf.png").c_str()) == 0);
    const auto w = testutil::run_sunsim("report -q --dir " + q(d) + " --runs case4000 --campaign mc");
    CHECK(w.status == 0);
    CHECK(w.err.find("figures/mc/t_acq_cdf.png") != std::string::npos);
    CHECK(w.err.find("plot_campaign.sh") != std::string::npos);
    CHECK(slurp(d + "/report.md").find("**figure missing: run `scripts/plot_campaign.sh`**") != std::string::npos);
  }
}
