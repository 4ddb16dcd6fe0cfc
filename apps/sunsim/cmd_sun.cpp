// cmd_sun.cpp — `sunsim sun --utc T [--model almanac|erfa]`: the Sun's unit vector in the inertial frame and its
// distance at a UTC instant (adcs::sun_vector, the Astronomical Almanac low-precision formula, by default; or
// adcs::sun_vector_erfa, the geometric Sun from the IAU SOFA routines). Argument handling only.
#include <iostream>
#include <memory>
#include <string>

#include "adcs/error.hpp"
#include "adcs/sun.hpp"
#include "adcs/sun_erfa.hpp"
#include "adcs/time.hpp"
#include "commands.hpp"

namespace sunsim {

void add_sun_command(CLI::App& app, Context& ctx) {
  CLI::App* cmd = app.add_subcommand(
      "sun", "Sun direction in the inertial frame and Earth-Sun distance at a UTC instant (Astronomical Almanac "
             "low-precision formula, Vallado 2013 Alg. 29; accuracy 0.01 deg, 1950-2050)");
  auto utc_text = std::make_shared<std::string>();
  cmd->add_option("--utc", *utc_text, "UTC instant YYYY-MM-DDThh:mm:ss[.fff][Z], e.g. 2022-06-04T11:00:00 (UT1 = UTC)")
      ->required();
  auto model = std::make_shared<std::string>("almanac");
  cmd->add_option("--model", *model, "Sun model: almanac (default) or erfa")
      ->check(CLI::IsMember({"almanac", "erfa"}));
  cmd->footer(
      "Output (stdout), two lines, numbers with 17 significant digits:\n"
      "  s_i = x y z     unit vector from the Earth to the Sun, components in the inertial frame (TEME; for\n"
      "                  almanac taken equal to the formula's mean equator of date), dimensionless\n"
      "  dist_au = d     Earth-Sun distance, astronomical units\n"
      "Models (--model):\n"
      "  almanac   the Astronomical Almanac low-precision formula (Vallado 2013 Alg. 29), 0.01 deg, 1950-2050;\n"
      "            its mean equator of date is taken as TEME (the default)\n"
      "  erfa      the geometric Sun from the IAU SOFA routines (ERFA): eraEpv00 (VSOP87 fit), UTC -> TT with\n"
      "            leap seconds, GCRS -> true of date by IAU 2006/2000A precession-nutation, -> TEME by the\n"
      "            equation of the equinoxes; no aberration (the apparent Sun is 20.5 arcsec behind);\n"
      "            differs from almanac by at most 0.0122 deg over 2000-2030\n"
      "Example: sunsim sun --utc 2022-06-04T11:00:00 --model erfa\n\n" +
      cmd->get_footer());
  cmd->callback([utc_text, model, &ctx]() {
    adcs::UtcCalendar utc;
    try {
      utc = adcs::parse_utc(*utc_text);
    } catch (const adcs::ConfigError& e) {
      throw adcs::ConfigError(std::string("--utc: ") + e.what());
    }
    const adcs::JulianDate jd = adcs::utc_to_jd(utc);
    const adcs::SunVector sun = *model == "erfa" ? adcs::sun_vector_erfa(jd) : adcs::sun_vector(jd);
    if (ctx.verbose) {
      std::cerr << "sunsim sun: " << adcs::format_utc(utc) << " = JD " << g17(jd.day) << " + " << g17(jd.frac)
                << " (UTC)\n";
    }
    std::cout << "s_i = " << g17(sun.s_i.x()) << ' ' << g17(sun.s_i.y()) << ' ' << g17(sun.s_i.z()) << '\n'
              << "dist_au = " << g17(sun.dist_au) << '\n';
    std::cout.flush();
    if (!std::cout) throw adcs::IoError("sun: cannot write to standard output");
  });
}

}  // namespace sunsim
