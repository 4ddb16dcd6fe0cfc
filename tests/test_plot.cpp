// test_plot.cpp — the figures (scripts/plot.sh, gnuplot) and the generated report (`sunsim report`), end to end
// with the real binary on two short runs (600 s of case4000 and case6000: a second of simulation each).
//
// 1. plot.sh OUTDIR case4000 case6000 exits 0 and writes every figure of both runs, fig01..fig16, and the five
//    comparison figures, as non-empty PNG (by signature) and PDF (by signature). These runs have no eclipse and
//    no disturbance torques: fig17 and fig18 are not drawn, and a note on stderr says so.
// 2. sunsim report writes report.md (no report.md.tmp left), which names both runs, quotes their metrics as
//    the summaries hold them and embeds every PNG by its relative path.
// 3. Failures are clear: a CSV without the column point_err_deg makes plot.sh exit non-zero with a message
//    naming the column (and nothing is drawn); a missing CSV is named; report without a summary exits 4 (data
//    error) naming the file.
// 4. The environment figures: a 2-h run of case4000_env (its first eclipse entry is at about 3930 s, which the
//    test checks in the CSV) gets fig01..fig18, fig17_disturbances and fig18_shadow included. The same CSV with
//    the environment columns removed (as an older sunsim wrote it) still gets fig01..fig16, exit 0, with a
//    warning naming sun_fraction and tau_gg_x_Nm, and no fig17 / fig18.
// Needs gnuplot (scripts/setup.sh installs gnuplot-nox). Takes a few seconds.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using testutil::slurp;

/// Runs a shell command, stdout and stderr captured.
testutil::CommandResult run_shell(const std::string& cmd, const std::string& scratch) {
  const std::string out = scratch + "/cmd.out", err = scratch + "/cmd.err";
  const int raw = std::system((cmd + " >'" + out + "' 2>'" + err + "'").c_str());
  testutil::CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

using testutil::q;
using testutil::TempDir;

/// A short run (600 s unless told) of configs/NAME.json into `dir`.
void short_run(const std::string& name, const std::string& dir, int duration_s = 600) {
  const auto r = testutil::run_sunsim("run --config " + q(std::string(SUNSIM_SOURCE_DIR) + "/configs/" + name + ".json") +
                                      " --set duration_s=" + std::to_string(duration_s) + " --quiet -o " + q(dir));
  INFO(r.err);
  REQUIRE(r.status == 0);
  REQUIRE(testutil::file_exists(dir + "/" + name + ".csv"));
}

const std::vector<std::string> run_figures = {
    "fig01_sun_eci",    "fig02_true_anomaly", "fig03_sun_body",      "fig04_point_err",  "fig05_body_rate",
    "fig06_wheel_torque", "fig07_wheel_speed", "fig08_wheel_momentum", "fig09_field_body", "fig10_field_norm",
    "fig11_mtq_torque", "fig12_mtq_dipole",   "fig13_euler_eci",     "fig14_euler_pef",  "fig15_saturation",
    "fig16_momentum_total"};
const std::vector<std::string> env_figures = {"fig17_disturbances", "fig18_shadow"};
const std::vector<std::string> compare_figures = {"compare_point_err", "compare_wheel_speed_norm",
                                                  "compare_wheel_momentum", "compare_momentum_total",
                                                  "compare_saturation"};

/// The file starts with `magic` (and so is not empty).
bool starts_with(const std::string& path, const std::string& magic) {
  std::ifstream in(path, std::ios::binary);
  std::string head(magic.size(), '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  return in && head == magic;
}

std::string g(double v, int sig) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", sig, v);
  return buf;
}

}  // namespace

TEST_CASE("plot.sh draws every figure of two short runs and sunsim report embeds them", "[plot]") {
  TempDir tmp;
  REQUIRE(!tmp.path.empty());
  short_run("case4000", tmp.path);
  short_run("case6000", tmp.path);

  const std::string plot = std::string(SUNSIM_SOURCE_DIR) + "/scripts/plot.sh";
  const auto p = run_shell(q(plot) + " " + q(tmp.path) + " case4000 case6000", tmp.path);
  INFO("plot.sh stderr:\n" << p.err);
  REQUIRE(p.status == 0);

  std::vector<std::string> pngs;  // relative to the output folder
  for (const std::string run : {"case4000", "case6000"})
    for (const auto& f : run_figures) pngs.push_back("figures/" + run + "/" + f);
  for (const auto& f : compare_figures) pngs.push_back("figures/" + f);
  for (const auto& base : pngs) {
    INFO(base);
    CHECK(starts_with(tmp.path + "/" + base + ".png", "\x89PNG\r\n\x1a\n"));
    CHECK(starts_with(tmp.path + "/" + base + ".pdf", "%PDF-"));
    CHECK(fs::file_size(tmp.path + "/" + base + ".png") > 10000);  // a drawn figure, not an empty canvas
  }
  // No eclipse, no disturbance torques: figs 17-18 skipped, with a note (not an error).
  for (const std::string run : {"case4000", "case6000"}) {
    INFO(run);
    for (const auto& f : env_figures) {
      CHECK_FALSE(testutil::file_exists(tmp.path + "/figures/" + run + "/" + f + ".png"));
      CHECK_FALSE(testutil::file_exists(tmp.path + "/figures/" + run + "/" + f + ".pdf"));
    }
    CHECK(p.err.find("note: run \"" + run + "\": fig17_disturbances") != std::string::npos);
    CHECK(p.err.find("note: run \"" + run + "\": fig18_shadow") != std::string::npos);
  }
  CHECK(p.err.find("warning") == std::string::npos);

  const auto r = testutil::run_sunsim("report --dir " + q(tmp.path) + " --runs case4000,case6000 --quiet");
  INFO("report stderr:\n" << r.err);
  REQUIRE(r.status == 0);
  REQUIRE(testutil::file_exists(tmp.path + "/report.md"));
  CHECK_FALSE(testutil::file_exists(tmp.path + "/report.md.tmp"));
  const std::string md = slurp(tmp.path + "/report.md");
  CHECK(md.find("figure missing") == std::string::npos);
  for (const auto& base : pngs) {
    INFO(base);
    CHECK(md.find("](" + base + ".png)") != std::string::npos);
  }
  // Both runs, their metrics as the summaries hold them, the parameter that differs.
  for (const std::string run : {"case4000", "case6000"}) {
    const auto s = nlohmann::json::parse(slurp(tmp.path + "/" + run + ".summary.json"));
    INFO(run);
    CHECK(md.find("| " + run) != std::string::npos);
    CHECK(md.find("| " + g(s.at("max_wheel_rpm").get<double>(), 6) + " |") != std::string::npos);
    CHECK(md.find("| " + g(s.at("final_point_err_deg").get<double>(), 3) + " |") != std::string::npos);
    CHECK(md.find(g(s.at("rhs_evals").get<double>(), 10)) != std::string::npos);
  }
  CHECK(md.find("| `wheels.max_speed_rpm` | **4000.0** | **6000.0** |") != std::string::npos);
  CHECK(md.find("`t_acq_1deg_s`") != std::string::npos);
  CHECK(md.find("IGRF-13") != std::string::npos);
}

TEST_CASE("plot.sh draws the disturbance and shadow figures of an env run, and an older CSV still plots", "[plot]") {
  TempDir tmp;
  REQUIRE(!tmp.path.empty());
  const std::string dir = tmp.path;
  short_run("case4000_env", dir, 7200);
  // The run has an eclipse entry (a sunlit row followed by one in shadow) and a non-zero gravity-gradient torque.
  const auto entry = run_shell(
      "awk -F, '/^#/ {next} !h {h = 1; for (i = 1; i <= NF; i++) {if ($i == \"sun_fraction\") k = i; "
      "if ($i == \"tau_gg_y_Nm\") g = i}; next} {if (p == 1 && $k < 1 && !e) e = $1; if ($g != 0) n = 1; p = $k} "
      "END {print e + 0, n + 0}' " + q(dir + "/case4000_env.csv"),
      dir);
  REQUIRE(entry.status == 0);
  INFO("first eclipse entry (s), gravity gradient non-zero: " << entry.out);
  std::istringstream fields(entry.out);
  double t_entry = 0;
  int gg_nonzero = 0;
  REQUIRE(fields >> t_entry >> gg_nonzero);
  REQUIRE(gg_nonzero == 1);
  REQUIRE(t_entry > 0);
  REQUIRE(t_entry < 7200 - 60);  // the zoom (15 s before, the penumbra, 15 s after) fits in the run

  const std::string plot = std::string(SUNSIM_SOURCE_DIR) + "/scripts/plot.sh";
  SECTION("CSV with the environment columns: fig01..fig18") {
    const auto p = run_shell(q(plot) + " " + q(dir) + " case4000_env", dir);
    INFO("plot.sh stderr:\n" << p.err);
    REQUIRE(p.status == 0);
    CHECK(p.err.find("warning") == std::string::npos);
    CHECK(p.err.find("not drawn") == std::string::npos);
    std::vector<std::string> figs = run_figures;
    figs.insert(figs.end(), env_figures.begin(), env_figures.end());
    for (const auto& f : figs) {
      const std::string base = dir + "/figures/case4000_env/" + f;
      INFO(base);
      CHECK(starts_with(base + ".png", "\x89PNG\r\n\x1a\n"));
      CHECK(starts_with(base + ".pdf", "%PDF-"));
      CHECK(fs::file_size(base + ".png") > 10000);
    }
  }
  SECTION("CSV of an older sunsim (no environment columns): fig01..fig16, a warning, exit 0") {
    const auto cut = run_shell(
        "awk -F, -v OFS=, '/^#/ {print; next} !h {h = 1; for (i = 1; i <= NF; i++) if ($i == \"sun_fraction\" || "
        "$i ~ /^tau_(gg|rmd|aero|srp|dist)_/ || $i ~ /^s_i_/) d[i] = 1} "
        "{s = \"\"; for (i = 1; i <= NF; i++) if (!(i in d)) s = s (s == \"\" ? \"\" : \",\") $i; print s}' " +
            q(dir + "/case4000_env.csv") + " > " + q(dir + "/old.csv") + " && cp " + q(dir + "/case4000_env.summary.json") +
            " " + q(dir + "/old.summary.json") + " && cp " + q(dir + "/case4000_env.config.json") + " " +
            q(dir + "/old.config.json"),
        dir);
    REQUIRE(cut.status == 0);
    const std::string old = slurp(dir + "/old.csv");
    REQUIRE(old.find(",sun_fraction") == std::string::npos);  // the header (a comment line names it too)
    REQUIRE(old.find(",tau_gg_x_Nm") == std::string::npos);

    const auto p = run_shell(q(plot) + " " + q(dir) + " old", dir);
    INFO("plot.sh stderr:\n" << p.err);
    REQUIRE(p.status == 0);
    CHECK(p.err.find("warning: " + dir + "/old.csv: no column \"sun_fraction\"") != std::string::npos);
    CHECK(p.err.find("tau_gg_x_Nm") != std::string::npos);
    for (const auto& f : run_figures) {
      INFO(f);
      CHECK(starts_with(dir + "/figures/old/" + f + ".png", "\x89PNG\r\n\x1a\n"));
      CHECK(starts_with(dir + "/figures/old/" + f + ".pdf", "%PDF-"));
    }
    for (const auto& f : env_figures) CHECK_FALSE(testutil::file_exists(dir + "/figures/old/" + f + ".png"));
  }
}

TEST_CASE("plot.sh and sunsim report fail clearly on missing inputs", "[plot]") {
  TempDir tmp;
  REQUIRE(!tmp.path.empty());
  short_run("case4000", tmp.path);
  const std::string plot = std::string(SUNSIM_SOURCE_DIR) + "/scripts/plot.sh";

  SECTION("a CSV without point_err_deg: non-zero exit naming the column, nothing drawn") {
    // broken.* = case4000.* with the column point_err_deg removed (found by its header name).
    const std::string dir = tmp.path;
    const auto cut = run_shell(
        "awk -F, -v OFS=, '/^#/ {print; next} !h {h = 1; for (i = 1; i <= NF; i++) if ($i == \"point_err_deg\") k = i} "
        "{s = \"\"; for (i = 1; i <= NF; i++) if (i != k) s = s (s == \"\" ? \"\" : \",\") $i; print s}' " +
            q(dir + "/case4000.csv") + " > " + q(dir + "/broken.csv") + " && cp " + q(dir + "/case4000.summary.json") +
            " " + q(dir + "/broken.summary.json") + " && cp " + q(dir + "/case4000.config.json") + " " +
            q(dir + "/broken.config.json"),
        tmp.path);
    REQUIRE(cut.status == 0);
    REQUIRE(slurp(dir + "/broken.csv").find("point_err_deg") == std::string::npos);

    const auto p = run_shell(q(plot) + " " + q(dir) + " broken", tmp.path);
    INFO(p.err);
    CHECK(p.status != 0);
    CHECK(p.err.find("missing column \"point_err_deg\"") != std::string::npos);
    CHECK_FALSE(testutil::file_exists(dir + "/figures/broken/fig04_point_err.png"));
  }
  SECTION("a missing CSV is named") {
    const auto p = run_shell(q(plot) + " " + q(tmp.path) + " case4000 nosuchrun", tmp.path);
    INFO(p.err);
    CHECK(p.status != 0);
    CHECK(p.err.find("nosuchrun.csv") != std::string::npos);
  }
  SECTION("sunsim report without a summary: data error naming the file") {
    const auto r = testutil::run_sunsim("report --dir " + q(tmp.path) + " --runs case4000,nosuchrun");
    INFO(r.err);
    CHECK(r.status == 4);
    CHECK(r.err.find("nosuchrun.summary.json") != std::string::npos);
    CHECK_FALSE(testutil::file_exists(tmp.path + "/report.md"));
  }
}

TEST_CASE("plot_modes.sh draws the modes figures of a realistic run and sunsim report adds its section", "[plot]") {
  TempDir tmp;
  REQUIRE(!tmp.path.empty());
  const std::string dir = tmp.path;
  short_run("realistic4000", dir, 1800);  // DETUMBLE all along: one mode, the momentum falling
  short_run("case4000", dir, 600);        // no modes
  const std::string plot = std::string(SUNSIM_SOURCE_DIR) + "/scripts/plot_modes.sh";
  const auto p = run_shell(q(plot) + " " + q(dir) + " realistic4000", dir);
  INFO("plot_modes.sh stderr:\n" << p.err);
  REQUIRE(p.status == 0);
  CHECK(p.err.find("any coil law (field geometry, best attitude, coil torques only)") != std::string::npos);
  CHECK(p.err.find("the same with the gravity-gradient torque helping at its largest") != std::string::npos);
  for (const char* f : {"fig19_modes", "fig20_sensors", "fig21_momentum_bound", "fig22_pointing_bound"}) {
    const std::string base = dir + "/figures/realistic4000/" + f;
    INFO(base);
    CHECK(starts_with(base + ".png", "\x89PNG\r\n\x1a\n"));
    CHECK(starts_with(base + ".pdf", "%PDF-"));
    CHECK(fs::file_size(base + ".png") > 10000);
  }
  // a run without modes is refused by name; so is a CSV without a column it needs
  const auto no_modes = run_shell(q(plot) + " " + q(dir) + " case4000", dir);
  CHECK(no_modes.status != 0);
  CHECK(no_modes.err.find("has no flight-software modes") != std::string::npos);
  const auto cut = run_shell("sed '/^t_s,/ s/,meas_b_b_z_nT,/,meas_b_b_q_nT,/' " + q(dir + "/realistic4000.csv") + " > " +
                                 q(dir + "/cut.csv") + " && cp " + q(dir + "/realistic4000.config.json") + " " +
                                 q(dir + "/cut.config.json"),
                             dir);
  REQUIRE(cut.status == 0);
  const auto bad = run_shell(q(plot) + " " + q(dir) + " cut", dir);
  CHECK(bad.status != 0);
  CHECK(bad.err.find("missing column \"meas_b_b_z_nT\"") != std::string::npos);

  const auto r = testutil::run_sunsim("report --dir " + q(dir) + " --runs case4000,realistic4000 --quiet");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string md = slurp(dir + "/report.md");
  CHECK(md.find("### Flight-software modes: realistic4000") != std::string::npos);
  CHECK(md.find("### Flight-software modes: case4000") == std::string::npos);
  // what each run's config switches on, from the resolved configs
  CHECK(md.find("| orbit | two-body | SGP4 (TLE) |") != std::string::npos);
  CHECK(md.find("| sensors | ideal | realistic |") != std::string::npos);
  CHECK(md.find("| flight-software modes | off | on |") != std::string::npos);
  CHECK(md.find("| detumbled (end of DETUMBLE) | -1.0 s") != std::string::npos);  // still detumbling at 1800 s
  CHECK(md.find("(figures/realistic4000/fig21_momentum_bound.png)") != std::string::npos);
  CHECK(md.find("fig21_momentum_bound.pdf) — **figure missing") == std::string::npos);
}
