#include "srpgnc/io/epoch_parse.hpp"

#include <cmath>
#include <cstdio>

#include "srpgnc/io/input_error.hpp"

namespace srpgnc::io {

namespace {

//! [-] longest epoch string accepted: "-YYYY-MM-DDTHH:MM:SS." + 20 fraction digits + " TDB" and
//! some blanks; anything longer is not an epoch (and is not echoed whole in the message).
constexpr std::size_t kMaxEpochLength = 64;

bool isSpace(char c) { return c == ' ' || c == '\t'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

//! A fixed number of digits at text[pos], advancing pos; false when they are not all digits.
bool digits(const std::string& text, std::size_t& pos, int count, int& out) {
  out = 0;
  for (int k = 0; k < count; ++k, ++pos) {
    if (pos >= text.size() || !isDigit(text[pos])) return false;
    out = out * 10 + (text[pos] - '0');
  }
  return true;
}
bool literal(const std::string& text, std::size_t& pos, char c) {
  if (pos >= text.size() || text[pos] != c) return false;
  ++pos;
  return true;
}

}  // namespace

time::Epoch parseEpoch(const std::string& text, const std::string& context) {
  // A hand-written scanner for "[-]YYYY-MM-DDTHH:MM:SS[.fff] SCALE" (no std::regex: it recursed
  // on long inputs and cost ~30 M instructions at start-up).
  const std::string shown = text.size() > kMaxEpochLength ? text.substr(0, kMaxEpochLength) + "..." : text;
  const auto fail = [&]() -> time::Epoch {
    throw InputError(context + ": value '" + shown + "' is not an epoch of the form YYYY-MM-DDTHH:MM:SS TDB");
  };
  if (text.size() > kMaxEpochLength) return fail();
  std::size_t pos = 0;
  while (pos < text.size() && isSpace(text[pos])) ++pos;
  const bool negative = literal(text, pos, '-');
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, whole = 0;
  if (!digits(text, pos, 4, year) || !literal(text, pos, '-') || !digits(text, pos, 2, month) ||
      !literal(text, pos, '-') || !digits(text, pos, 2, day) || !literal(text, pos, 'T') ||
      !digits(text, pos, 2, hour) || !literal(text, pos, ':') || !digits(text, pos, 2, minute) ||
      !literal(text, pos, ':') || !digits(text, pos, 2, whole)) {
    return fail();
  }
  double second = whole;
  if (literal(text, pos, '.')) {
    double scale = 0.1;
    const std::size_t first = pos;
    for (; pos < text.size() && isDigit(text[pos]); ++pos, scale *= 0.1) second += (text[pos] - '0') * scale;
    if (pos == first) return fail();
  }
  if (pos >= text.size() || !isSpace(text[pos])) return fail();
  while (pos < text.size() && isSpace(text[pos])) ++pos;
  const std::size_t scaleStart = pos;
  while (pos < text.size() && !isSpace(text[pos])) ++pos;
  const std::string scale = text.substr(scaleStart, pos - scaleStart);
  while (pos < text.size() && isSpace(text[pos])) ++pos;
  if (scale.empty() || pos != text.size()) return fail();
  if (scale != "TDB") {
    throw InputError(context + ": value '" + shown + "': time scale '" + scale +
                     "' is not supported; srpgnc uses TDB only");
  }
  if (negative) year = -year;
  if (month < 1 || month > 12 || day < 1 || day > time::daysInMonth(year, month) || hour > 23 || minute > 59 ||
      second >= 60.0) {
    throw InputError(context + ": value '" + shown + "' is not a valid calendar date and time");
  }
  return time::epochFromCalendar(year, month, day, hour, minute, second);
}

void appendCcsdsTime(std::string& out, time::Epoch epoch) {
  // Inverse of the Fliegel-Van Flandern day number (Richards 2013 algorithm).
  const double jd = epoch.julianDate() + 0.5;
  const double dayFloor = std::floor(jd);
  long jdn = static_cast<long>(dayFloor);
  long long ms = std::llround((jd - dayFloor) * 86400.0 * 1000.0);  // [ms] of the day
  if (ms >= 86400000LL) {
    ms -= 86400000LL;
    ++jdn;
  }
  const long f = jdn + 1401 + (((4 * jdn + 274277) / 146097) * 3) / 4 - 38;
  const long e = 4 * f + 3;
  const long g = (e % 1461) / 4;
  const long h = 5 * g + 2;
  const long day = (h % 153) / 5 + 1;
  const long month = ((h / 153 + 2) % 12) + 1;
  const long year = e / 1461 - 4716 + (12 + 2 - month) / 12;
  const auto digits = [&out](long long v, int width) {
    char buf[24];
    int n = 0;
    for (; v > 0 || n < width; v /= 10) buf[n++] = static_cast<char>('0' + v % 10);
    while (n > 0) out.push_back(buf[--n]);
  };
  if (year < 0) out.push_back('-');
  digits(year < 0 ? -year : year, year < 0 ? 3 : 4);  // printf's "%04ld"
  out.push_back('-');
  digits(month, 2);
  out.push_back('-');
  digits(day, 2);
  out.push_back('T');
  digits(ms / 3600000, 2);
  out.push_back(':');
  digits(ms / 60000 % 60, 2);
  out.push_back(':');
  digits(ms / 1000 % 60, 2);
  out.push_back('.');
  digits(ms % 1000, 3);
}

std::string formatEpoch(time::Epoch epoch) {
  std::string s;
  appendCcsdsTime(s, epoch);
  return s + " TDB";
}

}  // namespace srpgnc::io
