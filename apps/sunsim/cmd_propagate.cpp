// cmd_propagate.cpp — `sunsim propagate`: two-body orbit from Keplerian elements, printed as CSV
// (adcs::TwoBodyOrbit). Argument handling and formatting only: every flag is read as text and checked here, so a
// bad value is an adcs::ConfigError (exit 3) naming the flag, the value and the allowed range.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "adcs/config.hpp"
#include "adcs/error.hpp"
#include "adcs/orbit.hpp"
#include "adcs/time.hpp"
#include "adcs/units.hpp"
#include "commands.hpp"

namespace sunsim {
namespace {

constexpr double earth_radius_km = 6378.137;      // WGS84 a: the perigee floor of adcs::TwoBodyOrbit
constexpr long long max_rows = 10'000'000;         // a guard against a mistyped --dt
constexpr const char* default_epoch = "2020-06-04T11:00:00";  // the assignment's worked example

// Shortest text that round-trips the double (std::to_chars without precision).
std::string shortest(double x) {
  std::array<char, 40> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), res.ptr);
}

// Parses the whole of `text` as a finite double; `what` is the flag's name and allowed range for the message.
double parse_number(const std::string& flag, const std::string& text, const std::string& range) {
  std::size_t first = 0, last = text.size();
  while (first < last && (text[first] == ' ' || text[first] == '\t')) ++first;
  while (last > first && (text[last - 1] == ' ' || text[last - 1] == '\t')) --last;
  if (first < last && text[first] == '+') ++first;  // from_chars takes no leading '+'
  double value = 0.0;
  const auto res = std::from_chars(text.data() + first, text.data() + last, value);
  if (first == last || res.ec != std::errc() || res.ptr != text.data() + last || !std::isfinite(value)) {
    throw adcs::ConfigError(flag + " \"" + text + "\" is not a finite number (allowed: " + range + ")");
  }
  return value;
}

struct Flag {
  Flag(std::string flag_name, std::string value_name, std::string allowed)
      : name(std::move(flag_name)), type(std::move(value_name)), range(std::move(allowed)) {}
  std::string name;
  std::string type;  // shown in --help, e.g. KM
  std::string range;
  std::string text;
  CLI::Option* option = nullptr;
  bool given() const { return option != nullptr && option->count() > 0; }
  double value() const { return parse_number(name, text, range); }
};

struct PropagateArgs {
  Flag a_km{"--a-km", "KM", "finite, > 0, perigee a(1 - e) above 6378.137 km"};
  Flag e{"--e", "E", "0 <= e < 1"};
  Flag i_deg{"--i-deg", "DEG", "finite"};
  Flag raan_deg{"--raan-deg", "DEG", "finite"};
  Flag argp_deg{"--argp-deg", "DEG", "finite"};
  Flag mean_deg{"--mean-anomaly-deg", "DEG", "finite"};
  Flag true_deg{"--true-anomaly-deg", "DEG", "finite"};
  Flag epoch{"--epoch", "UTC", "YYYY-MM-DDThh:mm:ss[.fff][Z]"};
  Flag times{"--times", "S,S,...", "comma-separated finite seconds from the epoch, e.g. 0,60,120"};
  Flag t0{"--t0", "S", "finite, <= --t1"};
  Flag t1{"--t1", "S", "finite, >= --t0"};
  Flag dt{"--dt", "S", "finite, > 0"};
  std::string config;  // a run config: the orbit and the epoch come from it
  CLI::Option* config_option = nullptr;
};

std::vector<double> parse_times(const Flag& flag) {
  std::vector<double> out;
  std::size_t start = 0;
  const std::string& s = flag.text;
  while (true) {
    const std::size_t comma = s.find(',', start);
    const std::string token = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    try {
      out.push_back(parse_number(flag.name, token, flag.range));
    } catch (const adcs::ConfigError&) {
      throw adcs::ConfigError(flag.name + " \"" + s + "\": item " + std::to_string(out.size() + 1) + " \"" + token +
                              "\" is not a finite number (allowed: " + flag.range + ")");
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::vector<double> sample_times(const PropagateArgs& args) {
  const bool grid_any = args.t0.given() || args.t1.given() || args.dt.given();
  if (args.times.given() && grid_any) {
    throw adcs::ConfigError("give either --times or --t0/--t1/--dt, not both");
  }
  if (args.times.given()) return parse_times(args.times);
  if (!grid_any) {
    throw adcs::ConfigError("no sample times: give --times 0,60,120 or --t0 T0 --t1 T1 --dt DT (seconds from the epoch)");
  }
  for (const Flag* f : {&args.t0, &args.t1, &args.dt}) {
    if (!f->given()) throw adcs::ConfigError(f->name + " is missing: --t0, --t1 and --dt go together");
  }
  const double t0 = args.t0.value(), t1 = args.t1.value(), dt = args.dt.value();
  if (!(dt > 0.0)) throw adcs::ConfigError("--dt " + args.dt.text + " is outside the allowed range (> 0 s)");
  if (t1 < t0) {
    throw adcs::ConfigError("--t1 " + args.t1.text + " is before --t0 " + args.t0.text + " (allowed: t1 >= t0)");
  }
  // Rows t0 + k dt for k = 0 .. floor((t1 - t0) / dt), with a relative slack so that t1 itself is not lost to
  // rounding (0, 0.1, ..., 1.0 has 11 rows). Times are computed from k, not accumulated.
  const double steps = std::floor((t1 - t0) / dt * (1.0 + 1e-12) + 1e-9);
  if (steps + 1.0 > static_cast<double>(max_rows)) {
    throw adcs::ConfigError("--t0/--t1/--dt give " + shortest(steps + 1.0) + " rows; at most " +
                            std::to_string(max_rows) + " are allowed (increase --dt)");
  }
  std::vector<double> out;
  const auto n = static_cast<long long>(steps);
  out.reserve(static_cast<std::size_t>(n + 1));
  for (long long k = 0; k <= n; ++k) out.push_back(std::min(t0 + static_cast<double>(k) * dt, t1));
  return out;
}

adcs::KeplerElements elements(const PropagateArgs& args) {
  for (const Flag* f : {&args.a_km, &args.e, &args.i_deg, &args.raan_deg, &args.argp_deg}) {
    if (!f->given()) throw adcs::ConfigError(f->name + " is missing (allowed: " + f->range + ")");
  }
  if (args.mean_deg.given() == args.true_deg.given()) {
    throw adcs::ConfigError(std::string(args.mean_deg.given() ? "both --mean-anomaly-deg and"
                                                               : "neither --mean-anomaly-deg nor") +
                            " --true-anomaly-deg given: give exactly one (the initial anomaly, degrees)");
  }
  const double a_km = args.a_km.value();
  if (!(a_km > 0.0)) throw adcs::ConfigError("--a-km " + args.a_km.text + " is outside the allowed range (> 0 km)");
  const double e = args.e.value();
  if (!(e >= 0.0 && e < 1.0)) {
    throw adcs::ConfigError("--e " + args.e.text + " is outside the allowed range [0, 1) (elliptic orbits only)");
  }
  if (!(a_km * (1.0 - e) > earth_radius_km)) {
    throw adcs::ConfigError("--a-km " + args.a_km.text + " with --e " + args.e.text + ": perigee radius a(1 - e) = " +
                            shortest(a_km * (1.0 - e)) + " km is not above the Earth's radius " +
                            shortest(earth_radius_km) + " km");
  }
  adcs::KeplerElements el;
  el.a = adcs::units::km_to_m(a_km);
  el.e = e;
  el.i = adcs::units::deg_to_rad(args.i_deg.value());
  el.raan = adcs::units::deg_to_rad(args.raan_deg.value());
  el.argp = adcs::units::deg_to_rad(args.argp_deg.value());
  if (args.mean_deg.given()) {
    el.kind = adcs::AnomalyKind::mean;
    el.anomaly = adcs::units::deg_to_rad(args.mean_deg.value());
  } else {
    el.kind = adcs::AnomalyKind::true_anomaly;
    el.anomaly = adcs::units::deg_to_rad(args.true_deg.value());
  }
  return el;
}

void run(const PropagateArgs& args, const Context& ctx) {
  adcs::KeplerElements el;
  adcs::UtcCalendar epoch;
  std::vector<double> times;
  if (args.config_option->count() > 0) {
    // The orbit and the epoch of a run config; times default to the run's output grid.
    for (const Flag* f : {&args.a_km, &args.e, &args.i_deg, &args.raan_deg, &args.argp_deg, &args.mean_deg,
                          &args.true_deg, &args.epoch}) {
      if (f->given()) throw adcs::ConfigError(f->name + " cannot be combined with --config (the config gives the orbit)");
    }
    const adcs::Scenario sc = load_config_arg(args.config, {}, ctx.data_dir).scenario;  // "-": stdin
    el = sc.orbit;
    epoch = sc.epoch_utc;
    const bool any_times = args.times.given() || args.t0.given() || args.t1.given() || args.dt.given();
    if (any_times) {
      times = sample_times(args);
    } else {
      const long n = std::lround(sc.duration / sc.output_dt);
      for (long k = 0; k <= n; ++k) times.push_back(static_cast<double>(k) * sc.output_dt);
    }
  } else {
    el = elements(args);
    try {
      epoch = adcs::parse_utc(args.epoch.given() ? args.epoch.text : std::string(default_epoch));
    } catch (const adcs::ConfigError& err) {
      throw adcs::ConfigError(std::string("--epoch: ") + err.what());
    }
    times = sample_times(args);
  }
  const adcs::TwoBodyOrbit orbit(el);
  if (ctx.verbose) {
    std::cerr << "sunsim propagate: epoch " << adcs::format_utc(epoch) << ", a = " << shortest(el.a)
              << " m, e = " << shortest(el.e) << ", n = " << shortest(orbit.mean_motion())
              << " rad/s, period = " << shortest(orbit.period()) << " s, " << times.size() << " rows\n";
  }
  using adcs::units::rad_to_deg;
  std::string line;
  std::cout << "t_s,r_i_x_m,r_i_y_m,r_i_z_m,v_i_x_m_s,v_i_y_m_s,v_i_z_m_s,nu_deg,M_deg,E_deg\n";
  for (const double t : times) {
    const adcs::OrbitState s = orbit.at(t);
    line.clear();
    const double row[10] = {t,          s.r_i.x(), s.r_i.y(), s.r_i.z(), s.v_i.x(), s.v_i.y(), s.v_i.z(),
                            rad_to_deg(s.nu), rad_to_deg(s.M), rad_to_deg(s.E)};
    for (int k = 0; k < 10; ++k) {
      if (k) line += ',';
      line += shortest(row[k]);
    }
    line += '\n';
    std::cout << line;
    if (!std::cout) throw adcs::IoError("propagate: cannot write to standard output");
  }
  std::cout.flush();
  if (!std::cout) throw adcs::IoError("propagate: cannot write to standard output");
}

}  // namespace

void add_propagate_command(CLI::App& app, Context& ctx) {
  CLI::App* cmd = app.add_subcommand(
      "propagate",
      "Two-body (Keplerian, unperturbed, mu = 3.986004418e14 m^3/s^2) orbit: position, velocity in TEME and the "
      "anomalies at given times, as CSV on stdout");
  auto args = std::make_shared<PropagateArgs>();
  const auto add = [cmd](Flag& f, const std::string& help) {
    f.option = cmd->add_option(f.name, f.text, help + " [" + f.range + "]")->type_name(f.type);
  };
  add(args->a_km, "semi-major axis, km (required)");
  add(args->e, "eccentricity (required)");
  add(args->i_deg, "inclination, deg (required)");
  add(args->raan_deg, "right ascension of the ascending node, deg (required)");
  add(args->argp_deg, "argument of perigee, deg (required)");
  add(args->mean_deg, "initial MEAN anomaly at the epoch, deg (exactly one of the two anomalies)");
  add(args->true_deg, "initial TRUE anomaly at the epoch, deg (exactly one of the two anomalies)");
  add(args->epoch, std::string("epoch of the elements, UTC (default ") + default_epoch +
                       "); r, v depend only on t, so it is validated and echoed with --verbose");
  add(args->times, "sample times, s from the epoch (this, or --t0/--t1/--dt)");
  add(args->t0, "first sample time, s from the epoch");
  add(args->t1, "last sample time, s from the epoch (included when t1 - t0 is a multiple of dt)");
  add(args->dt, "sample step, s");
  args->config_option = cmd->add_option("--config", args->config,
                                        "take the orbit and epoch from a run config (JSON, - for stdin) instead of "
                                        "the flags; times default to the run's output grid")
                            ->check(config_file_or_stdin());
  cmd->footer(
      "Output (stdout): CSV, one header line then one row per sample time; numbers are the shortest text that\n"
      "round-trips the double. Columns:\n"
      "  t_s                      time since the epoch, s\n"
      "  r_i_x_m,r_i_y_m,r_i_z_m  position in TEME, m\n"
      "  v_i_x_m_s,...            velocity in TEME, m/s\n"
      "  nu_deg,M_deg,E_deg       true, mean and eccentric anomaly, deg in [0, 360)\n"
      "Model: M(t) = M0 + n t, n = sqrt(mu/a^3); Kepler's equation by safeguarded Newton; nu from the half-angle\n"
      "form (nu/2 and E/2 in the same quadrant).\n"
      "Example (the assignment's worked example, 60 s after the epoch):\n"
      "  sunsim propagate --a-km 7130.982 --e 0.001111 --i-deg 98.405 --raan-deg 230.297 --argp-deg 90 \\\n"
      "    --true-anomaly-deg 305 --epoch 2020-06-04T11:00:00 --times 0,60\n"
      "Invalid values (both or no anomaly, e >= 1, dt <= 0, t1 < t0, ...) exit with code 3.\n\n" +
      cmd->get_footer());
  cmd->callback([args, &ctx]() { run(*args, ctx); });
}

}  // namespace sunsim
