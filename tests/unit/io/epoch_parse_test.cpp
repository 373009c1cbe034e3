// Oracle: the Julian dates of known calendar epochs (J2000 = JD 2451545.0) and the rules of the
// accepted format (TDB only, valid calendar dates).
#include <gtest/gtest.h>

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
