// Oracle: the bad-input contract of the scenario files (issue 5, one test per rule): YAML syntax
// errors give file:line:column; unknown keys are named with the nearest valid key; missing keys,
// wrong types, out-of-range values and missing files are one-line errors naming file, key and
// value. And: an orbit that hits the body is a recorded event, not a crash.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/run_outputs.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "srpgnc/core/constants.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::app;

namespace {
std::string paperDir() { return (test::sourceDir() / "scenarios/paper").string(); }
std::string s2Text() {
  std::ifstream in(test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}
std::string edited(const std::string& from, const std::string& to) {
  std::string t = s2Text();
  const auto pos = t.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) t.replace(pos, from.size(), to);
  return t;
}
std::string errorOf(const std::string& text) {
  try {
    (void)parseScenario(text, "s2.yaml", paperDir());
  } catch (const InputError& ex) {
    return ex.what();
  }
  return "(no error)";
}
}  // namespace

TEST(Scenario, PaperFileLoadsWithItsValues) {
  const Scenario sc = parseScenario(s2Text(), "s2.yaml", paperDir());
  EXPECT_EQ(sc.name, "s2_stationkeeping_qlaw");
  EXPECT_NEAR(sc.srp.sigma, 1.0 / 74.0, 1e-15);
  EXPECT_NEAR(sc.alphaMax, 15.0 * kDegToRad, 1e-15);
  EXPECT_EQ(sc.gravityDegree, 16);
  EXPECT_NEAR(sc.duration, 35.0 * 86400.0, 1e-6);
  EXPECT_NEAR(sc.reference.a, 2000.0, 1e-12);
  EXPECT_NEAR(*sc.reference.eccentricity, 0.0707, 1e-15);
  EXPECT_NEAR(sc.dv_ACH.y(), 0.005, 1e-15);
  EXPECT_NEAR(sc.controllerParams.qlaw.rpMin, 283.0, 1e-9);
}

TEST(Scenario, SyntaxErrorGivesLineAndColumn) {
  const std::string msg = errorOf(edited("duration_day: 35", "duration_day: [35"));
  EXPECT_TRUE(std::regex_search(msg, std::regex("^s2\\.yaml:[0-9]+:[0-9]+: YAML syntax error"))) << msg;
}

TEST(Scenario, UnknownKeyIsNamedWithSuggestion) {
  const std::string msg = errorOf(edited("  alpha_max_deg: 15", "  alpha_max_degs: 15"));
  EXPECT_NE(msg.find("missing required key 'spacecraft.alpha_max_deg'; found unknown key 'spacecraft.alpha_max_degs'"),
            std::string::npos)
      << msg;
  const std::string msg2 = errorOf(edited("control_period_s: 300", "control_period_s: 300\ncontrol_periods: 60"));
  EXPECT_NE(msg2.find("unknown key 'control_periods'; did you mean 'control_period_s'?"), std::string::npos) << msg2;
}

TEST(Scenario, MissingRequiredKey) {
  const std::string msg = errorOf(edited("epoch: \"2025-01-01T00:00:00 TDB\"\n", ""));
  EXPECT_NE(msg.find("s2.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing required key 'epoch'"), std::string::npos) << msg;
}

TEST(Scenario, WrongType) {
  const std::string msg = errorOf(edited("  rho: 0.5", "  rho: shiny"));
  EXPECT_NE(msg.find("key 'spacecraft.rho': value 'shiny' is not a number"), std::string::npos) << msg;
  const std::string msg2 = errorOf(edited("  solar_tide: true", "  solar_tide: sometimes"));
  EXPECT_NE(msg2.find("'perturbations.solar_tide': value 'sometimes' is not true/false"), std::string::npos) << msg2;
}

TEST(Scenario, ValueOutOfRange) {
  std::string msg = errorOf(edited("sigma_m2_per_kg: 0.013513513513513514", "sigma_m2_per_kg: -0.01"));
  EXPECT_NE(msg.find("'spacecraft.sigma_m2_per_kg': value '-0.01' must be > 0"), std::string::npos) << msg;
  msg = errorOf(edited("  alpha_max_deg: 15", "  alpha_max_deg: 120"));
  EXPECT_NE(msg.find("'spacecraft.alpha_max_deg': value '120' must be in (0, 90]"), std::string::npos) << msg;
  msg = errorOf(edited("  degree: 16", "  degree: 20"));
  EXPECT_NE(msg.find("'gravity.degree': value '20' must be an integer in [0, 16]"), std::string::npos) << msg;
  msg = errorOf(edited("  e: 0.0707", "  e: 1.3"));
  EXPECT_NE(msg.find("'reference.e': value '1.3' must be in (0, 1)"), std::string::npos) << msg;
  msg = errorOf(edited("type: qlaw", "type: pid"));
  EXPECT_NE(msg.find("'controller.type': value 'pid' must be one of: none, constant, qlaw"), std::string::npos) << msg;
  msg = errorOf(edited("  n: 4", "  n: 3"));
  EXPECT_NE(msg.find("'controller.n': value '3' must be an even number"), std::string::npos) << msg;
}

TEST(Scenario, MissingFiles) {
  std::string msg = errorOf(edited("body: ../bodies/bennu.yaml", "body: ../bodies/vesta.yaml"));
  EXPECT_NE(msg.find("key 'body': value '../bodies/vesta.yaml' names a file that does not exist"), std::string::npos) << msg;
  msg = errorOf(edited("file: ../../data/bennu/bennu_radar_16x16.csv", "file: ../../data/bennu/none.csv"));
  EXPECT_NE(msg.find("key 'gravity.file'"), std::string::npos) << msg;
  EXPECT_THROW((void)loadScenario("/nonexistent/scenario.yaml"), InputError);
}

TEST(Scenario, InconsistentMu) {
  const std::string msg = errorOf(edited("file: ../../data/bennu/bennu_radar_16x16.csv", "file: ../../data/eros/eros_856_16x16.csv"));
  EXPECT_NE(msg.find("has mu = 444016"), std::string::npos) << msg;
}

TEST(Scenario, OrbitThatHitsTheBodyIsAnImpactEvent) {
  // Start 400 m from the centre with 1 cm/s tangential velocity: it falls onto the body.
  std::string t = edited("initial_state:\n  type: frozen_periapsis_plus_dv   # reference periapsis, then the insertion error\n  dv_ach_mps: [0.0, 0.005, 0.0]",
                         "initial_state:\n  type: cartesian\n  r_ach_m: [0.0, 0.0, -400.0]\n  v_ach_mps: [0.0, 0.01, 0.0]");
  t = t.replace(t.find("duration_day: 35"), 16, "duration_day: 2");
  const Scenario sc = parseScenario(t, "impact.yaml", paperDir());
  const SimulationResult r = simulate(sc);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].type, "impact");
  EXPECT_NEAR(r.samples.back().r_ACH.norm(), 290.0, 1e-3);  // stopped on the circumscribing sphere
  EXPECT_TRUE(r.numericalError.empty());
}
