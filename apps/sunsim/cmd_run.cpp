// cmd_run.cpp — `sunsim run --config FILE`: one simulation run, its CSV, summary JSON and resolved config.
#include <sys/statvfs.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "adcs/config.hpp"
#include "adcs/error.hpp"
#include "adcs/igrf.hpp"
#include "adcs/output.hpp"
#include "adcs/simulation.hpp"
#include "adcs/time.hpp"
#include "adcs/units.hpp"
#include "commands.hpp"

namespace sunsim {
namespace {

struct RunOpts {
  std::string config;
  std::string output_dir;
  CLI::Option* output_dir_opt = nullptr;
  std::vector<std::string> sets;
  bool print_config = false;
};

struct Progress {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::string name;
};

void progress_bar(double frac, double t, void* user) {
  auto* p = static_cast<Progress*>(user);
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - p->start).count();
  const double rem = frac > 0.01 ? el * (1 - frac) / frac : 0;
  const int width = 30, fill = static_cast<int>(frac * width + 0.5);
  std::fprintf(stderr, "\r%s [%.*s%*s] %3.0f%%  t = %7.0f s  elapsed %5.1f s  remaining %5.1f s", p->name.c_str(),
               fill, "##############################", width - fill, "", frac * 100, t, el, rem);
  std::fflush(stderr);
}

/// Checked before the run starts. An existing folder must be writable (probed by creating and removing a file:
/// access() says yes to root on a read-only mount). A missing folder is created when its parent exists (like
/// mkdir, not mkdir -p: a mistyped path fails instead of growing a tree). Returns true if it created the folder.
bool ensure_output_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw adcs::IoError("output folder: empty path");
  std::error_code ec;
  bool created = false;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw adcs::IoError("output folder \"" + dir + "\" exists and is not a folder");
  } else {
    fs::path parent = fs::path(dir).parent_path();
    if (parent.empty()) parent = ".";
    if (!fs::is_directory(parent, ec))
      throw adcs::IoError("output folder \"" + dir + "\" does not exist and its parent \"" + parent.string() +
                          (fs::exists(parent, ec) ? "\" is not a folder" : "\" does not exist") +
                          " (sunsim creates only the last folder of the path)");
    if (!fs::create_directory(dir, ec) || ec)
      throw adcs::IoError("output folder \"" + dir + "\" cannot be created: " + ec.message());
    created = true;
  }
  std::string probe = dir + "/.sunsim-probe-XXXXXX";
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) {
    const int e = errno;
    if (created) ::rmdir(dir.c_str());
    throw adcs::IoError("output folder \"" + dir + "\" is not writable: " + std::strerror(e));
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return created;
}

/// An acquisition time for the end summary: "t = 123.4 s", or "never" (the summary's -1).
std::string acq_text(double t) {
  if (t < 0) return "never";
  char buf[40];
  std::snprintf(buf, sizeof buf, "t = %.1f s", t);
  return buf;
}

/// A run whose CSV cannot fit is refused before it starts: 400 bytes a row is below any real row (~800).
void check_free_space(const std::string& dir, const adcs::Scenario& sc) {
  struct statvfs fs {};
  if (::statvfs(dir.c_str(), &fs) != 0) return;  // unknown: the writes will tell
  const double rows = std::floor(sc.duration / sc.output_dt) + 2;
  const double need = rows * 400.0, avail = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
  if (need > avail) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the CSV needs at least %.3g MB (%.0f rows), only %.3g MB are free", need / 1e6,
                  rows, avail / 1e6);
    throw adcs::IoError("output folder \"" + dir + "\": " + buf + " (a longer output_interval_s writes fewer rows)");
  }
}

/// The run and its three files, which land together or not at all.
void run_to_files(const adcs::RunConfig& rc, const adcs::IgrfModel& igrf, const Context& ctx) {
  const adcs::Scenario& sc = rc.scenario;
  const std::string base = rc.output_dir + "/" + sc.name;
  const bool tty = !ctx.quiet && ::isatty(STDERR_FILENO);
  Progress prog;
  prog.name = sc.name;
  adcs::RunOptions ropt;
  ropt.stop = &g_stop;
  if (tty) {
    ropt.progress = progress_bar;
    ropt.progress_user = &prog;
  }

  adcs::CsvWriter csv(base + ".csv", sc, adcs::sun_direction(sc));
  adcs::Summary sum;
  try {
    sum = adcs::run_simulation(sc, igrf, csv, ropt);
  } catch (...) {
    if (tty) std::fputc('\n', stderr);
    throw;  // csv is discarded (its temporary removed) by its destructor
  }
  if (tty) std::fprintf(stderr, "\r%*s\r", 110, "");
  // The files land together: CSV, summary, resolved config.
  adcs::AtomicFile summary(base + ".summary.json"), echo(base + ".config.json");
  summary.write(adcs::summary_to_json(sum, sc));
  echo.write(rc.resolved_json);
  csv.commit();
  try {
    summary.commit();
    echo.commit();
  } catch (...) {
    std::remove((base + ".csv").c_str());
    std::remove((base + ".summary.json").c_str());
    throw;
  }

  if (!ctx.quiet) {
    using adcs::units::rad_to_deg;
    using adcs::units::rad_s_to_rpm;
    std::fprintf(stderr,
                 "%s: %.0f s simulated in %.2f s wall (%ld control steps, %ld integrator steps)\n"
                 "  pointing < 1 deg from %s, < 0.1 deg from %s; final error %.2e deg\n"
                 "  wheel speed: max %.1f RPM (limit %.0f), norm at end %.3g RPM; saturated %.0f s\n"
                 "  outputs: %s.csv, %s.summary.json, %s.config.json\n",
                 sc.name.c_str(), sc.duration, sum.wall_s, sum.control_steps, sum.steps,
                 acq_text(sum.t_acq_1deg).c_str(), acq_text(sum.t_acq_0p1deg).c_str(),
                 rad_to_deg(sum.final_point_err), rad_s_to_rpm(sum.max_wheel_speed), rad_s_to_rpm(sc.wheels.Omega_max), rad_s_to_rpm(sum.wheel_speed_norm_end), sum.wheel_saturated_time,
                 base.c_str(), base.c_str(), base.c_str());
  }
}

void execute(const RunOpts& o, Context& ctx) {
  // --output-dir is an override of output_dir like --set, so the resolved config echoes where the run went
  std::vector<std::string> sets = o.sets;
  if (o.output_dir_opt && o.output_dir_opt->count() > 0) {
    try {
      sets.push_back("output_dir=" + nlohmann::json(o.output_dir).dump());
    } catch (const nlohmann::json::exception&) {  // the resolved config is JSON: the path must be UTF-8 text
      throw adcs::ConfigError("--output-dir \"" + o.output_dir + "\": not valid UTF-8 text");
    }
  }
  adcs::RunConfig rc = load_config_arg(o.config, sets, ctx.data_dir);  // "-": stdin
  if (o.print_config) {
    std::cout << rc.resolved_json;
    return;
  }
  const adcs::Scenario& sc = rc.scenario;
  const adcs::IgrfModel igrf = adcs::IgrfModel::load(rc.igrf_coeffs);
  const std::string warning = adcs::check_run_dates(rc, igrf, o.config);
  if (!warning.empty() && !ctx.quiet) std::cerr << "sunsim: warning: " << warning << "\n";
  catch_stop_signals();
  const bool created = ensure_output_dir(rc.output_dir);
  try {
    check_free_space(rc.output_dir, sc);
    run_to_files(rc, igrf, ctx);
  } catch (const adcs::Interrupted& e) {
    if (created) ::rmdir(rc.output_dir.c_str());  // only if empty
    ctx.stop_signal = g_stop;
    throw adcs::Interrupted(std::string(g_stop == SIGTERM ? "SIGTERM" : "SIGINT") + ": " + e.what());
  } catch (...) {
    if (created) ::rmdir(rc.output_dir.c_str());
    throw;
  }
}

}  // namespace

void add_run_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<RunOpts>();
  CLI::App* sub = app.add_subcommand("run", "Simulate one run of Sun-acquisition mode from a JSON config");
  sub->add_option("-c,--config", o->config,
                  "Run config (JSON), - for stdin; see configs/ and the README's config reference")
      ->required()
      ->check(config_file_or_stdin());
  o->output_dir_opt =
      sub->add_option("-o,--output-dir", o->output_dir,
                      "Output folder (overrides the config's output_dir); created if missing when its parent exists")
          ->check(CLI::Validator(
              [](std::string& v) { return v.empty() ? std::string("must not be empty") : std::string(); }, "DIR",
              "non-empty"));
  sub->add_option("--set", o->sets, "Override a config key: key.path=value (JSON value), repeatable");
  sub->add_flag("--print-config", o->print_config, "Print the resolved config (defaults filled in) and exit");
  sub->callback([o, &ctx] { execute(*o, ctx); });
}

}  // namespace sunsim
