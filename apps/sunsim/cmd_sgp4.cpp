// cmd_sgp4.cpp — `sunsim sgp4 --tle FILE`: SGP4/SDP4 states at the times read on stdin (adcs::Sgp4), and
// `sunsim tle --config RUN.json`: a TLE fitted to a run's initial two-body state (adcs::fit_tle). Argument
// handling and text I/O only; the physics is in src/sgp4.cpp and src/tle.cpp.
//
// sgp4 — input (stdin): one tsince_min per line; blank lines and lines starting with '#' are skipped. Output
// (stdout): `tsince_min x_km y_km z_km vx_km_s vy_km_s vz_km_s` (TEME, 17 significant digits), or
// `tsince_min ERROR <code> <message>` where SGP4 reports an error; after all lines, any error -> NumericalError
// (exit 5) counting them. A malformed stdin line -> DataError (exit 4) naming the line; a bad TLE file ->
// ConfigError (exit 3) with the line/column message; a missing TLE file -> DataError (exit 4).
#include <array>
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "adcs/config.hpp"
#include "adcs/error.hpp"
#include "adcs/orbit.hpp"
#include "adcs/sgp4.hpp"
#include "adcs/text.hpp"
#include "adcs/time.hpp"
#include "adcs/tle.hpp"
#include "adcs/units.hpp"
#include "commands.hpp"

namespace sunsim {
namespace {

std::string g4(double v) {
  char buf[40];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4);
  return std::string(buf, res.ptr);
}

void run_sgp4(const std::string& tle_path, const Context& ctx) {
  const adcs::Tle tle = adcs::read_tle_file(tle_path);
  const adcs::Sgp4 sat(tle);
  if (ctx.verbose) {
    std::cerr << "sunsim sgp4: catalogue " << tle.catalog_number << (tle.name.empty() ? "" : " (" + tle.name + ")")
              << ", epoch " << adcs::format_utc(adcs::jd_to_utc(tle.epoch_utc)) << ", "
              << (sat.deep_space() ? "SDP4 (deep space)" : "SGP4 (near Earth)") << ", WGS-72, opsmode 'i'\n";
  }
  std::string text, out;
  long line = 0, n_times = 0, n_errors = 0;
  std::string first_error;
  while (std::getline(std::cin, text)) {
    ++line;
    const auto tok = adcs::split_blanks(text);
    if (tok.empty() || tok[0].front() == '#') continue;
    double t = 0.0;
    if (tok.size() != 1 || !adcs::parse_double(tok[0], t) || !std::isfinite(t)) {
      std::string shown = text.size() > 200 ? text.substr(0, 200) + "..." : text;
      while (!shown.empty() && (shown.back() == '\r' || shown.back() == '\n')) shown.pop_back();
      throw adcs::DataError("stdin line " + std::to_string(line) +
                            ": expected one finite number 'tsince_min', got '" + shown + "'");
    }
    ++n_times;
    const adcs::Sgp4State s = sat.at_minutes(t);
    out.clear();
    append_17g(out, t);
    if (s.error != 0) {
      out += " ERROR " + std::to_string(s.error) + ' ' + adcs::sgp4_error_message(s.error) + '\n';
      if (n_errors++ == 0) first_error = "first at " + std::string(tok[0]) + " min, stdin line " + std::to_string(line);
    } else {
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        append_17g(out, adcs::units::m_to_km(s.r_i[k]));
      }
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        append_17g(out, adcs::units::m_to_km(s.v_i[k]));
      }
      out += '\n';
    }
    std::cout << out;
  }
  if (std::cin.bad()) throw adcs::DataError("stdin line " + std::to_string(line + 1) + ": read error");
  std::cout.flush();
  if (!std::cout) throw adcs::IoError("sgp4: writing the results to stdout failed");
  if (n_errors > 0) {
    throw adcs::NumericalError("sgp4: SGP4 reported an error at " + std::to_string(n_errors) + " of " +
                               std::to_string(n_times) + " times (" + first_error + ")");
  }
}

struct TleOptions {
  std::string config;
  std::string bstar_text = "0";
  int catalog = 99999;
  std::string name;
  CLI::Option* name_option = nullptr;
};

void run_tle(const TleOptions& o, const Context& ctx) {
  double bstar = 0.0;
  if (!adcs::parse_double(o.bstar_text, bstar) || !std::isfinite(bstar)) {
    throw adcs::ConfigError("--bstar \"" + o.bstar_text + "\" is not a finite number (1/Earth radii, e.g. 1e-4)");
  }
  if (o.catalog < 0 || o.catalog > 99999) {
    throw adcs::ConfigError("--catalog " + std::to_string(o.catalog) + " is outside the allowed range 0 .. 99999");
  }
  const adcs::Scenario sc = load_config_arg(o.config, {}, ctx.data_dir).scenario;  // "-": stdin
  const adcs::OrbitState target = adcs::TwoBodyOrbit(sc.orbit).at(0.0);
  const adcs::JulianDate epoch = adcs::utc_to_jd(sc.epoch_utc);
  const std::string name = o.name_option->count() > 0 ? o.name : sc.name;
  const adcs::Tle fitted = adcs::fit_tle(target.r_i, target.v_i, epoch, bstar, o.catalog, name);
  const std::array<std::string, 2> lines = adcs::format_tle(fitted);
  std::cout << name << '\n' << lines[0] << '\n' << lines[1] << '\n';
  std::cout.flush();
  if (!std::cout) throw adcs::IoError("tle: cannot write to standard output");
  if (!ctx.quiet) {
    // The printed text, read back, against the target at the config's epoch (the TLE epoch is on the format's
    // 1e-8 day grid, at most 0.432 ms away).
    const adcs::Tle printed = adcs::parse_tle(lines[0], lines[1], name);
    const double shift_s = ((epoch.day - printed.epoch_utc.day) + (epoch.frac - printed.epoch_utc.frac)) *
                           adcs::units::seconds_per_day;
    const adcs::Sgp4State p = adcs::Sgp4(printed).at(shift_s);
    const adcs::Sgp4State f = adcs::Sgp4(fitted).at(shift_s);
    std::cerr << "sunsim tle: the printed TLE's SGP4 state is |dr| = " << g4((p.r_i - target.r_i).norm())
              << " m, |dv| = " << g4((p.v_i - target.v_i).norm())
              << " m/s from the config's two-body state at epoch_utc " << adcs::format_utc(sc.epoch_utc)
              << " (the TLE epoch is " << g4(std::abs(shift_s) * 1e3) << " ms " << (shift_s >= 0 ? "before" : "after")
              << " it; the unrounded fit: |dr| = "
              << g4((f.r_i - target.r_i).norm()) << " m, |dv| = " << g4((f.v_i - target.v_i).norm())
              << " m/s; the difference is the text's digits)\n";
  }
}

}  // namespace

void add_sgp4_command(CLI::App& app, Context& ctx) {
  auto tle_path = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "sgp4", "SGP4/SDP4 propagator (Vallado et al. 2006, WGS-72, opsmode 'i'): reads times on stdin, writes the "
              "TEME state of the TLE at each");
  sub->add_option("--tle", *tle_path, "TLE file: an optional name line, then the two element lines")->required();
  sub->footer(
      "Input (stdin): one time per line, tsince_min = minutes from the TLE epoch (may be negative); blank lines and\n"
      "lines starting with # are skipped.\n"
      "Output (stdout), one line per time, numbers with 17 significant digits, one space between:\n"
      "  tsince_min x_km y_km z_km vx_km_s vy_km_s vz_km_s\n"
      "    x, y, z     position in TEME, km\n"
      "    vx, vy, vz  velocity in TEME, km/s\n"
      "  or, where SGP4 reports an error at that time: tsince_min ERROR <code> <message>\n"
      "    (codes 1-6 of Vallado et al. 2006; 6 = decayed); the command goes on and exits 5 at the end.\n"
      "Errors: a malformed stdin line exits 4 (naming the line), a bad TLE exits 3 (line, column, field).\n"
      "Example: printf '0\\n360\\n720\\n' | sunsim sgp4 --tle iss.tle");
  sub->callback([tle_path, &ctx]() { run_sgp4(*tle_path, ctx); });
}

void add_tle_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<TleOptions>();
  CLI::App* sub = app.add_subcommand(
      "tle", "A TLE whose SGP4 state at epoch reproduces a run config's initial two-body orbit state (fit_tle)");
  sub->add_option("-c,--config", o->config, "run configuration (JSON), or - for standard input")
      ->required()
      ->check(config_file_or_stdin());
  sub->add_option("--bstar", o->bstar_text, "B* drag term, 1/Earth radii (default 0)");
  sub->add_option("--catalog", o->catalog, "catalogue number 0 .. 99999 (default 99999)");
  o->name_option = sub->add_option("--name", o->name, "name line (default: the config's name)");
  sub->footer(
      "Output (stdout): three lines, the name and the two element lines (69 characters, checksums). The TLE epoch\n"
      "is the config's epoch_utc rounded to the format's 1e-8 day; the elements are mean elements (WGS-72, opsmode\n"
      "'i') fitted so that SGP4 at the epoch gives the config's r_i, v_i within 1 mm and 1e-6 m/s before the text\n"
      "rounds them. Stderr (unless -q): how far the printed TLE's SGP4 state is from that target, m and m/s.\n"
      "Example: sunsim tle --config configs/case4000.json --bstar 1e-4 > case4000.tle");
  sub->callback([o, &ctx]() { run_tle(*o, ctx); });
}

}  // namespace sunsim
