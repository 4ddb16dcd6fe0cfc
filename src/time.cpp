// time.cpp — UTC calendar <-> two-part Julian date, decimal year, GMST, ISO 8601 text.
//
// References:
//   [1] Vallado, D. A. (2013). Fundamentals of Astrodynamics and Applications, 4th ed. Microcosm Press.
//       Alg. 14 (JulianDate, p. 183), Alg. 22 (JD -> calendar, p. 202), Eq. 3-47 (GMST, p. 188).
//   [2] The assignment's appendix: jd_to_gmst / j2000_to_gmst (SatelliteToolbox.jl).
//   [3] Fliegel, H. F. & Van Flandern, T. C. (1968). "A machine algorithm for processing calendar dates".
//       Communications of the ACM 11(10), 657. The integer Gregorian day number used here.
// Method: [1, Alg. 14] and [1, Alg. 22] are written for 1900..2100 (they omit the century rule); the integer
//   day-number algorithm of [3] coincides with them there and is valid for the whole Gregorian range 1..9999
//   of UtcCalendar. The day number gives `day` exactly (a half-integer is exact in a double); the time of day
//   goes to `frac` alone, so no precision is lost to the 2.4e6 of the day.
#include "adcs/time.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "adcs/error.hpp"
#include "adcs/remainder.hpp"
#include "adcs/units.hpp"

namespace adcs {
namespace {

constexpr double seconds_per_day = units::seconds_per_day;
constexpr int days_per_month[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};

// Julian day number (the JD at noon) of a Gregorian date [3].
long long julian_day_number(int year, int month, int day) {
  const long long a = (14 - month) / 12;
  const long long y = static_cast<long long>(year) + 4800 - a;
  const long long m = month + 12 * a - 3;
  return day + (153 * m + 2) / 5 + 365 * y + y / 4 - y / 100 + y / 400 - 32045;
}

// Inverse of julian_day_number [3] (Richards' form of the same integer algorithm).
void calendar_from_day_number(long long jdn, int& year, int& month, int& day) {
  const long long a = jdn + 32044;
  const long long b = (4 * a + 3) / 146097;
  const long long c = a - 146097 * b / 4;
  const long long d = (4 * c + 3) / 1461;
  const long long e = c - 1461 * d / 4;
  const long long m = (5 * e + 2) / 153;
  day = static_cast<int>(e - (153 * m + 2) / 5 + 1);
  month = static_cast<int>(m + 3 - 12 * (m / 10));
  year = static_cast<int>(100 * b + d - 4800 + m / 10);
}

// day: the largest half-integer <= day + frac; frac in [0, 1). Exact for the magnitudes of Julian dates.
JulianDate normalise(double day, double frac) {
  const double d0 = std::floor(day + 0.5) - 0.5;  // half-integer <= day
  double rem = (day - d0) + frac;                 // day - d0 in [0, 1): exact (Sterbenz)
  const double k = std::floor(rem);
  JulianDate jd;
  jd.day = d0 + k;
  jd.frac = rem - k;
  if (jd.frac >= 1.0) {  // rem - k rounded up to 1 (rem just below an integer)
    jd.day += 1.0;
    jd.frac = 0.0;
  }
  return jd;
}

std::string field_range(const char* field, long long value, int lo, int hi) {
  return std::string(field) + " " + std::to_string(value) + " is outside " + std::to_string(lo) + ".." +
         std::to_string(hi);
}

// Returns an empty string if `utc` is a real calendar instant, else what is wrong with it (field, value, range).
std::string calendar_problem(const UtcCalendar& utc) {
  if (utc.year < 1 || utc.year > 9999) return field_range("year", utc.year, 1, 9999);
  if (utc.month < 1 || utc.month > 12) return field_range("month", utc.month, 1, 12);
  const int dim = days_in_month(utc.year, utc.month);
  if (utc.day < 1 || utc.day > dim) {
    return field_range("day", utc.day, 1, dim) + " (days in " + std::to_string(utc.year) + "-" +
           (utc.month < 10 ? "0" : "") + std::to_string(utc.month) + ")";
  }
  if (utc.hour < 0 || utc.hour > 23) return field_range("hour", utc.hour, 0, 23);
  if (utc.minute < 0 || utc.minute > 59) return field_range("minute", utc.minute, 0, 59);
  if (!(utc.second >= 0.0 && utc.second < 60.0)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", utc.second);
    return std::string("second ") + buf + " is outside [0, 60) (no leap seconds)";
  }
  return {};
}

// A Julian date that is finite and within +-1e9 days (far beyond years 1..9999), so that the integer day
// number cannot overflow.
void check_finite(const JulianDate& jd, const char* where) {
  if (!(std::isfinite(jd.day) && std::isfinite(jd.frac) && std::abs(jd.day) < 1e9 && std::abs(jd.frac) < 1e9)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "day = %.17g, frac = %.17g", jd.day, jd.frac);
    throw ConfigError(std::string(where) + ": Julian date " + buf + " is not finite or beyond +-1e9 days");
  }
}

}  // namespace

bool is_leap_year(int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

int days_in_month(int year, int month) {
  if (month < 1 || month > 12) throw ConfigError("days_in_month: " + field_range("month", month, 1, 12));
  return (month == 2 && is_leap_year(year)) ? 29 : days_per_month[month - 1];
}

JulianDate utc_to_jd(const UtcCalendar& utc) {
  const std::string problem = calendar_problem(utc);
  if (!problem.empty()) throw ConfigError("UTC calendar instant: " + problem);
  JulianDate jd;
  jd.day = static_cast<double>(julian_day_number(utc.year, utc.month, utc.day)) - 0.5;
  const double sod = (utc.hour * 60.0 + utc.minute) * 60.0 + utc.second;  // seconds of day, < 86400
  jd.frac = sod / seconds_per_day;
  if (jd.frac >= 1.0) jd.frac = std::nextafter(1.0, 0.0);  // sod just below 86400 cannot round to a new day
  return jd;
}

UtcCalendar jd_to_utc(const JulianDate& jd_in) {
  check_finite(jd_in, "jd_to_utc");
  const JulianDate jd = normalise(jd_in.day, jd_in.frac);
  UtcCalendar utc;
  calendar_from_day_number(static_cast<long long>(jd.day + 0.5), utc.year, utc.month, utc.day);
  double sod = jd.frac * seconds_per_day;  // [0, 86400]: may round up to 86400 when frac is 1 - ulp
  if (sod >= seconds_per_day) sod = std::nextafter(seconds_per_day, 0.0);
  int hour = static_cast<int>(sod / 3600.0);
  if (hour > 23) hour = 23;
  double rest = sod - hour * 3600.0;
  int minute = static_cast<int>(rest / 60.0);
  if (minute > 59) minute = 59;
  double second = rest - minute * 60.0;
  if (second < 0.0) second = 0.0;
  if (second >= 60.0) second = std::nextafter(60.0, 0.0);
  utc.hour = hour;
  utc.minute = minute;
  utc.second = second;
  return utc;
}

JulianDate jd_add_seconds(const JulianDate& jd, double seconds) {
  // Whole days go to `day` exactly; only the remainder (< 1 day) is divided and added to `frac`.
  const double whole_days = std::floor(seconds / seconds_per_day);
  const double rem_seconds = seconds - whole_days * seconds_per_day;
  return normalise(jd.day + whole_days, jd.frac + rem_seconds / seconds_per_day);
}

double decimal_year(const JulianDate& jd) {
  double y = 0;
  decimal_years(&jd, 1, &y);
  return y;
}

void decimal_years(const JulianDate* jd_in, std::size_t n, double* out) {
  // Only the year of the calendar date is needed (jd_to_utc's date part; its time of day is not), and it depends
  // on the normalised day alone: computed once per day of the dates (the environment's samples, many a day).
  double day_at_hand = std::numeric_limits<double>::quiet_NaN();  // (never equal: the first date computes them)
  int year = 0;
  double jan1 = 0, days_in_year = 0;
  for (std::size_t i = 0; i < n; ++i) {
    check_finite(jd_in[i], "decimal_year");
    const JulianDate jd = normalise(jd_in[i].day, jd_in[i].frac);
    if (!(jd.day == day_at_hand)) {
      int month = 0, day = 0;
      calendar_from_day_number(static_cast<long long>(jd.day + 0.5), year, month, day);
      jan1 = static_cast<double>(julian_day_number(year, 1, 1)) - 0.5;
      days_in_year = is_leap_year(year) ? 366.0 : 365.0;
      day_at_hand = jd.day;
    }
    out[i] = year + ((jd.day - jan1) + jd.frac) / days_in_year;
  }
}

double decimal_year(const UtcCalendar& utc) { return decimal_year(utc_to_jd(utc)); }

double jd_to_gmst(const JulianDate& jd_ut1) {
  check_finite(jd_ut1, "jd_to_gmst");
  // [2]: t_ut1 = (JD_UT1 - 2451545.0) / 36525, from the two parts (day - 2451545.0 is exact).
  const double t = ((jd_ut1.day - 2451545.0) + jd_ut1.frac) / 36525.0;
  // [2] / [1, Eq. 3-47]: theta [s] = 67310.54841 + (876600 h + 8640184.812866 s) t + 0.093104 t^2 - 6.2e-6 t^3,
  // evaluated by Horner's rule as Julia's @evalpoly does.
  double theta = 67310.54841 + t * ((876600.0 * 3600.0 + 8640184.812866) + t * (0.093104 + t * (-6.2e-6)));
  // Julia's mod(theta, 86400): result in [0, 86400) for either sign of theta.
  theta = fmod_exact(theta, seconds_per_day);  // std::fmod's bits (remainder.hpp)
  if (theta < 0.0) theta += seconds_per_day;
  double gmst = theta * units::pi / 43200.0;
  if (gmst >= units::two_pi) gmst -= units::two_pi;  // theta within an ulp of 86400
  if (gmst < 0.0) gmst = 0.0;
  return gmst;
}

UtcCalendar parse_utc(const std::string& text) {
  const auto fail = [&text](const std::string& what) -> ConfigError {
    return ConfigError("UTC time \"" + text + "\": " + what +
                       " (expected YYYY-MM-DDThh:mm:ss[.fff][Z], a real Gregorian instant, years 1..9999)");
  };
  const std::size_t n = text.size();
  // Reads `width` digits at `pos` into `out`; false if any is not a digit.
  const auto digits = [&text, n](std::size_t pos, std::size_t width, int& out) {
    if (pos + width > n) return false;
    int v = 0;
    for (std::size_t k = pos; k < pos + width; ++k) {
      const char c = text[k];
      if (c < '0' || c > '9') return false;
      v = v * 10 + (c - '0');
    }
    out = v;
    return true;
  };
  const auto sep = [&text, n](std::size_t pos, char c) { return pos < n && text[pos] == c; };

  UtcCalendar utc;
  if (!digits(0, 4, utc.year)) throw fail("the year is not 4 digits");
  if (!sep(4, '-')) throw fail("expected '-' after the year");
  if (!digits(5, 2, utc.month)) throw fail("the month is not 2 digits");
  if (!sep(7, '-')) throw fail("expected '-' after the month");
  if (!digits(8, 2, utc.day)) throw fail("the day is not 2 digits");
  if (!(sep(10, 'T') || sep(10, 't'))) throw fail("expected 'T' between the date and the time");
  if (!digits(11, 2, utc.hour)) throw fail("the hour is not 2 digits");
  if (!sep(13, ':')) throw fail("expected ':' after the hour");
  if (!digits(14, 2, utc.minute)) throw fail("the minute is not 2 digits");
  if (!sep(16, ':')) throw fail("expected ':' after the minute");
  int whole_seconds = 0;
  if (!digits(17, 2, whole_seconds)) throw fail("the second is not 2 digits");
  std::size_t end = 19;
  if (sep(end, '.')) {
    ++end;
    const std::size_t first = end;
    while (end < n && text[end] >= '0' && text[end] <= '9') ++end;
    if (end == first) throw fail("no digits after the decimal point of the seconds");
  }
  double second = 0.0;
  const auto res = std::from_chars(text.data() + 17, text.data() + end, second);
  if (res.ec != std::errc() || res.ptr != text.data() + end) throw fail("the seconds are not a number");
  utc.second = second;
  if (sep(end, 'Z') || sep(end, 'z')) ++end;
  if (end != n) throw fail("unexpected text \"" + text.substr(end) + "\" after the seconds");

  const std::string problem = calendar_problem(utc);
  if (!problem.empty()) throw fail(problem);
  return utc;
}

std::string format_utc(const UtcCalendar& utc_in) {
  const std::string problem = calendar_problem(utc_in);
  if (!problem.empty()) throw ConfigError("UTC calendar instant: " + problem);
  // Round to the millisecond first, then carry through minutes, hours and days (59.9996 s -> next minute).
  UtcCalendar utc = utc_in;
  long long ms = std::llround(utc.second * 1000.0);
  utc.second = 0.0;
  JulianDate jd = utc_to_jd(utc);
  int extra_days = 0;
  long long ms_of_day = (static_cast<long long>(utc.hour) * 3600 + utc.minute * 60) * 1000 + ms;
  if (ms_of_day >= 86400000LL) {
    ms_of_day -= 86400000LL;
    extra_days = 1;
  }
  jd.day += extra_days;
  jd.frac = 0.0;
  UtcCalendar date = jd_to_utc(jd);
  const int hour = static_cast<int>(ms_of_day / 3600000LL);
  const int minute = static_cast<int>((ms_of_day / 60000LL) % 60);
  const int sec = static_cast<int>((ms_of_day / 1000LL) % 60);
  const int milli = static_cast<int>(ms_of_day % 1000);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", date.year, date.month, date.day, hour,
                minute, sec, milli);
  return buf;
}

}  // namespace adcs
