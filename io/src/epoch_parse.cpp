#include "srpgnc/io/epoch_parse.hpp"

#include <cmath>
#include <cstdio>
#include <regex>

#include "srpgnc/io/input_error.hpp"

namespace srpgnc::io {

time::Epoch parseEpoch(const std::string& text, const std::string& context) {
  static const std::regex kPattern(R"(^\s*(-?\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2}):(\d{2}(?:\.\d+)?)\s+(\S+)\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, kPattern)) {
    throw InputError(context + ": value '" + text + "' is not an epoch of the form YYYY-MM-DDTHH:MM:SS TDB");
  }
  if (m[7] != "TDB") {
    throw InputError(context + ": value '" + text + "': time scale '" + m[7].str() +
                     "' is not supported; srpgnc uses TDB only");
  }
  const int year = std::stoi(m[1]);
  const int month = std::stoi(m[2]);
  const int day = std::stoi(m[3]);
  const int hour = std::stoi(m[4]);
  const int minute = std::stoi(m[5]);
  const double second = std::stod(m[6]);
  if (month < 1 || month > 12 || day < 1 || day > time::daysInMonth(year, month) || hour > 23 || minute > 59 ||
      second >= 60.0) {
    throw InputError(context + ": value '" + text + "' is not a valid calendar date and time");
  }
  return time::epochFromCalendar(year, month, day, hour, minute, second);
}

std::string formatEpoch(time::Epoch epoch) {
  // Inverse of the Fliegel-Van Flandern day number (Richards 2013 algorithm).
  const double jd = epoch.julianDate() + 0.5;
  const double dayFloor = std::floor(jd);
  double secondsOfDay = (jd - dayFloor) * 86400.0;
  long jdn = static_cast<long>(dayFloor);
  secondsOfDay = std::round(secondsOfDay * 1000.0) / 1000.0;
  if (secondsOfDay >= 86400.0) {
    secondsOfDay -= 86400.0;
    ++jdn;
  }
  const long f = jdn + 1401 + (((4 * jdn + 274277) / 146097) * 3) / 4 - 38;
  const long e = 4 * f + 3;
  const long g = (e % 1461) / 4;
  const long h = 5 * g + 2;
  const long day = (h % 153) / 5 + 1;
  const long month = ((h / 153 + 2) % 12) + 1;
  const long year = e / 1461 - 4716 + (12 + 2 - month) / 12;
  const int hour = static_cast<int>(secondsOfDay / 3600.0);
  const int minute = static_cast<int>((secondsOfDay - hour * 3600.0) / 60.0);
  const double second = secondsOfDay - hour * 3600.0 - minute * 60.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%04ld-%02ld-%02ldT%02d:%02d:%06.3f TDB", year, month, day, hour, minute,
                second);
  return buffer;
}

}  // namespace srpgnc::io
