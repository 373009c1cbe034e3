// Oracle: the Julian dates of known calendar epochs (J2000 = JD 2451545.0) and the rules of the
// accepted format (TDB only, valid calendar dates).
#include <gtest/gtest.h>

#include <cstdio>
#include <ctime>
#include <random>

#include "srpgnc/io/epoch_parse.hpp"
#include "srpgnc/io/input_error.hpp"

using namespace srpgnc::io;

TEST(EpochParse, KnownEpochs) {
  EXPECT_DOUBLE_EQ(parseEpoch("2000-01-01T12:00:00 TDB", "t").tdbSecondsJ2000, 0.0);
  EXPECT_DOUBLE_EQ(parseEpoch("2025-01-01T00:00:00 TDB", "t").julianDate(), 2460676.5);
  EXPECT_NEAR(parseEpoch("2025-01-01T06:30:15.5 TDB", "t").tdbSecondsJ2000 -
                  parseEpoch("2025-01-01T00:00:00 TDB", "t").tdbSecondsJ2000,
              6 * 3600 + 30 * 60 + 15.5, 1e-6);
}

TEST(EpochParse, FormatRoundTrips) {
  for (const char* s : {"2025-01-01T00:00:00.000 TDB", "2011-01-01T00:00:00.000 TDB", "2024-02-29T23:59:59.250 TDB",
                        "1999-12-31T12:00:00.000 TDB"}) {
    EXPECT_EQ(formatEpoch(parseEpoch(s, "t")), s);
  }
}

// Oracle: the C library's civil calendar (gmtime_r of the POSIX time 2000-01-01T12:00:00 + s, a
// count without leap seconds, as TDB seconds are) and printf, on random epochs of +-150 years
// to the millisecond, each moved by up to 0.45 ms (the Julian date holds 4e-5 s here), which the
// format rounds away; every 4th epoch is a midnight, so that a move back carries into the date.
TEST(EpochParse, FormatMatchesTheCLibraryCalendar) {
  constexpr long long kJ2000Posix = 946728000;  // [s] 2000-01-01T12:00:00 UTC as POSIX time
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<long long> msDraw(-150LL * 365 * 86400000, 150LL * 365 * 86400000);
  std::uniform_real_distribution<double> jitter(-4.5e-4, 4.5e-4);  // [s]
  for (int k = 0; k < 20000; ++k) {
    long long ms = msDraw(rng);
    if (k % 4 == 0) ms = (ms / 86400000) * 86400000 + 43200000;  // a midnight (J2000 is noon)
    const srpgnc::time::Epoch e{static_cast<double>(ms) / 1000.0 + jitter(rng)};
    const long long s = (ms >= 0 ? ms / 1000 : (ms - 999) / 1000), milli = ms - 1000 * s;
    const std::time_t posix = static_cast<std::time_t>(kJ2000Posix + s);
    std::tm c{};
    ASSERT_NE(gmtime_r(&posix, &c), nullptr);
    char expected[64];
    std::snprintf(expected, sizeof expected, "%04d-%02d-%02dT%02d:%02d:%02d.%03lld TDB", c.tm_year + 1900, c.tm_mon + 1,
                  c.tm_mday, c.tm_hour, c.tm_min, c.tm_sec, milli);
    ASSERT_EQ(formatEpoch(e), expected) << "ms " << ms;
  }
}

TEST(EpochParse, RejectsBadEpochs) {
  for (const char* s : {"2025-01-01 00:00:00 TDB", "2025-01-01T00:00:00", "2025-13-01T00:00:00 TDB",
                        "2025-02-29T00:00:00 TDB", "2025-01-01T24:00:00 TDB", "yesterday", "2025-01-01T00:00:00. TDB",
                        "2025-1-01T00:00:00 TDB", "2025-01-01T00:00:00 TDB extra", "", " TDB"}) {
    EXPECT_THROW((void)parseEpoch(s, "scenario.yaml: key 'epoch'"), InputError) << s;
  }
  try {
    (void)parseEpoch("2025-01-01T00:00:00 UTC", "s.yaml: key 'epoch'");
    FAIL();
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("time scale 'UTC' is not supported"), std::string::npos);
    EXPECT_NE(std::string(ex.what()).find("s.yaml: key 'epoch'"), std::string::npos);
  }
}

TEST(EpochParse, VeryLongStringsAreRejectedQuicklyAndShownShort) {
  // Before: std::regex recursed on tens of thousands of characters and overflowed the stack.
  const std::string huge = "2025-01-01T00:00:00." + std::string(50000, '0') + " TDB";
  try {
    (void)parseEpoch(huge, "s.yaml: key 'epoch'");
    FAIL();
  } catch (const InputError& ex) {
    EXPECT_LT(std::string(ex.what()).size(), 200u);
  }
  // Fractions and signs still parse: the J2000 epoch and a fraction of a second after it.
  EXPECT_NEAR(parseEpoch("2000-01-01T12:00:00.25 TDB", "x").tdbSecondsJ2000, 0.25, 1e-9);
}
