// test_time.cpp — UTC calendar <-> Julian date, decimal year, GMST, ISO 8601 parsing.  Tag: [time]
//
// Summary:
//   1. Julian dates of published or defined instants: the assignment's SatelliteToolbox example, J2000.0, the
//      MJD and Unix epochs, the first Gregorian day, year 1, Vallado Ex. 3-5.
//   2. utc_to_jd against Vallado's Alg. 14 formula over 1901..2099 (an independent expression).
//   3. jd_to_utc o utc_to_jd round trips over years 1..9999, all months, times of day down to 1e-6 s.
//   4. jd_add_seconds: no loss of precision over a run (two-part date), normalisation across midnight and for
//      negative offsets.
//   5. decimal_year with and without leap years, hand-computed.
//   6. jd_to_gmst: Vallado Ex. 3-5, the run epoch, the assignment's example epoch and J2000.0, against the
//      appendix polynomial evaluated in 40-digit arithmetic (mpmath); range [0, 2 pi).
//   7. parse_utc / format_utc: accepted forms, every rejected field quoted, millisecond carry.
// Sources of the reference numbers:
//   [A] The assignment (../shared/spec/assignment-cmc-233-4.pt.md): date_to_jd(2020, 6, 4, 11, 0, 0) =
//       2.4590049583333335e6 (SatelliteToolbox.jl), and the jd_to_gmst polynomial of its appendix.
//   [V] Vallado (2013), Alg. 14 (p. 183); Ex. 3-5: 1992-08-20 12:14 UT1, JD_UT1 = 2448855.009722,
//       T_UT1 = -0.073647919, theta_GMST = 152.578787810 deg.
//   [D] Definitions: J2000.0 = JD 2451545.0 at 2000-01-01 12:00; MJD = JD - 2400000.5 (so 1858-11-17 0h is
//       JD 2400000.5); the Unix epoch 1970-01-01 0h is JD 2440587.5; the Gregorian calendar starts on 1582-10-15,
//       JD 2299160.5; proleptic Gregorian 0001-01-01 0h is JD 1721425.5.
//   [M] Expected GMST values from the appendix polynomial in mpmath at 40 digits, with t from the exact
//       rational JD (script: t = ((day - 2451545) + frac) / 36525, theta mod 86400, * pi / 43200):
//         1992-08-20 12:14    2.6630022167133484368 rad = 152.57878785165747624 deg
//         2022-06-04 11:00    1.0100482027832257997 rad =  57.87149912425276641 deg (the run epoch)
//         2020-06-04 11:00    1.0183807412880475928 rad =  58.348918413209304496 deg
//         2000-01-01 12:00    4.8949612128230587514 rad = 280.460618375 deg (t = 0: 67310.54841 s)
//   [H] Decimal years by hand: 2022-06-04 11:00 = 2022 + (154 + 11/24)/365 = 2022.42317351598173;
//       2020-12-31 12:00 = 2020 + 365.5/366 = 2020.99863387978142; 2024-03-01 0h = 2024 + 60/366 = 2024.16393442622951.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "adcs/error.hpp"
#include "adcs/time.hpp"
#include "adcs/units.hpp"

using namespace adcs;

namespace {
UtcCalendar cal(int y, int mo, int d, int h = 0, int mi = 0, double s = 0.0) {
  return UtcCalendar{y, mo, d, h, mi, s};
}
// Seconds between two two-part dates, without forming the 2.4e6-day single doubles.
// (The two differences are scaled separately: adding them first would round the fraction to the ulp of the
// day count, 5.7e-14 day = 4.9e-9 s for a year.)
double seconds_between(const JulianDate& a, const JulianDate& b) {
  return (a.day - b.day) * 86400.0 + (a.frac - b.frac) * 86400.0;
}
// Vallado Alg. 14 [V], valid 1900-03-01 .. 2100-02-28.
double vallado_alg14(int yr, int mo, int d, int h, int mi, double s) {
  return 367.0 * yr - std::floor(7.0 * (yr + std::floor((mo + 9) / 12.0)) / 4.0) + std::floor(275.0 * mo / 9.0) +
         d + 1721013.5 + ((s / 60.0 + mi) / 60.0 + h) / 24.0;
}
}  // namespace

TEST_CASE("utc_to_jd: published and defined instants", "[time]") {
  // Tolerance: these are exact (half-integer day + a fraction of the day); 1e-12 day = 86 ns covers the rounding
  // of the fraction; the single-double comparison allows its 1 ulp (4.7e-10 day).
  const JulianDate jd = utc_to_jd(cal(2020, 6, 4, 11, 0, 0));
  CHECK(jd.day == 2459004.5);
  CHECK(std::abs(jd.frac - 11.0 / 24.0) <= 1e-16);
  CHECK(std::abs(jd.value() - 2.4590049583333335e6) <= 4.7e-10);  // [A]

  CHECK(utc_to_jd(cal(2000, 1, 1, 12)).value() == 2451545.0);   // [D] J2000.0
  CHECK(utc_to_jd(cal(1858, 11, 17)).value() == 2400000.5);     // [D] MJD 0
  CHECK(utc_to_jd(cal(1970, 1, 1)).value() == 2440587.5);       // [D] Unix epoch
  CHECK(utc_to_jd(cal(1582, 10, 15)).value() == 2299160.5);     // [D] first Gregorian day
  CHECK(utc_to_jd(cal(1, 1, 1)).value() == 1721425.5);          // [D] proleptic Gregorian year 1
  // [V] Ex. 3-5 prints JD_UT1 = 2448855.009722 (6 decimals): +-5e-7 day for the rounding of the print.
  CHECK(std::abs(utc_to_jd(cal(1992, 8, 20, 12, 14)).value() - 2448855.009722) <= 5e-7);

  SECTION("frac is the fraction of the day and day a half-integer") {
    const JulianDate j = utc_to_jd(cal(2022, 6, 4, 23, 59, 59.999999));
    CHECK(j.day == 2459734.5);
    CHECK(j.frac < 1.0);
    CHECK(std::abs(j.frac * 86400.0 - 86399.999999) <= 1e-10);  // 1e-10 s: frac's ulp (1.1e-16 day) * 86400
  }
}

TEST_CASE("utc_to_jd agrees with Vallado Alg. 14 over 1901..2099", "[time]") {
  // Tolerance 1e-9 day: Alg. 14 is evaluated as one double of ~2.4e6 (ulp 4.7e-10 day).
  double max_err = 0.0;
  for (int y = 1901; y <= 2099; y += 7) {
    for (int m = 1; m <= 12; ++m) {
      for (int d : {1, 15, days_in_month(y, m)}) {
        const double jd = utc_to_jd(cal(y, m, d, 17, 23, 41.5)).value();
        max_err = std::max(max_err, std::abs(jd - vallado_alg14(y, m, d, 17, 23, 41.5)));
      }
    }
  }
  CHECK(max_err <= 1e-9);
}

TEST_CASE("jd_to_utc inverts utc_to_jd over years 1..9999", "[time]") {
  // Tolerance on seconds 5e-11 s: frac carries 53 bits, i.e. 1.1e-16 day = 9.6e-12 s, plus one rounding in the
  // split into hours and minutes. The calendar fields must be equal.
  double max_err_s = 0.0;
  int count = 0;
  for (int y = 1; y <= 9999; y += 37) {
    for (int m = 1; m <= 12; m += (y % 3) + 1) {
      const int dim = days_in_month(y, m);
      for (int d : {1, 13, dim}) {
        for (const double sod : {0.0, 1e-6, 0.5, 43200.0, 45296.789012, 86399.0, 86399.999999}) {
          const int h = static_cast<int>(sod / 3600.0);
          const int mi = static_cast<int>((sod - h * 3600.0) / 60.0);
          const double s = sod - h * 3600.0 - mi * 60.0;
          const UtcCalendar in = cal(y, m, d, h, mi, s);
          const UtcCalendar out = jd_to_utc(utc_to_jd(in));
          REQUIRE(out.year == y);
          REQUIRE(out.month == m);
          REQUIRE(out.day == d);
          REQUIRE(out.hour == h);
          REQUIRE(out.minute == mi);
          max_err_s = std::max(max_err_s, std::abs(out.second - s));
          ++count;
        }
      }
    }
  }
  CHECK(count > 10000);
  CHECK(max_err_s <= 5e-11);
}

TEST_CASE("jd_add_seconds keeps the precision of a run and normalises", "[time]") {
  const JulianDate epoch = utc_to_jd(cal(2022, 6, 4, 11, 0, 0));
  SECTION("offsets are recovered to the resolution of frac") {
    // Tolerance 1e-10 s: frac's resolution is 9.6e-12 s; a single-double JD (ulp 4.7e-10 day = 40 us) could not.
    double max_err = 0.0;
    for (const double t : {1e-6, 1e-3, 0.1, 1.0, 59.999, 3600.0, 86399.5, 86400.0, 1e6 + 0.123456, 3.15e7 + 0.5}) {
      const JulianDate jd = jd_add_seconds(epoch, t);
      max_err = std::max(max_err, std::abs(seconds_between(jd, epoch) - t));
      CHECK(jd.frac >= 0.0);
      CHECK(jd.frac < 1.0);
      CHECK(jd.day - std::floor(jd.day) == 0.5);
    }
    CHECK(max_err <= 1e-10);
  }
  SECTION("crossing midnight and negative offsets") {
    const JulianDate late = jd_add_seconds(epoch, 13.0 * 3600.0 + 1.5);  // 2022-06-05 00:00:01.5
    const UtcCalendar u = jd_to_utc(late);
    CHECK(u.day == 5);
    CHECK(u.hour == 0);
    CHECK(u.minute == 0);
    CHECK(std::abs(u.second - 1.5) <= 1e-10);  // frac resolution
    const JulianDate back = jd_add_seconds(epoch, -11.0 * 3600.0 - 0.25);  // 2022-06-03 23:59:59.75
    const UtcCalendar b = jd_to_utc(back);
    CHECK(b.day == 3);
    CHECK(b.hour == 23);
    CHECK(b.minute == 59);
    CHECK(std::abs(b.second - 59.75) <= 1e-10);
  }
  SECTION("a non-normalised input is normalised") {
    JulianDate odd;
    odd.day = 2451545.0;  // noon, not a half-integer
    odd.frac = 0.75;      // -> 2000-01-02 06:00
    const JulianDate n = jd_add_seconds(odd, 0.0);
    CHECK(n.day == 2451545.5);
    CHECK(std::abs(n.frac - 0.25) <= 1e-16);
  }
}

TEST_CASE("decimal_year counts the elapsed fraction of the year, leap years included", "[time]") {
  // Tolerance 1e-12 year (32 us): the ulp of 2022.4 is 4.5e-13.
  CHECK(decimal_year(cal(2022, 1, 1)) == 2022.0);
  CHECK(decimal_year(cal(2000, 1, 1)) == 2000.0);
  CHECK(std::abs(decimal_year(cal(2022, 6, 4, 11)) - 2022.42317351598173) <= 1e-12);  // [H]
  CHECK(std::abs(decimal_year(cal(2020, 12, 31, 12)) - 2020.99863387978142) <= 1e-12);  // [H] leap
  CHECK(std::abs(decimal_year(cal(2024, 3, 1)) - 2024.16393442622951) <= 1e-12);        // [H] leap, after Feb 29
  CHECK(decimal_year(cal(2021, 12, 31, 23, 59, 59.999)) < 2022.0);
  CHECK(std::abs(decimal_year(utc_to_jd(cal(2022, 6, 4, 11))) - decimal_year(cal(2022, 6, 4, 11))) <= 1e-12);
}

TEST_CASE("decimal_years is decimal_year bit for bit and throws as it does", "[time]") {
  // decimal_year is decimal_years of one date, so this holds the year kept from date to date to the year
  // computed afresh for each. Runs of dates as the environment's samples have them (0.1 s to 2 days apart,
  // across midnights, year ends and leap days), in batches of 1 to 97, and dates given unnormalised (frac
  // outside [0, 1)).
  const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  long compared = 0, differing = 0;
  const double steps[] = {0.1, 1.0, 3599.9, 86399.95, 172800.0};
  const JulianDate starts[] = {utc_to_jd(cal(2021, 12, 31, 23, 59, 30)), utc_to_jd(cal(2024, 2, 28, 23, 59)),
                               utc_to_jd(cal(2022, 6, 4, 11)), utc_to_jd(cal(1999, 12, 30))};
  for (const JulianDate& j0 : starts)
    for (double step : steps)
      for (std::size_t batch : {std::size_t{1}, std::size_t{2}, std::size_t{16}, std::size_t{97}}) {
        std::vector<JulianDate> jd;
        for (int i = 0; i < 600; ++i) jd.push_back(jd_add_seconds(j0, i * step));
        for (int i = 0; i < 600; i += 7) jd[static_cast<std::size_t>(i)].frac += (i % 2 ? 1.5 : -0.75);  // unnormalised
        std::vector<double> out(jd.size());
        for (std::size_t i = 0; i < jd.size(); i += batch)
          decimal_years(jd.data() + i, std::min(batch, jd.size() - i), out.data() + i);
        for (std::size_t i = 0; i < jd.size(); ++i, ++compared)
          if (!same(out[i], decimal_year(jd[i]))) ++differing;
      }
  CHECK(compared == 4 * 5 * 4 * 600);
  CHECK(differing == 0);
  // the first date that fails, with decimal_year's message; nothing is written past it
  JulianDate bad[3] = {utc_to_jd(cal(2022, 1, 1)), utc_to_jd(cal(2022, 1, 1)), utc_to_jd(cal(2022, 1, 1))};
  bad[1].frac = std::nan("");
  bad[2].day = INFINITY;
  double out[3] = {0, -1, -1};
  std::string message;
  try {
    decimal_years(bad, 3, out);
  } catch (const ConfigError& e) {
    message = e.what();
  }
  std::string expected;
  try {
    (void)decimal_year(bad[1]);
  } catch (const ConfigError& e) {
    expected = e.what();
  }
  CHECK(!message.empty());
  CHECK(message == expected);
  CHECK(out[0] == 2022.0);
  CHECK(out[1] == -1);
  CHECK(out[2] == -1);
}

TEST_CASE("jd_to_gmst is the appendix polynomial", "[time]") {
  // Tolerance 2e-11 rad against [M]: theta ~ 7e8 s is held in a double whose ulp is 1.2e-7 s = 8.7e-12 rad, and t
  // carries one more such rounding (measured 7.2e-12 rad at the run epoch).
  const double deg = units::deg;
  const double g35 = jd_to_gmst(utc_to_jd(cal(1992, 8, 20, 12, 14)));
  CHECK(std::abs(g35 - 2.6630022167133484368) <= 2e-11);  // [M]
  // Against the book's printed 152.578787810 deg [V]: its worked steps round T_UT1, leaving 4.2e-8 deg; 1e-7 deg.
  CHECK(std::abs(g35 / deg - 152.578787810) <= 1e-7);
  CHECK(std::abs(jd_to_gmst(utc_to_jd(cal(2022, 6, 4, 11))) - 1.0100482027832257997) <= 2e-11);  // [M] run epoch
  CHECK(std::abs(jd_to_gmst(utc_to_jd(cal(2020, 6, 4, 11))) - 1.0183807412880475928) <= 2e-11);  // [M]
  CHECK(std::abs(jd_to_gmst(utc_to_jd(cal(2000, 1, 1, 12))) - 4.8949612128230587514) <= 1e-12);  // [M] t = 0
  SECTION("range [0, 2 pi) over a sweep of dates, and the sidereal rate") {
    const JulianDate base = utc_to_jd(cal(2022, 6, 4, 11));
    for (int k = -2000; k <= 2000; ++k) {
      const double g = jd_to_gmst(jd_add_seconds(base, k * 7919.3));
      REQUIRE(g >= 0.0);
      REQUIRE(g < units::two_pi);
    }
    // One second of UT1 advances GMST by the t-coefficient / (36525 * 86400) s, times pi / 43200 rad.
    // Tolerance 2e-11 rad: each GMST holds theta ~ 7e8 s with an ulp of 1.2e-7 s = 8.7e-12 rad; two of them.
    const double g0 = jd_to_gmst(base), g1 = jd_to_gmst(jd_add_seconds(base, 1.0));
    const double rate = (876600.0 * 3600.0 + 8640184.812866) / (36525.0 * 86400.0) * units::pi / 43200.0;
    CHECK(std::abs((g1 - g0) - rate) <= 2e-11);
  }
}

TEST_CASE("parse_utc accepts the documented forms", "[time]") {
  const UtcCalendar a = parse_utc("2022-06-04T11:00:00");
  CHECK(a.year == 2022);
  CHECK(a.month == 6);
  CHECK(a.day == 4);
  CHECK(a.hour == 11);
  CHECK(a.minute == 0);
  CHECK(a.second == 0.0);
  CHECK(parse_utc("2022-06-04T11:00:00Z").hour == 11);
  CHECK(parse_utc("2022-06-04t11:00:00z").hour == 11);
  CHECK(parse_utc("2020-06-04T11:00:07.250Z").second == 7.25);
  CHECK(parse_utc("2020-02-29T23:59:59.999999").second == Approx(59.999999).margin(1e-12));  // strtod rounding
  CHECK(parse_utc("0001-01-01T00:00:00").year == 1);
  CHECK(parse_utc("9999-12-31T23:59:59").year == 9999);
}

TEST_CASE("parse_utc rejects what is not a real calendar instant, quoting the text and the field", "[time]") {
  const auto rejects = [](const std::string& text, const std::string& field) {
    try {
      parse_utc(text);
    } catch (const ConfigError& e) {
      const std::string msg = e.what();
      INFO(msg);
      CHECK(msg.find("\"" + text + "\"") != std::string::npos);
      CHECK(msg.find(field) != std::string::npos);
      return;
    }
    FAIL("no ConfigError for \"" << text << "\"");
  };
  rejects("2022-13-04T11:00:00", "month 13");
  rejects("2022-00-04T11:00:00", "month 0");
  rejects("2022-02-30T00:00:00", "day 30");
  rejects("2021-02-29T00:00:00", "day 29");  // 2021 is not a leap year
  rejects("1900-02-29T00:00:00", "day 29");  // century rule
  rejects("2022-04-31T00:00:00", "day 31");
  rejects("2022-06-04T24:00:00", "hour 24");
  rejects("2022-06-04T11:60:00", "minute 60");
  rejects("2022-06-04T11:00:60", "second 60");
  rejects("2022-06-04T11:00:61.5", "second 61.5");
  rejects("0000-01-01T00:00:00", "year 0");
  rejects("2022-06-04 11:00:00", "'T'");
  rejects("2022-6-4T11:00:00", "month");
  rejects("2022-06-04T11:00", "after the minute");
  rejects("2022-06-04T11:00:00.", "decimal point");
  rejects("2022-06-04T11:00:00+01:00", "unexpected text");
  rejects("", "year");
  CHECK_NOTHROW(parse_utc("2020-02-29T00:00:00"));  // leap year
  CHECK_NOTHROW(parse_utc("2000-02-29T00:00:00"));  // 400-year rule
}

TEST_CASE("utc_to_jd and format_utc validate the calendar", "[time]") {
  CHECK_THROWS_AS(utc_to_jd(cal(2022, 2, 29)), ConfigError);
  CHECK_THROWS_AS(utc_to_jd(cal(2022, 1, 1, 0, 0, 60.0)), ConfigError);
  CHECK_THROWS_AS(utc_to_jd(cal(2022, 1, 1, 0, 0, std::nan(""))), ConfigError);
  CHECK_THROWS_AS(utc_to_jd(cal(2022, 1, 1, -1)), ConfigError);
  CHECK_THROWS_WITH(utc_to_jd(cal(2022, 1, 32)), Catch::Contains("day 32"));
  CHECK_THROWS_AS(days_in_month(2022, 13), ConfigError);
  JulianDate bad;
  bad.day = std::nan("");
  CHECK_THROWS_AS(jd_to_utc(bad), ConfigError);
  CHECK_THROWS_AS(jd_to_gmst(bad), ConfigError);
  CHECK_THROWS_AS(decimal_year(bad), ConfigError);
}

TEST_CASE("format_utc prints milliseconds and carries the rounding", "[time]") {
  CHECK(format_utc(cal(2022, 6, 4, 11, 0, 0.0)) == "2022-06-04T11:00:00.000Z");
  CHECK(format_utc(cal(2022, 6, 4, 11, 0, 7.25)) == "2022-06-04T11:00:07.250Z");
  CHECK(format_utc(cal(2022, 12, 31, 23, 59, 59.9996)) == "2023-01-01T00:00:00.000Z");
  CHECK(format_utc(cal(2020, 2, 28, 23, 59, 59.9999)) == "2020-02-29T00:00:00.000Z");
  CHECK(format_utc(parse_utc("2022-06-04T11:00:00")) == "2022-06-04T11:00:00.000Z");
}

TEST_CASE("leap years and month lengths (Gregorian rule)", "[time]") {
  CHECK(is_leap_year(2000));
  CHECK(is_leap_year(2024));
  CHECK_FALSE(is_leap_year(1900));
  CHECK_FALSE(is_leap_year(2022));
  CHECK(days_in_month(2024, 2) == 29);
  CHECK(days_in_month(2023, 2) == 28);
  CHECK(days_in_month(2022, 4) == 30);
  CHECK(days_in_month(2022, 12) == 31);
}
