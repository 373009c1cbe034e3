// Oracle: published Julian dates (Meeus, Astronomical Algorithms, ch. 7: 2000-01-01 12:00 =
// JD 2451545.0, 1957-10-04.81 = JD 2436116.31, 1987-06-19 12:00 = JD 2446966.0) and the Horizons
// epoch 2011-01-01 00:00 = JD 2455562.5 quoted in shared/data.
#include <gtest/gtest.h>

#include "srpgnc/time/epoch.hpp"

using srpgnc::time::Epoch;
using srpgnc::time::julianDateFromCalendar;

TEST(Epoch, CalendarToJulianDateMatchesPublishedValues) {
  EXPECT_DOUBLE_EQ(julianDateFromCalendar(2000, 1, 1, 12, 0, 0.0), 2451545.0);
  EXPECT_DOUBLE_EQ(julianDateFromCalendar(1987, 6, 19, 12, 0, 0.0), 2446966.0);
  EXPECT_NEAR(julianDateFromCalendar(1957, 10, 4, 19, 26, 24.0), 2436116.31, 1e-9);
  EXPECT_DOUBLE_EQ(julianDateFromCalendar(2011, 1, 1, 0, 0, 0.0), 2455562.5);
  EXPECT_DOUBLE_EQ(julianDateFromCalendar(2025, 1, 1, 0, 0, 0.0), 2460676.5);
}

TEST(Epoch, J2000IsZeroSecondsAndRoundTrips) {
  EXPECT_DOUBLE_EQ(Epoch::fromJulianDate(2451545.0).tdbSecondsJ2000, 0.0);
  const Epoch e = Epoch::fromJulianDate(2460676.5);
  EXPECT_DOUBLE_EQ(e.julianDate(), 2460676.5);
  EXPECT_DOUBLE_EQ(srpgnc::time::secondsBetween(e, e.plusSeconds(86400.0)), 86400.0);
}

TEST(Epoch, CalendarEpochIsExactInSeconds) {
  const auto t0 = srpgnc::time::epochFromCalendar(2025, 1, 1, 0, 0, 0.0);
  EXPECT_DOUBLE_EQ(t0.julianDate(), 2460676.5);
  EXPECT_EQ(srpgnc::time::epochFromCalendar(2025, 1, 1, 6, 30, 15.5).tdbSecondsJ2000 - t0.tdbSecondsJ2000, 23415.5);
  EXPECT_EQ(srpgnc::time::epochFromCalendar(2000, 1, 1, 12, 0, 0.0).tdbSecondsJ2000, 0.0);
}

TEST(Epoch, DaysInMonthFollowsGregorianLeapRule) {
  EXPECT_EQ(srpgnc::time::daysInMonth(2024, 2), 29);
  EXPECT_EQ(srpgnc::time::daysInMonth(1900, 2), 28);
  EXPECT_EQ(srpgnc::time::daysInMonth(2000, 2), 29);
  EXPECT_EQ(srpgnc::time::daysInMonth(2025, 4), 30);
  EXPECT_EQ(srpgnc::time::daysInMonth(2025, 13), 0);
}
