// Oracle: the bad-input contract of the scenario files (one test per rule): YAML syntax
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
#include "io_test_support.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::io;
using namespace srpgnc::sim;

namespace {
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
std::string scenarioError(const std::string& text) {
  return test::inputErrorText([&] { (void)parseScenario(text, "s2.yaml", test::paperDir()); });
}
}  // namespace

TEST(Scenario, PaperFileLoadsWithItsValues) {
  const Scenario sc = parseScenario(s2Text(), "s2.yaml", test::paperDir());
  EXPECT_EQ(sc.name, "s2_stationkeeping_qlaw");
  const sim::SimConfig& c = sc.config;
  EXPECT_NEAR(c.truth.srpParams.sigma, 1.0 / 74.0, 1e-15);
  EXPECT_NEAR(c.controller.srp.sigma, 1.0 / 74.0, 1e-15);
  EXPECT_NEAR(c.controller.alphaMax, 15.0 * kDegToRad, 1e-15);
  EXPECT_EQ(sc.gravityDegree, 16);
  EXPECT_EQ(c.truth.field.degree, 16);
  EXPECT_NEAR(c.duration, 35.0 * 86400.0, 1e-6);
  EXPECT_NEAR(sc.reference.a, 2000.0, 1e-12);
  EXPECT_NEAR(*sc.reference.eccentricity, 0.0707, 1e-15);
  EXPECT_NEAR(c.controller.reference.e, 0.0707, 1e-15);
  EXPECT_NEAR(c.controller.qlaw.rpMin, 283.0, 1e-9);
  // Initial state: the reference periapsis (-a(1 - e) z_ACH from the shifted origin) + 5 mm/s.
  EXPECT_NEAR(c.r0_ACH.z(), -2000.0 * (1.0 - 0.0707), 1e-9);
  EXPECT_NEAR(c.r0_ACH.x(), c.controller.xOffset, 1e-9);
  const double vp = std::sqrt(4.0 * (1.0 + 0.0707) / (2000.0 * (1.0 - 0.0707)));
  EXPECT_NEAR(c.v0_ACH.y(), vp + 0.005, 1e-12);
}

TEST(Scenario, SyntaxErrorGivesLineAndColumn) {
  const std::string msg = scenarioError(edited("duration_day: 35", "duration_day: [35"));
  EXPECT_TRUE(std::regex_search(msg, std::regex("^s2\\.yaml:[0-9]+:[0-9]+: YAML syntax error"))) << msg;
}

TEST(Scenario, UnknownKeyIsNamedWithSuggestion) {
  const std::string msg = scenarioError(edited("  alpha_max_deg: 15", "  alpha_max_degs: 15"));
  EXPECT_NE(msg.find("missing required key 'spacecraft.alpha_max_deg'; found unknown key 'spacecraft.alpha_max_degs'"),
            std::string::npos)
      << msg;
  const std::string msg2 = scenarioError(edited("control_period_s: 300", "control_period_s: 300\ncontrol_periods: 60"));
  EXPECT_NE(msg2.find("unknown key 'control_periods'; did you mean 'control_period_s'?"), std::string::npos) << msg2;
}

TEST(Scenario, MissingRequiredKey) {
  const std::string msg = scenarioError(edited("epoch: \"2025-01-01T00:00:00 TDB\"\n", ""));
  EXPECT_NE(msg.find("s2.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing required key 'epoch'"), std::string::npos) << msg;
}

TEST(Scenario, WrongType) {
  const std::string msg = scenarioError(edited("  rho: 0.5", "  rho: shiny"));
  EXPECT_NE(msg.find("key 'spacecraft.rho': value 'shiny' is not a number"), std::string::npos) << msg;
  const std::string msg2 = scenarioError(edited("  solar_tide: true", "  solar_tide: sometimes"));
  EXPECT_NE(msg2.find("'perturbations.solar_tide': value 'sometimes' is not true/false"), std::string::npos) << msg2;
}

TEST(Scenario, ValueOutOfRange) {
  std::string msg = scenarioError(edited("sigma_m2_per_kg: 0.013513513513513514", "sigma_m2_per_kg: -0.01"));
  EXPECT_NE(msg.find("'spacecraft.sigma_m2_per_kg': value '-0.01' must be in [1e-06, 100]"), std::string::npos) << msg;
  msg = scenarioError(edited("  alpha_max_deg: 15", "  alpha_max_deg: 120"));
  EXPECT_NE(msg.find("'spacecraft.alpha_max_deg': value '120' must be in [0.01, 90]"), std::string::npos) << msg;
  msg = scenarioError(edited("  degree: 16", "  degree: 20"));
  EXPECT_NE(msg.find("'gravity.degree': value '20' must be an integer in [0, 16]"), std::string::npos) << msg;
  msg = scenarioError(edited("  e: 0.0707", "  e: 1.3"));
  EXPECT_NE(msg.find("'reference.e': value '1.3' must be in (0, 1)"), std::string::npos) << msg;
  msg = scenarioError(edited("type: qlaw", "type: pid"));
  EXPECT_NE(msg.find("'controller.type': value 'pid' must be one of: none, constant, qlaw"), std::string::npos) << msg;
  msg = scenarioError(edited("  n: 4", "  n: 3"));
  EXPECT_NE(msg.find("'controller.n': value '3' must be an even number"), std::string::npos) << msg;
}

TEST(Scenario, MissingFiles) {
  std::string msg = scenarioError(edited("body: ../bodies/bennu.yaml", "body: ../bodies/vesta.yaml"));
  EXPECT_NE(msg.find("key 'body': value '../bodies/vesta.yaml' names a file that does not exist"), std::string::npos)
      << msg;
  msg = scenarioError(edited("file: ../../data/bennu/bennu_radar_16x16.csv", "file: ../../data/bennu/none.csv"));
  EXPECT_NE(msg.find("key 'gravity.file'"), std::string::npos) << msg;
  EXPECT_THROW((void)loadScenario("/nonexistent/scenario.yaml"), InputError);
}

TEST(Scenario, InconsistentMu) {
  const std::string msg =
      scenarioError(edited("file: ../../data/bennu/bennu_radar_16x16.csv", "file: ../../data/eros/eros_856_16x16.csv"));
  EXPECT_NE(msg.find("has mu = 444016"), std::string::npos) << msg;
}

TEST(Scenario, OrbitThatHitsTheBodyIsAnImpactEvent) {
  // Start 400 m from the centre with 1 cm/s tangential velocity: it falls onto the body.
  std::string t = edited(
      "initial_state:\n  type: frozen_periapsis_plus_dv   # reference periapsis, then the insertion error\n  "
      "dv_ach_mps: [0.0, 0.005, 0.0]",
      "initial_state:\n  type: cartesian\n  r_ach_m: [0.0, 0.0, -400.0]\n  v_ach_mps: [0.0, 0.01, 0.0]");
  t = t.replace(t.find("duration_day: 35"), 16, "duration_day: 2");
  const Scenario sc = parseScenario(t, "impact.yaml", test::paperDir());
  const sim::SimResult r = sim::simulate(sc.config);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, sim::EventKind::kImpact);
  EXPECT_NEAR(r.samples.back().r_SA_ACH.norm(), 290.0, 1e-3);  // stopped on the circumscribing sphere
  EXPECT_FALSE(r.failed());
}

TEST(Scenario, ImpactRadiusInsideTheFieldsReferenceSphereIsRejected) {
  // The 16x16 series diverges below R = 290 m; the mean radius (246 m) would let it be used there.
  const std::string msg = scenarioError(edited("  impact_radius: circumscribing", "  impact_radius: mean"));
  EXPECT_NE(msg.find("events.impact_radius"), std::string::npos) << msg;
  EXPECT_NE(msg.find("below the reference radius 290"), std::string::npos) << msg;
  EXPECT_NE(msg.find("bennu_radar_16x16.csv"), std::string::npos) << msg;
}

TEST(Scenario, EscapeRadiusBelowTheStartIsRejected) {
  const std::string msg = scenarioError(edited("  escape_radius_km: 10", "  escape_radius_km: 1"));
  EXPECT_NE(msg.find("escape_radius_km"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must exceed the initial radius"), std::string::npos) << msg;
}

TEST(Scenario, ControllerVariantDefaultsAreTheDocumentedOnes) {
  // The library has no default (configure() fails unset); the YAML fills the documented one.
  std::string t =
      edited("  angle_derivative: exact       # sign(sin(x - x_r)): the exact gradient of the angle distance\n", "");
  t = t.replace(t.find("  element_origin: centre"), std::string("  element_origin: centre").size(), "");
  const Scenario sc = parseScenario(t, "s2.yaml", test::paperDir());
  EXPECT_EQ(sc.config.controller.origin, kDefaultElementOrigin);
  EXPECT_EQ(sc.config.controller.qlaw.angleDerivative, kDefaultAngleDerivative);
}

TEST(Scenario, ValuesOutsideTheirPhysicalBoundsNameTheirOwnKey) {
  // Before: sigma 1e308 blamed controller/reference, a_km 1e308 the frozen-orbit design, alpha_max
  // 5e-324 passed the reader and failed later, duration_day 1e308 never ended.
  const struct {
    const char* from;
    const char* to;
    const char* key;
  } cases[] = {
      {"sigma_m2_per_kg: 0.013513513513513514", "sigma_m2_per_kg: 1e308",
       "'spacecraft.sigma_m2_per_kg': value '1e308'"},
      {"sigma_m2_per_kg: 0.013513513513513514", "sigma_m2_per_kg: 1e-308",
       "'spacecraft.sigma_m2_per_kg': value '1e-308'"},
      {"  alpha_max_deg: 15", "  alpha_max_deg: 5e-324", "'spacecraft.alpha_max_deg': value '5e-324'"},
      {"  a_km: 2.0", "  a_km: 1e308", "'reference.a_km': value '1e308'"},
      {"duration_day: 35", "duration_day: 1e308", "'duration_day': value '1e308'"},
      {"name: s2_stationkeeping_qlaw", "name: \"../../../x\"", "'name': value '../../../x'"},
  };
  for (const auto& c : cases) {
    const std::string msg = scenarioError(edited(c.from, c.to));
    EXPECT_NE(msg.find(c.key), std::string::npos) << c.to << " -> " << msg;
  }
}

TEST(Scenario, EscapeGuardBelowTheReferenceApoapsisIsRejectedWhereItIsWritten) {
  // Oracle: the reference apoapsis a_r (1 + e_r) = 2.0 km x 1.0707 = 2.1414 km of S2's block.
  std::string msg =
      scenarioError(edited("  element_origin: centre", "  element_origin: centre\n  escape_guard_apoapsis_km: 2.1"));
  EXPECT_NE(msg.find("s2.yaml:"), std::string::npos) << msg;
  EXPECT_NE(
      msg.find(
          "'controller.escape_guard_apoapsis_km': value '2.1' must be 0 (off) or above the reference apoapsis 2.1414"),
      std::string::npos)
      << msg;
  EXPECT_EQ(
      scenarioError(edited("  element_origin: centre", "  element_origin: centre\n  escape_guard_apoapsis_km: 2.2")),
      "(no error)");
}

TEST(Scenario, OneFacetTruthFliesTheFlatPlate) {
  // Oracle: the paper's flat plate. A truth of one facet with the panel's optics and
  // area / mass = sigma (74 m^2 over 5476 kg: the same double as 1/74) read from the file flies S2
  // as the plate does, to the rounding of the force's evaluation order (3.5e-16 of the force).
  const std::string facet =
      "truth:\n  mass_kg: 5476\n  facets:\n    - {area_m2: 74, normal: [0, 0, 1], rho: 0.5, s: 0.6666666666666666,"
      " eps_front: 0.5, eps_back: 0.5}\n";
  const Scenario plate = parseScenario(test::s2ScenarioText(2.0), "s2.yaml", test::paperDir());
  const Scenario faceted = parseScenario(test::s2ScenarioText(2.0) + facet, "s2.yaml", test::paperDir());
  ASSERT_EQ(faceted.config.truth.facets.size(), 1u);
  EXPECT_EQ(faceted.config.truth.mass, 5476.0);
  const sim::SimResult a = sim::simulate(plate.config), b = sim::simulate(faceted.config);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    worst = std::max(worst, (a.samples[k].r_SA_ACH - b.samples[k].r_SA_ACH).norm());
  }
  std::printf("one facet vs the plate over 2 days: %.2e m\n", worst);
  EXPECT_LT(worst, 1e-6);
  // A facet list without the mass, a mass without facets, and a bad facet name the key.
  EXPECT_NE(scenarioError(test::s2ScenarioText(2.0) + "truth:\n  facets:\n    - {area_m2: 74, normal: [0, 0, 1], rho: "
                                                      "0.5, s: 0.5, eps_front: 0.5, eps_back: 0.5}\n")
                .find("truth.mass_kg"),
            std::string::npos);
  EXPECT_NE(scenarioError(test::s2ScenarioText(2.0) + "truth:\n  mass_kg: 10\n").find("truth.mass_kg"),
            std::string::npos);
  EXPECT_NE(scenarioError(test::s2ScenarioText(2.0) + "truth:\n  mass_kg: 10\n  facets:\n    - {area_m2: -1, normal: "
                                                      "[0, 0, 1], rho: 0.5, s: 0.5, eps_front: 0.5, eps_back: 0.5}\n")
                .find("truth.facets[0].area_m2"),
            std::string::npos);
  EXPECT_NE(scenarioError(test::s2ScenarioText(2.0) + "truth:\n  mass_kg: 10\n  facets:\n    - {area_m2: 1, normal: "
                                                      "[0, 0, 0], rho: 0.5, s: 0.5, eps_front: 0.5, eps_back: 0.5}\n")
                .find("normal"),
            std::string::npos);
}

TEST(Scenario, BodyLightKeysReachTheTruthModel) {
  // Oracle: the keys' units (mag/deg to mag/rad: 180/pi) and the body file's mean radius as the
  // point source's sphere; each key out of its context names itself.
  const Scenario sc = parseScenario(test::s2ScenarioText(2.0) +
                                        "truth:\n  body_light: point\n  bond_albedo: 0.016\n  phase_law: linear\n"
                                        "  phase_slope_mag_per_deg: 0.04\n  thermal: isothermal\n",
                                    "s2.yaml", test::paperDir());
  const sim::TruthModel& t = sc.config.truth;
  EXPECT_EQ(t.bodyLight, sim::BodyLightModel::kPoint);
  EXPECT_EQ(t.bodyLightParams.bondAlbedo, 0.016);
  EXPECT_EQ(t.bodyLightParams.phaseLaw, srp::PhaseLaw::kLinear);
  EXPECT_NEAR(t.bodyLightParams.phaseSlope, 0.04 * 180.0 / kPi, 1e-15);
  EXPECT_EQ(t.bodyLightParams.thermal, srp::ThermalModel::kIsothermal);
  EXPECT_EQ(t.bodyLightParams.radius, sc.body.radiusMean);
  const Scenario plain = parseScenario(
      test::s2ScenarioText(2.0) + "truth:\n  body_light: point\n  bond_albedo: 0.016\n", "s2.yaml", test::paperDir());
  EXPECT_EQ(plain.config.truth.bodyLightParams.phaseLaw, srp::PhaseLaw::kLambert);         // the table's default
  EXPECT_EQ(plain.config.truth.bodyLightParams.thermal, srp::ThermalModel::kEquilibrium);  // the table's default
  const auto error = [](const std::string& truth) { return scenarioError(test::s2ScenarioText(2.0) + truth); };
  EXPECT_NE(error("truth:\n  body_light: point\n").find("truth.bond_albedo"), std::string::npos);
  EXPECT_NE(error("truth:\n  bond_albedo: 0.016\n").find("truth.bond_albedo"), std::string::npos);
  EXPECT_NE(error("truth:\n  body_light: point\n  bond_albedo: 0.016\n  phase_slope_mag_per_deg: 0.04\n")
                .find("truth.phase_slope_mag_per_deg"),
            std::string::npos);
  EXPECT_NE(error("truth:\n  body_light: shape\n  bond_albedo: 0.016\n").find("shape"), std::string::npos);
  EXPECT_NE(error("truth:\n  body_light: glow\n").find("truth.body_light"), std::string::npos);
}
