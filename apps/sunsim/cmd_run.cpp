// cmd_run.cpp — `sunsim run --config FILE`: one simulation run, its CSV, summary JSON and resolved config.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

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

volatile std::sig_atomic_t g_stop = 0;  // set by SIGINT/SIGTERM; the run loop polls it
extern "C" void on_signal(int) { g_stop = 1; }

struct RunOpts {
  std::string config;
  std::string output_dir;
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

void ensure_output_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw adcs::IoError("output folder \"" + dir + "\" does not exist and cannot be created: " + ec.message());
  if (::access(dir.c_str(), W_OK) != 0) throw adcs::IoError("output folder \"" + dir + "\" is not writable");
}

void execute(const RunOpts& o, const Context& ctx) {
  adcs::RunConfig rc = adcs::load_run_config(o.config, o.sets, ctx.data_dir);
  if (!o.output_dir.empty()) rc.output_dir = o.output_dir;
  if (o.print_config) {
    std::cout << rc.resolved_json;
    return;
  }
  const adcs::Scenario& sc = rc.scenario;
  const adcs::IgrfModel igrf = adcs::IgrfModel::load(rc.igrf_coeffs);
  const adcs::JulianDate jd0 = adcs::utc_to_jd(sc.epoch_utc);
  const double y0 = adcs::decimal_year(jd0), y1 = adcs::decimal_year(adcs::jd_add_seconds(jd0, sc.duration));
  if (y0 < igrf.first_epoch() || y1 > igrf.max_date())
    throw adcs::ConfigError(o.config + ": epoch_utc / duration_s: the run spans decimal years " + std::to_string(y0) +
                            " to " + std::to_string(y1) + ", outside the range of \"" + rc.igrf_coeffs + "\" (" +
                            std::to_string(igrf.first_epoch()) + " to " + std::to_string(igrf.max_date()) + ")");
  if (igrf.in_extrapolation(y1) && !ctx.quiet)
    std::cerr << "sunsim: warning: the run reaches " << y1 << ", beyond the table's secular-variation interval; "
              << "the field is extrapolated\n";
  ensure_output_dir(rc.output_dir);
  const std::string base = rc.output_dir + "/" + sc.name;

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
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
  summary.commit();
  echo.commit();

  if (!ctx.quiet) {
    using adcs::units::rad_to_deg;
    using adcs::units::rad_s_to_rpm;
    std::fprintf(stderr,
                 "%s: %.0f s simulated in %.2f s wall (%ld control steps, %ld integrator steps)\n"
                 "  pointing < 1 deg from t = %.1f s, < 0.1 deg from t = %.1f s; final error %.2e deg\n"
                 "  wheel speed: max %.1f RPM (limit %.0f), norm at end %.3g RPM; saturated %.0f s\n"
                 "  outputs: %s.csv, %s.summary.json, %s.config.json\n",
                 sc.name.c_str(), sc.duration, sum.wall_s, sum.control_steps, sum.steps, sum.t_acq_1deg,
                 sum.t_acq_0p1deg, rad_to_deg(sum.final_point_err), rad_s_to_rpm(sum.max_wheel_speed),
                 rad_s_to_rpm(sc.wheels.Omega_max), rad_s_to_rpm(sum.wheel_speed_norm_end), sum.wheel_saturated_time,
                 base.c_str(), base.c_str(), base.c_str());
  }
}

}  // namespace

void add_run_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<RunOpts>();
  CLI::App* sub = app.add_subcommand("run", "Simulate one run of Sun-acquisition mode from a JSON config");
  sub->add_option("-c,--config", o->config, "Run config (JSON); see configs/ and the README's config reference")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--output-dir", o->output_dir, "Output folder (overrides the config's output_dir)");
  sub->add_option("--set", o->sets, "Override a config key: key.path=value (JSON value), repeatable");
  sub->add_flag("--print-config", o->print_config, "Print the resolved config (defaults filled in) and exit");
  sub->callback([o, &ctx] { execute(*o, ctx); });
}

}  // namespace sunsim
