// Oracles: docs/design.md §3 (independent implementation: Bennu at 2025-01-01 TDB is at 0.8971 au and
// g0 = 7.651e-8 m/s^2 for sigma = 1/74; the paper prints 7.661e-8, 0.14 % higher) and the
// error-message rules of the app layer, one test per rule.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "srpgnc/io/body_file.hpp"
#include "srpgnc/io/epoch_parse.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/srp/optical_srp.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::io;

namespace {
std::string bennuFile() { return (test::sourceDir() / "scenarios/bodies/bennu.yaml").string(); }

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

//! Write a variant of the Bennu file with `from` replaced by `to`, load it, return the error.
std::string errorForEdit(const std::string& from, const std::string& to) {
  std::string text = readAll(bennuFile());
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  // One file per test: ctest runs the tests of this file in parallel processes.
  const auto path =
      std::filesystem::temp_directory_path() /
      (std::string("srpgnc_body_edit_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml");
  std::ofstream(path) << text;
  try {
    (void)loadBodyFile(path.string());
  } catch (const InputError& ex) {
    return ex.what();
  }
  return "(no error)";
}
}  // namespace

TEST(BodyFile, BennuEnvironmentAtThePaperEpoch) {
  const BodyDescription body = loadBodyFile(bennuFile());
  EXPECT_EQ(body.name, "Bennu");
  EXPECT_DOUBLE_EQ(body.mu, 4.0);
  EXPECT_NEAR(body.rotationPeriod, 4.29 * 3600.0, 1e-9);
  ephemeris::HeliocentricOrbit orbit;
  ASSERT_TRUE(orbit.configure(body.orbit).ok());
  ephemeris::HeliocentricState s;
  orbit.evaluate(parseEpoch("2025-01-01T00:00:00 TDB", "t"), s);
  EXPECT_NEAR(s.d / kAstronomicalUnit, 0.8971, 0.00005);
  const double g0 = (1.0 / 74.0) * srp::solarPressure(s.d);
  EXPECT_NEAR(g0, 7.651e-8, 0.0005e-8);
  EXPECT_NEAR(7.661e-8 / g0 - 1.0, 0.0014, 0.0003);  // the documented paper offset
}

TEST(BodyFile, MissingKey) {
  const std::string msg = errorForEdit("mu_m3_per_s2: 4.0\n", "");
  EXPECT_NE(msg.find("missing required key 'mu_m3_per_s2'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("srpgnc_body_edit_MissingKey.yaml:"), std::string::npos) << msg;
}

TEST(BodyFile, NegativeValue) {
  const std::string msg = errorForEdit("radius_mean_m: 246.0", "radius_mean_m: -246.0");
  EXPECT_NE(msg.find("key 'radius_mean_m': value '-246.0' must be in [0.1, 10000000]"), std::string::npos) << msg;
}

TEST(BodyFile, UnknownKeyWithSuggestion) {
  const std::string msg = errorForEdit("  e: 0.2037450762416414\n", "  e: 0.2037450762416414\n  i_dg: 3\n");
  EXPECT_NE(msg.find("unknown key 'heliocentric_orbit.i_dg'; did you mean 'heliocentric_orbit.i_deg'?"),
            std::string::npos)
      << msg;
}

TEST(BodyFile, MisspelledRequiredKeyIsNamed) {
  const std::string msg = errorForEdit("  a_au:", "  a_AU:");
  EXPECT_NE(msg.find("missing required key 'heliocentric_orbit.a_au'; found unknown key 'heliocentric_orbit.a_AU'"),
            std::string::npos)
      << msg;
}

TEST(BodyFile, EccentricityOutOfRange) {
  const std::string msg = errorForEdit("  e: 0.2037450762416414", "  e: 1.2");
  EXPECT_NE(msg.find("'heliocentric_orbit.e': value '1.2' must be in [0, 0.99]"), std::string::npos) << msg;
}

TEST(BodyFile, BadEpochAndBadChoice) {
  std::string msg = errorForEdit("\"2011-01-01T00:00:00 TDB\"", "\"2011-01-01\"");
  EXPECT_NE(msg.find("heliocentric_orbit.epoch"), std::string::npos) << msg;
  msg = errorForEdit("model: iau_ra_dec", "model: iau");
  EXPECT_NE(msg.find("'pole.model': value 'iau' must be one of: iau_ra_dec, ach_z, minus_ach_z"), std::string::npos)
      << msg;
}

TEST(BodyFile, CircumscribingRadiusBelowMeanRadius) {
  const std::string msg = errorForEdit("radius_circumscribing_m: 290.0", "radius_circumscribing_m: 100.0");
  EXPECT_NE(msg.find("must be >= radius_mean_m"), std::string::npos) << msg;
}

TEST(BodyFile, MissingFile) { EXPECT_THROW((void)loadBodyFile("/nonexistent/body.yaml"), InputError); }
