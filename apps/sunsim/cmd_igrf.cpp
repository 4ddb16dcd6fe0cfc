// cmd_igrf.cpp — `sunsim igrf`: a line-by-line IGRF calculator over adcs::IgrfModel::synth (the semantics of
// the official igrf13syn). Argument handling and text I/O only; the physics is in src/igrf.cpp.
//
// Input (stdin): one case per line, `date itype alt_km colat_deg elong_deg`, whitespace separated; blank lines
// and lines starting with '#' are skipped. Output (stdout): one line `x y z f` per case, 17 significant digits,
// nT (nT/yr with --sv). Errors: a malformed line -> DataError (exit 4), a value out of range -> ConfigError
// (exit 3), both naming the stdin line. Dates after the table's SV interval print one warning on stderr.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "adcs/error.hpp"
#include "adcs/igrf.hpp"
#include "adcs/text.hpp"
#include "commands.hpp"

namespace sunsim {
namespace {

struct IgrfOptions {
  std::string coeffs;  // explicit table (wins over --model when given)
  std::string model;   // igrf13 | igrf14
  bool sv = false;
};

void run_igrf(const IgrfOptions& opt, const Context& ctx) {
  const std::string path = !opt.coeffs.empty() ? opt.coeffs
                                               : ctx.data_dir + "/" + (opt.model.empty() ? "igrf13" : opt.model) +
                                                     "coeffs.txt";
  const adcs::IgrfModel model = adcs::IgrfModel::load(path);
  std::string text, out;
  long line = 0;
  bool warned = false;
  while (std::getline(std::cin, text)) {
    ++line;
    const auto tok = adcs::split_blanks(text);
    if (tok.empty() || tok[0].front() == '#') continue;
    double v[5] = {0, 0, 0, 0, 0};
    bool ok = tok.size() == 5;
    for (std::size_t i = 0; ok && i < 5; ++i) ok = adcs::parse_double(tok[i], v[i]);  // nan/inf: refused by synth as out of range
    if (!ok) {
      std::string shown = text.size() > 200 ? text.substr(0, 200) + "..." : text;
      while (!shown.empty() && (shown.back() == '\r' || shown.back() == '\n')) shown.pop_back();
      throw adcs::DataError("stdin line " + std::to_string(line) +
                            ": expected 5 numbers 'date itype alt_km colat_deg elong_deg', got '" + shown + "'");
    }
    if (v[1] != 1.0 && v[1] != 2.0)
      throw adcs::ConfigError("stdin line " + std::to_string(line) + ": igrf: itype " + std::string(tok[1]) +
                              " is not 1 (geodetic) or 2 (geocentric)");
    adcs::IgrfField b;
    try {
      b = model.synth(opt.sv, v[0], v[1] == 1.0 ? 1 : 2, v[2], v[3], v[4]);
    } catch (const adcs::ConfigError& e) {
      throw adcs::ConfigError("stdin line " + std::to_string(line) + ": " + e.what());
    }
    if (!warned && model.in_extrapolation(v[0])) {
      warned = true;
      if (!ctx.quiet)
        std::cerr << "sunsim igrf: warning: " << model.source() << " is intended for dates up to "
                  << std::fixed << std::setprecision(1) << model.sv_end() << std::defaultfloat
                  << " (the end of its SV interval); later dates (first: " << std::string(tok[0])
                  << " on stdin line " << line << ") are extrapolated and may be of reduced accuracy\n";
    }
    out.clear();
    append_17g(out, b.x);
    out += ' ';
    append_17g(out, b.y);
    out += ' ';
    append_17g(out, b.z);
    out += ' ';
    append_17g(out, b.f);
    out += '\n';
    std::cout << out;
  }
  if (std::cin.bad()) throw adcs::DataError("stdin line " + std::to_string(line + 1) + ": read error");
  std::cout.flush();
  if (!std::cout) throw adcs::IoError("igrf: writing the results to stdout failed");
}

}  // namespace

void add_igrf_command(CLI::App& app, Context& ctx) {
  auto opt = std::make_shared<IgrfOptions>();
  CLI::App* sub = app.add_subcommand(
      "igrf",
      "IGRF calculator with the semantics of the official igrf13syn: reads cases on stdin, writes the field.");
  sub->add_flag("--sv", opt->sv, "secular variation (nT/yr) instead of the main field (nT)");
  CLI::Option* coeffs = sub->add_option("--coeffs", opt->coeffs,
                                        "coefficient table in the layout of igrf13coeffs.txt "
                                        "(default: <data>/igrf13coeffs.txt)");
  CLI::Option* model = sub->add_option("--model", opt->model, "shorthand for --coeffs <data>/<MODEL>coeffs.txt")
                           ->check(CLI::IsMember({"igrf13", "igrf14"}));
  coeffs->excludes(model);
  model->excludes(coeffs);
  sub->footer(
      "Input (stdin), one case per line, whitespace separated; blank lines and lines starting with # are skipped:\n"
      "  date itype alt_km colat_deg elong_deg\n"
      "    date       decimal year, within the table's range (IGRF-13: 1900.0-2030.0; a warning once after 2025.0)\n"
      "    itype      1 = geodetic: alt_km is the height above the WGS84 ellipsoid, colat_deg geodetic,\n"
      "                   output in the local geodetic frame;\n"
      "               2 = geocentric: alt_km is the radius from the Earth's centre (> 0), colat_deg geocentric,\n"
      "                   output x = -B_theta, y = B_phi, z = -B_r\n"
      "    colat_deg  colatitude in degrees, 0 (north pole) .. 180 (south pole)\n"
      "    elong_deg  east longitude in degrees (any value)\n"
      "Output (stdout), one line per case, 17 significant digits:\n"
      "  x y z f      north, east, down, total intensity sqrt(x^2+y^2+z^2): nT, or nT/yr with --sv\n"
      "               (with --sv, f is the norm of the SV vector, not dF/dt)\n"
      "Errors: a malformed line exits 4, a value out of range exits 3; both name the stdin line.\n"
      "Example: echo '2022.5 1 500 45 10' | sunsim igrf");
  sub->callback([opt, &ctx]() { run_igrf(*opt, ctx); });
}

}  // namespace sunsim
