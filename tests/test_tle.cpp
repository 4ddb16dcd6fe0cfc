// test_tle.cpp — the two-line element format: strict parsing, canonical formatting, the file reader.
// Tag: [tle].
//
// Summary:
//   1. The TEME example of [2] (Vanguard 1, catalogue 00005) parses to the values the reference package [P]
//      asserts for it (rad, rad/min, the two-part epoch 2451722.5 + 0.78495062).
//   2. The ISS element set of [V] parses field by field (epoch 2004 day 236.56031392 = 2004-08-23).
//   3. Every element line of the verification file [2] parses (its first 69 columns: the file appends the run's
//      start/stop/step after column 69), except the five lines of the hand-edited cases 33333, 33334 and 33335,
//      whose checksums were not updated when their fields were edited: those are refused with the checksum
//      message (found and expected digits computed independently below) and parse once it is corrected.
//   4. Round trip format_tle(parse_tle(l1, l2)) == (l1, l2) for every case of the file. Two lines are not in
//      the canonical layout and are checked for a round trip of the values instead: 11801 line 1 (blank
//      ephemeris type, the STR#3 form; written '0') and 25954 line 1 (a zero bstar written " 00000-0"; the
//      canonical zero bstar is " 00000+0", the form of the file's three other zero bstars).
//   5. The assumed-decimal fields with signs (" 12345-3", "-11606-4", "+..."), rounding carries when formatting.
//   6. A table of broken TLEs, one per field and per check: each is refused with ConfigError naming the line,
//      the column(s) and the field.
//   7. read_tle_file: two- and three-line files ("0 NAME" form), errors naming the file.
// Sources:
//   [2] Vallado, Crawford, Hujsak & Kelso (2006), AIAA 2006-6753: SGP4-VER.TLE (tests/data/sgp4, see README).
//   [P] python-sgp4 (B. Rhodes), sgp4/tests.py, test_satrec_attributes: for the 00005 TLE, inclo =
//       0.5980929187319208, nodeo = 6.08638547138321, ecco = 0.1859667, argpo = 5.790416027488515,
//       mo = 0.3373093125574321, no_kozai = 0.04722944544077857 rad/min, bstar = 2.8098e-05, jdsatepoch =
//       2451722.5 (+ jdsatepochF 0.78495062).
//   [V] Vallado (2013), Ch. 2: the ISS (25544) element set used to describe the format,
//       "1 25544U 98067A   04236.56031392  .00020137  00000-0  16538-3 0  5135" /
//       "2 25544  51.6335 341.7760 0007976 126.2523 325.9359 15.70406856328903" (both checksums verify).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "tle_util.hpp"
#include "adcs/error.hpp"
#include "adcs/tle.hpp"
#include "adcs/units.hpp"
#include "cli_util.hpp"

using namespace adcs;

namespace {

const std::string ver_file = std::string(SUNSIM_SOURCE_DIR) + "/tests/data/sgp4/SGP4-VER.TLE";
const std::string good1 = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
const std::string good2 = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";

using tleutil::checksum_of;
using tleutil::fix_checksum;

struct TleCase {
  std::string l1, l2;
};
std::vector<TleCase> verification_cases() {
  std::ifstream in(ver_file);
  REQUIRE(in);
  std::vector<TleCase> out;
  std::string line, pending;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("1 ", 0) == 0) pending = line.substr(0, 69);
    if (line.rfind("2 ", 0) == 0) out.push_back({pending, line.substr(0, 69)});  // columns 70+: start/stop/step
  }
  return out;
}

std::string message_of(const std::string& l1, const std::string& l2) {
  try {
    parse_tle(l1, l2);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("the TEME example of the 2006 paper parses to the reference package's values", "[tle]") {
  const Tle t = parse_tle(good1, good2, "VANGUARD 1  ");
  CHECK(t.name == "VANGUARD 1");
  CHECK(t.catalog_number == 5);
  CHECK(t.classification == 'U');
  CHECK(t.intl_designator == "58002B");
  CHECK(t.epoch_year == 2000);
  CHECK(t.epoch_day == 179.78495062);
  CHECK(t.epoch_utc.day == 2451722.5);  // [P]
  CHECK(t.epoch_utc.frac == 0.78495062);
  CHECK(t.ndot == 0.00000023);
  CHECK(t.nddot == 0.0);
  // Tolerance: 1 ulp of each value ([P] is the same IEEE arithmetic: deg * pi/180, rev/day / (1440 / 2 pi)).
  const double ulp = 2.3e-16;
  CHECK(std::abs(t.bstar - 2.8098e-05) <= 2.8098e-05 * ulp);
  CHECK(std::abs(t.inclination - 0.5980929187319208) <= 0.6 * ulp);
  CHECK(std::abs(t.raan - 6.08638547138321) <= 6.1 * ulp);
  CHECK(t.eccentricity == 0.1859667);
  CHECK(std::abs(t.arg_perigee - 5.790416027488515) <= 5.8 * ulp);
  CHECK(std::abs(t.mean_anomaly - 0.3373093125574321) <= 0.34 * ulp);
  CHECK(std::abs(t.mean_motion - 0.04722944544077857) <= 0.048 * ulp);
  CHECK(t.ephemeris_type == 0);
  CHECK(t.element_number == 475);
  CHECK(t.rev_number == 41366);
}

TEST_CASE("the ISS element set of Vallado (2013)", "[tle]") {
  const std::string l1 = "1 25544U 98067A   04236.56031392  .00020137  00000-0  16538-3 0  5135";
  const std::string l2 = "2 25544  51.6335 341.7760 0007976 126.2523 325.9359 15.70406856328903";
  const Tle t = parse_tle(l1 + "\r", l2 + "   ");  // trailing CR and blanks are removed first
  CHECK(t.catalog_number == 25544);
  CHECK(t.intl_designator == "98067A");
  CHECK(t.epoch_year == 2004);
  CHECK(t.epoch_day == 236.56031392);
  // 2004-08-23 (day 236 of a leap year) 0h UTC = JD 2453240.5 [V]
  CHECK(t.epoch_utc.day == 2453240.5);
  CHECK(t.epoch_utc.frac == 0.56031392);
  CHECK(t.ndot == 0.00020137);
  CHECK(t.nddot == 0.0);
  CHECK(std::abs(t.bstar - 0.16538e-3) <= 1e-19);
  const double deg = units::deg;
  CHECK(std::abs(t.inclination - 51.6335 * deg) <= 1e-15);
  CHECK(std::abs(t.raan - 341.7760 * deg) <= 1e-15);
  CHECK(t.eccentricity == 0.0007976);
  CHECK(std::abs(t.arg_perigee - 126.2523 * deg) <= 1e-15);
  CHECK(std::abs(t.mean_anomaly - 325.9359 * deg) <= 1e-15);
  CHECK(std::abs(t.mean_motion - 15.70406856 * units::two_pi / 1440.0) <= 3e-17);  // 2 ulps
  CHECK(t.element_number == 513);
  CHECK(t.rev_number == 32890);
  const auto f = format_tle(t);
  CHECK(f[0] == l1);
  CHECK(f[1] == l2);
}

TEST_CASE("every element line of SGP4-VER.TLE parses, the edited cases failing only their checksums", "[tle]") {
  const std::vector<TleCase> cases = verification_cases();
  REQUIRE(cases.size() == 33);
  int refused = 0;
  for (const TleCase& c : cases) {
    INFO(c.l1 << "\n" << c.l2);
    const bool ok1 = checksum_of(c.l1) == c.l1[68] - '0', ok2 = checksum_of(c.l2) == c.l2[68] - '0';
    if (ok1 && ok2) {
      CHECK_NOTHROW(parse_tle(c.l1, c.l2));
      continue;
    }
    ++refused;
    const std::string msg = message_of(c.l1, c.l2);
    const int line = ok1 ? 2 : 1;
    const std::string& bad = ok1 ? c.l2 : c.l1;
    CHECK(msg == "TLE line " + std::to_string(line) + ", column 69 (checksum): found '" + bad.substr(68, 1) +
                     "', expected '" + std::to_string(checksum_of(bad)) + "'");
    const int cat = std::stoi(c.l1.substr(2, 5));
    CHECK((cat == 33333 || cat == 33334 || cat == 33335));
    CHECK_NOTHROW(parse_tle(fix_checksum(c.l1), fix_checksum(c.l2)));
  }
  CHECK(refused == 3);  // 33333 (both lines), 33334 (line 1), 33335 (both lines)
}

TEST_CASE("format_tle(parse_tle(l1, l2)) == (l1, l2) over the verification file", "[tle]") {
  int canonical = 0;
  for (const TleCase& raw : verification_cases()) {
    const TleCase c{fix_checksum(raw.l1), fix_checksum(raw.l2)};
    INFO(c.l1 << "\n" << c.l2);
    const Tle t = parse_tle(c.l1, c.l2);
    const auto f = format_tle(t);
    CHECK(f[1] == c.l2);
    const bool non_canonical = (t.catalog_number == 11801 || t.catalog_number == 25954);  // summary 4
    if (!non_canonical) {
      CHECK(f[0] == c.l1);
      canonical += f[0] == c.l1 && f[1] == c.l2;
    } else {
      CHECK(f[0] != c.l1);
      const Tle u = parse_tle(f[0], f[1]);
      CHECK(u.ephemeris_type == t.ephemeris_type);
      CHECK(u.bstar == t.bstar);
      CHECK(u.intl_designator == t.intl_designator);
      CHECK(format_tle(u)[0] == f[0]);
    }
  }
  CHECK(canonical == 31);
}

TEST_CASE("assumed-decimal fields: signs and exponents both ways", "[tle]") {
  // " 12345-3" = 0.12345e-3; "-11606-4" = -0.11606e-4; "+10000+1" = 1.0; "-30915-6" from case 16925.
  auto with = [](const std::string& nddot, const std::string& bstar) {
    std::string l1 = good1;
    l1.replace(44, 8, nddot);
    l1.replace(53, 8, bstar);
    return parse_tle(fix_checksum(l1), good2);
  };
  Tle t = with(" 12345-3", "-11606-4");
  CHECK(std::abs(t.nddot - 0.12345e-3) <= 1e-19);
  CHECK(std::abs(t.bstar + 0.11606e-4) <= 1e-20);
  CHECK(format_tle(t)[0].substr(44, 17) == " 12345-3 -11606-4");
  t = with("+10000+1", "-30915-6");
  CHECK(t.nddot == 1.0);
  CHECK(std::abs(t.bstar + 0.30915e-6) <= 1e-22);
  CHECK(format_tle(t)[0].substr(44, 17) == " 10000+1 -30915-6");  // '+' mantissa sign is written as a blank
  // Formatting rounds to 5 digits and carries: 0.999996e-3 -> 0.10000e-2; 1e-3 exactly -> 0.10000e-2.
  t.bstar = 0.999996e-3;
  CHECK(format_tle(t)[0].substr(53, 8) == " 10000-2");
  t.bstar = 1e-3;
  CHECK(format_tle(t)[0].substr(53, 8) == " 10000-2");
  t.bstar = -2.5e-5;
  CHECK(format_tle(t)[0].substr(53, 8) == "-25000-4");
  t.bstar = 0.13519;  // exponent 0 is written "-0", as the file's case 29141
  CHECK(format_tle(t)[0].substr(53, 8) == " 13519-0");
  t.bstar = 1e-12;  // below the one-digit exponent
  CHECK_THROWS_AS(format_tle(t), ConfigError);
  t.bstar = 0.0;
  t.nddot = 0.0;
  CHECK(format_tle(t)[0].substr(44, 17) == " 00000-0  00000+0");
  t.ndot = -0.00000084;
  CHECK(format_tle(t)[0].substr(33, 10) == "-.00000084");
}

TEST_CASE("format_tle rounds angles and the epoch with carries", "[tle]") {
  Tle t = parse_tle(good1, good2);
  t.raan = units::two_pi - 1e-9;  // 359.99999994 deg -> 0.0000
  t.epoch_year = 2001;
  t.epoch_day = 365.999999999;    // rounds into 2002 day 1
  const auto f = format_tle(t);
  CHECK(f[1].substr(17, 8) == "  0.0000");
  CHECK(f[0].substr(18, 14) == "02001.00000000");
  CHECK_NOTHROW(parse_tle(f[0], f[1]));
  t.eccentricity = 1.0;
  CHECK_THROWS_AS(format_tle(t), ConfigError);
  t.eccentricity = 0.1;
  t.intl_designator = "58002b";  // what the parser refuses is never written
  CHECK_THROWS_WITH(format_tle(t), Catch::Contains("international designator"));
}

TEST_CASE("broken TLEs are refused with the line, column and field", "[tle]") {
  struct Broken {
    int line;               // which line is edited
    int col;                // 1-based column where `text` is put
    std::string text;       // replacement
    bool keep_checksum;     // true: do not recompute the checksum
    std::string expect;     // start of the message
  };
  const std::vector<Broken> table = {
      {1, 69, "7", true, "TLE line 1, column 69 (checksum): found '7', expected '3'"},
      {2, 69, "0", true, "TLE line 2, column 69 (checksum): found '0', expected '7'"},
      {1, 1, "3", false, "TLE line 1, column 1 (line number): found '3', expected '1'"},
      {2, 1, "1", false, "TLE line 2, column 1 (line number): found '1', expected '2'"},
      {1, 2, "x", false, "TLE line 1, column 2 (separator): found 'x', expected ' '"},
      {1, 3, "0O005", false, "TLE line 1, columns 3-7 (catalogue number): found '0O005', expected 5 digits"},
      {1, 3, "  005", false, "TLE line 1, columns 3-7 (catalogue number): found '  005'"},
      {1, 8, "X", false, "TLE line 1, column 8 (classification): found 'X', expected 'U', 'C' or 'S'"},
      {1, 10, "58O02B", false, "TLE line 1, columns 10-17 (international designator): found '58O02B  '"},
      {1, 10, "58002 B", false, "TLE line 1, columns 10-17 (international designator)"},
      {1, 19, "0a", false, "TLE line 1, columns 19-20 (epoch year): found '0a', expected 2 digits"},
      {1, 21, "179,78495062", false, "TLE line 1, columns 21-32 (epoch day of year): found '179,78495062'"},
      {1, 21, " 79.78495062", false, "TLE line 1, columns 21-32 (epoch day of year): found ' 79.78495062'"},
      {1, 19, "01366.5", false,
       "TLE line 1, columns 21-32 (epoch day of year): found '366.58495062', expected 1 <= day < 366 (2001 has 365"},
      {1, 21, "000.5", false, "TLE line 1, columns 21-32 (epoch day of year): found '000.58495062', expected 1 <= day"},
      {1, 33, "x", false, "TLE line 1, column 33 (separator)"},
      {1, 34, " 0.0000002", false, "TLE line 1, columns 34-43 (ndot, first derivative of mean motion / 2): found ' 0.0000002'"},
      {1, 34, "*", false, "TLE line 1, columns 34-43 (ndot"},
      {1, 45, " 00000 0", false, "TLE line 1, columns 45-52 (nddot, second derivative of mean motion / 6): found ' 00000 0'"},
      {1, 54, " 2809.-4", false, "TLE line 1, columns 54-61 (bstar drag term): found ' 2809.-4'"},
      {1, 54, " 28098-a", false, "TLE line 1, columns 54-61 (bstar drag term)"},
      {1, 54, "*28098-4", false, "TLE line 1, columns 54-61 (bstar drag term)"},
      {1, 63, "x", false, "TLE line 1, column 63 (ephemeris type): found 'x', expected a digit or blank"},
      {1, 65, "    ", false, "TLE line 1, columns 65-68 (element number): found '    '"},
      {1, 65, " 4x5", false, "TLE line 1, columns 65-68 (element number)"},
      {2, 3, "00007", false, "TLE line 2, columns 3-7 (catalogue number): found '00007', expected '00005' (the number on line 1)"},
      {2, 9, "34 2682 ", false, "TLE line 2, columns 9-16 (inclination): found '34 2682 '"},
      {2, 9, "180.0001", false, "TLE line 2, columns 9-16 (inclination): found '180.0001', expected 0 <= deg <= 180"},
      {2, 18, "360.0000", false,
       "TLE line 2, columns 18-25 (right ascension of the ascending node): found '360.0000', expected 0 <= deg < 360"},
      {2, 18, "-48.7242", false, "TLE line 2, columns 18-25 (right ascension of the ascending node): found '-48.7242'"},
      {2, 27, "18596 7", false, "TLE line 2, columns 27-33 (eccentricity): found '18596 7', expected 7 digits"},
      {2, 27, ".185966", false, "TLE line 2, columns 27-33 (eccentricity)"},
      {2, 35, "400.0000", false, "TLE line 2, columns 35-42 (argument of perigee): found '400.0000', expected 0 <= deg < 360"},
      {2, 44, "360.5000", false, "TLE line 2, columns 44-51 (mean anomaly): found '360.5000', expected 0 <= deg < 360"},
      {2, 53, " 0.00000000", false, "TLE line 2, columns 53-63 (mean motion): found ' 0.00000000', expected > 0 rev/day"},
      {2, 53, "10.8241915 ", false, "TLE line 2, columns 53-63 (mean motion): found '10.8241915 '"},
      {2, 64, "4136a", false, "TLE line 2, columns 64-68 (revolution number): found '4136a'"},
      {2, 43, "5", false, "TLE line 2, column 43 (separator): found '5', expected ' '"},
  };
  for (const Broken& b : table) {
    std::string l1 = good1, l2 = good2;
    std::string& l = b.line == 1 ? l1 : l2;
    l.replace(static_cast<std::size_t>(b.col - 1), b.text.size(), b.text);
    if (!b.keep_checksum) l = fix_checksum(l);
    const std::string msg = message_of(l1, l2);
    INFO("edited line " << b.line << ": " << l << "\nmessage: " << msg);
    CHECK(msg.rfind(b.expect, 0) == 0);
    CHECK(msg.find('\n') == std::string::npos);  // one line
  }
  // Length (after removing trailing blanks) and a line missing its checksum column.
  CHECK(message_of(good1.substr(0, 68), good2) ==
        "TLE line 1, columns 1-69 (line length): found 68 characters, expected 69 (after removing trailing blanks)");
  CHECK(message_of(good1, good2 + "0").rfind("TLE line 2, columns 1-69 (line length): found 70", 0) == 0);
  CHECK(message_of(good1, "").rfind("TLE line 2, columns 1-69 (line length): found 0", 0) == 0);
  // A format error is reported as such even when the checksum is also wrong.
  std::string l2 = good2;
  l2[30] = 'x';
  CHECK(message_of(good1, l2).rfind("TLE line 2, columns 27-33 (eccentricity)", 0) == 0);
}

TEST_CASE("read_tle_file: optional name line, errors naming the file", "[tle]") {
  const std::string dir = testutil::make_temp_dir();
  REQUIRE(!dir.empty());
  const std::string p2 = dir + "/two.tle", p3 = dir + "/three.tle", p0 = dir + "/zero.tle", pb = dir + "/bad.tle";
  { std::ofstream(p2) << good1 << "\r\n" << good2 << "\r\n\n"; }
  { std::ofstream(p3) << "VANGUARD 1              \n" << good1 << "\n" << good2 << "\n"; }
  { std::ofstream(p0) << "0 VANGUARD 1\n" << good1 << "\n" << good2 << "\n"; }
  { std::ofstream(pb) << "VANGUARD 1\n" << good1 << "\n" << good2.substr(0, 68) + "0" << "\n"; }
  CHECK(read_tle_file(p2).name.empty());
  CHECK(read_tle_file(p2).catalog_number == 5);
  CHECK(read_tle_file(p3).name == "VANGUARD 1");
  CHECK(read_tle_file(p0).name == "VANGUARD 1");
  try {
    read_tle_file(pb);
    FAIL("accepted a bad checksum");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()) == pb + ", line 3 of the file: TLE line 2, column 69 (checksum): found '0', expected '7'");
  }
  CHECK_THROWS_AS(read_tle_file(dir + "/missing.tle"), DataError);
  { std::ofstream(pb) << good1 << "\n"; }
  CHECK_THROWS_WITH(read_tle_file(pb), Catch::Contains(pb) && Catch::Contains("found 1 non-blank lines"));
  for (const auto& p : {p2, p3, p0, pb}) std::remove(p.c_str());
  ::rmdir(dir.c_str());
}
