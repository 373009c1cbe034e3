#pragma once
//! Epochs as TDB seconds past J2000 (2000-01-01T12:00:00 TDB). Calendar strings are parsed in the
//! app layer; the calendar arithmetic lives here so that it is tested once.
#include "srpgnc/core/constants.hpp"

namespace srpgnc::time {

struct Epoch {
  double tdbSecondsJ2000 = 0.0;  //!< [s] TDB seconds past J2000

  [[nodiscard]] constexpr double julianDate() const noexcept {
    return kJulianDateJ2000 + tdbSecondsJ2000 / kSecondsPerDay;
  }
  [[nodiscard]] static constexpr Epoch fromJulianDate(double jd) noexcept {
    return Epoch{(jd - kJulianDateJ2000) * kSecondsPerDay};
  }
  [[nodiscard]] constexpr Epoch plusSeconds(double dt) const noexcept { return Epoch{tdbSecondsJ2000 + dt}; }
};

//! [s] seconds from `from` to `to`.
[[nodiscard]] constexpr double secondsBetween(Epoch from, Epoch to) noexcept {
  return to.tdbSecondsJ2000 - from.tdbSecondsJ2000;
}

//! Julian date of a proleptic Gregorian calendar date and time of day in the same time scale
//! (Fliegel & Van Flandern 1968 integer day number; valid for any year > -4800).
[[nodiscard]] constexpr double julianDateFromCalendar(int year, int month, int day, int hour, int minute,
                                                      double second) noexcept {
  const int a = (14 - month) / 12;
  const int y = year + 4800 - a;
  const int m = month + 12 * a - 3;
  const long jdn = day + (153 * m + 2) / 5 + 365L * y + y / 4 - y / 100 + y / 400 - 32045;
  return static_cast<double>(jdn) - 0.5 + (hour + (minute + second / 60.0) / 60.0) / 24.0;
}

//! Epoch of a calendar date and time of day in TDB, exact to the double resolution of seconds
//! past J2000 (no detour through a Julian date, whose ulp is ~40 us).
[[nodiscard]] constexpr Epoch epochFromCalendar(int year, int month, int day, int hour, int minute,
                                                double second) noexcept {
  // Integer day number of the date at 12:00, minus that of 2000-01-01 (JD 2451545).
  const double jdNoon = julianDateFromCalendar(year, month, day, 12, 0, 0.0);
  const double days = jdNoon - kJulianDateJ2000;  // an exact integer
  return Epoch{days * kSecondsPerDay + (hour - 12) * 3600.0 + minute * 60.0 + second};
}

//! Days in a month of the proleptic Gregorian calendar (for validating parsed dates).
[[nodiscard]] constexpr int daysInMonth(int year, int month) noexcept {
  constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month < 1 || month > 12) return 0;
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return kDays[month - 1] + ((month == 2 && leap) ? 1 : 0);
}

}  // namespace srpgnc::time
