#include "ftsim/core/datetime.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "ftsim/core/text.hpp"

namespace ftsim {

long days_from_civil(long y, unsigned m, unsigned d) {
  // H. Hinnant's algorithm (public-domain description of the proleptic Gregorian calendar).
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long>(doe) - 719468;
}

double utc_seconds(long year, int month, int day, int hour, int minute, double second,
                   const SourceLocation& where) {
  static const int mdays[12] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  if (month < 1 || month > 12 || day < 1 || day > mdays[month - 1] ||
      (month == 2 && day == 29 && !leap) || hour < 0 || hour > 23 || minute < 0 || minute > 59 ||
      !(second >= 0 && second < 61))
    throw InputError(where, "not a valid date-time: " + std::to_string(year) + "-" +
                                std::to_string(month) + "-" + std::to_string(day) + " " +
                                std::to_string(hour) + ":" + std::to_string(minute));
  return static_cast<double>(
             days_from_civil(year, static_cast<unsigned>(month), static_cast<unsigned>(day))) *
             86400.0 +
         hour * 3600.0 + minute * 60.0 + second;
}

double parse_utc(const std::string& text0, const SourceLocation& where) {
  std::string t = text0;
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.erase(0, 1);
  auto bad = [&]() -> InputError {
    return InputError(where, "cannot read the date-time '" + text0 +
                                 "' (expected YYYY-MM-DDThh:mm[:ss][Z] in UTC, or YYYYMMDDhhmm)");
  };
  bool digits = !t.empty();
  for (char c : t) digits = digits && std::isdigit(static_cast<unsigned char>(c));
  if (digits && (t.size() == 12 || t.size() == 14)) {  // NOOS: YYYYMMDDhhmm[ss]
    auto num = [&](std::size_t a, std::size_t n) { return std::stoi(t.substr(a, n)); };
    return utc_seconds(num(0, 4), num(4, 2), num(6, 2), num(8, 2), num(10, 2),
                       t.size() == 14 ? num(12, 2) : 0, where);
  }
  if (t.size() >= 1 && (t.back() == 'Z' || t.back() == 'z')) t.pop_back();
  if (t.size() > 6 && t.compare(t.size() - 6, 6, "+00:00") == 0) t.resize(t.size() - 6);
  int y, mo, d, h = 0, mi = 0, consumed = 0;
  double s = 0;
  if (std::sscanf(t.c_str(), "%d-%d-%d%n", &y, &mo, &d, &consumed) != 3) throw bad();
  std::string rest = t.substr(static_cast<std::size_t>(consumed));
  if (!rest.empty()) {
    if (rest[0] != 'T' && rest[0] != ' ') throw bad();
    rest.erase(0, 1);
    int c2 = 0;
    if (std::sscanf(rest.c_str(), "%d:%d%n", &h, &mi, &c2) != 2) throw bad();
    rest = rest.substr(static_cast<std::size_t>(c2));
    if (!rest.empty()) {
      int c3 = 0;
      if (rest[0] != ':' || std::sscanf(rest.c_str() + 1, "%lf%n", &s, &c3) != 1) throw bad();
      if (static_cast<std::size_t>(c3) + 1 != rest.size()) throw bad();
    }
  }
  return utc_seconds(y, mo, d, h, mi, s, where);
}

std::string format_utc(double seconds) {
  const auto total = static_cast<long long>(std::llround(seconds));
  long long days = total / 86400, sod = total % 86400;
  if (sod < 0) {
    sod += 86400;
    --days;
  }
  // civil_from_days (Hinnant)
  long long z = days + 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const auto doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  long long y = static_cast<long long>(yoe) + era * 400;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  const unsigned d = doy - (153 * mp + 2) / 5 + 1;
  const unsigned m = mp < 10 ? mp + 3 : mp - 9;
  y += m <= 2;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lldZ", y, m, d, sod / 3600,
                (sod / 60) % 60, sod % 60);
  return buf;
}

std::pair<double, double> parse_cf_time_units(const std::string& units,
                                              const SourceLocation& where) {
  const std::string u = text::lower(units);
  const auto p = u.find(" since ");
  if (p == std::string::npos)
    throw InputError(where, "time units '" + units + "' are not '<unit> since <date-time>'");
  const std::string unit = u.substr(0, p);
  double scale = 0;
  if (unit == "seconds" || unit == "second" || unit == "s" || unit == "sec") scale = 1;
  if (unit == "minutes" || unit == "minute" || unit == "min") scale = 60;
  if (unit == "hours" || unit == "hour" || unit == "h") scale = 3600;
  if (unit == "days" || unit == "day" || unit == "d") scale = 86400;
  if (scale == 0) throw InputError(where, "unknown time unit '" + unit + "' in '" + units + "'");
  std::string ref = units.substr(p + 7);
  // "2013-01-01" or "2000-01-01 00:00:00" (optionally with a trailing zone of UTC).
  for (const char* z : {" UTC", " utc", " GMT", " +00:00", " 0:00"})
    if (ref.size() > std::string(z).size() &&
        ref.compare(ref.size() - std::string(z).size(), std::string(z).size(), z) == 0)
      ref.resize(ref.size() - std::string(z).size());
  return {scale, parse_utc(ref, where)};
}

}  // namespace ftsim
