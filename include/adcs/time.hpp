// time.hpp — UTC calendar <-> Julian date, decimal year, GMST.
//
// References:
//   [1] Vallado, D. A. (2013). Fundamentals of Astrodynamics and Applications, 4th ed. Microcosm Press.
//       Alg. 14 (JulianDate, p. 183), Alg. 22 (inverse, p. 202), Eq. 3-47 (GMST, p. 188).
//   [2] The assignment's appendix: jd_to_gmst (SatelliteToolbox.jl), reproduced in ../shared/spec.
//   [3] Fliegel & Van Flandern (1968), CACM 11(10): the integer Gregorian day number; it equals [1, Alg. 14/22]
//       on 1900..2100, where those are valid, and extends them to years 1..9999.
// Conventions:
//   * A Julian date is kept as two doubles, `day + frac`, with `day` a half-integer (midnight, x.5) and
//     0 <= frac < 1, so adding seconds over a run loses no precision (frac carries ~1e-16 day = 1e-11 s).
//   * UT1 = UTC (the assignment); no leap-second table: a UTC day has 86400 s.
//   * Decimal year (what IGRF wants): year + (seconds elapsed since Jan 1 00:00 UTC of that year) /
//     (seconds in that year: 365 or 366 days, Gregorian leap rule).
#pragma once
#include <cstddef>
#include <string>

namespace adcs {

struct UtcCalendar {
  int year = 2000;    // Gregorian year, 1 .. 9999
  int month = 1;      // 1 .. 12
  int day = 1;        // 1 .. days in month
  int hour = 0;       // 0 .. 23
  int minute = 0;     // 0 .. 59
  double second = 0;  // 0 <= second < 60
};

struct JulianDate {
  double day = 2451544.5;  // a half-integer: the Julian date of the preceding 0h UTC
  double frac = 0.0;       // fraction of the day since 0h UTC, 0 <= frac < 1
  double value() const { return day + frac; }  // the single-double JD (loses ~40 us of precision)
};

/// Calendar -> Julian date [1, Alg. 14], [3]. Throws ConfigError naming the field if not a real calendar instant.
JulianDate utc_to_jd(const UtcCalendar& utc);
/// Julian date -> calendar [1, Alg. 22], [3]. The seconds are not rounded: exact to frac's 1e-11 s resolution.
UtcCalendar jd_to_utc(const JulianDate& jd);
/// jd + seconds, renormalised so that 0 <= frac < 1.
JulianDate jd_add_seconds(const JulianDate& jd, double seconds);
/// Decimal year of a UTC instant (convention above).
double decimal_year(const UtcCalendar& utc);
double decimal_year(const JulianDate& jd);
/// out[i] = decimal_year(jd[i]) for i < n (decimal_year is this for one date), throwing for the first jd that
/// fails: the calendar year (integer divisions) is computed once per day of the dates, not per date (the
/// environment's samples, many a day).
void decimal_years(const JulianDate* jd, std::size_t n, double* out);
/// Greenwich mean sidereal time [rad, 0 <= gmst < 2 pi], exactly the assignment's appendix [2] ([1, Eq. 3-47]),
/// with t = (JD_UT1 - 2451545.0) / 36525 computed from the two parts of the date.
double jd_to_gmst(const JulianDate& jd_ut1);
/// ISO 8601 "YYYY-MM-DDThh:mm:ss[.fff][Z]" -> calendar ('t', 'z' accepted; no time-zone offsets; any number of
/// decimals). Throws ConfigError quoting the text and naming the bad field and its range (month 13, Feb 30,
/// hour 24, second >= 60, ...).
UtcCalendar parse_utc(const std::string& text);
/// Calendar -> "YYYY-MM-DDThh:mm:ss.sssZ" (seconds rounded to the millisecond, carried into the minute, hour,
/// day...). Throws ConfigError if `utc` is not a real calendar instant.
std::string format_utc(const UtcCalendar& utc);
bool is_leap_year(int year);
int days_in_month(int year, int month);  // throws ConfigError if month is outside 1..12

}  // namespace adcs
