// The paper's scenarios end to end, each checking its claim. Oracles: the paper's statements
// (S0 escapes in ~8 d; S1 bound, not converged; S2 converges; S3 completes in ~10 d; S4 in ~5 d)
// and the independent point-mass implementation quoted in DESIGN.md §7 and issue 5 (S0 energy
// positive at ~8.1 d; +5.0 mm/s exact/shifted escapes at ~18 d; +4.9 bound; +5.1 exact/shifted
// escapes; S3/S4 converged at ~10 d / ~5.5 d, which matches our "confirmed" time: window start
// plus two orbits). Tolerances state how close "within reason" is.
#include <gtest/gtest.h>

#include <cmath>

#include "srpgnc/io/run_outputs.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "srpgnc/core/constants.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::app;

namespace {
struct ScenarioRun {
  Scenario sc;
  SimulationResult r;
  Convergence c;
  [[nodiscard]] double confirmedDay() const { return c.tConfirmed / kSecondsPerDay; }
  [[nodiscard]] double endDay() const { return r.samples.back().t / kSecondsPerDay; }
};

ScenarioRun run(const std::string& file) {
  ScenarioRun out{loadScenario((test::sourceDir() / "scenarios/paper" / file).string()), {}, {}};
  out.r = simulate(out.sc);
  out.c = convergenceOf(out.sc, out.r);
  EXPECT_TRUE(out.r.numericalError.empty()) << out.r.numericalError;
  for (const Sample& s : out.r.samples) {
    EXPECT_TRUE(s.r_ACH.allFinite() && std::isfinite(s.V) && std::isfinite(s.elements.a));
  }
  std::printf("%s: end %.3f d, events %zu%s, converged %s", file.c_str(), out.endDay(), out.r.events.size(),
              out.r.events.empty() ? "" : (" (" + out.r.events[0].type + ")").c_str(), out.c.converged ? "yes" : "no");
  if (out.c.converged) std::printf(" (window start %.2f d, confirmed %.2f d)", out.c.tConverged / kSecondsPerDay, out.confirmedDay());
  std::printf(", wall %.3f s\n", out.r.wallSeconds);
  return out;
}

bool hasEvent(const ScenarioRun& r, const std::string& prefix) {
  for (const Event& e : r.r.events) {
    if (e.type.rfind(prefix, 0) == 0) return true;
  }
  return false;
}
}  // namespace

TEST(PaperScenarios, S0UncontrolledEscapesInAboutEightDays) {
  const ScenarioRun r = run("s0_uncontrolled.yaml");
  ASSERT_TRUE(hasEvent(r, "escape_energy"));
  EXPECT_NEAR(r.r.events[0].t / kSecondsPerDay, 8.1, 0.4);  // independent: 8.1 d (point mass); 16x16: 8.04 d
}

TEST(PaperScenarios, S1ConstantGainStaysBoundButDoesNotConverge) {
  const ScenarioRun r = run("s1_stationkeeping_constant_gain.yaml");
  EXPECT_TRUE(r.r.events.empty());
  EXPECT_NEAR(r.endDay(), 35.0, 1e-9);
  EXPECT_FALSE(r.c.converged);
}

TEST(PaperScenarios, S2QlawConvergesWithTheSixteenBySixteenField) {
  // The paper: "converges to the reference almost perfectly" in 35 days (Figs. 7-8).
  const ScenarioRun r = run("s2_stationkeeping_qlaw.yaml");
  EXPECT_TRUE(r.r.events.empty());
  EXPECT_NEAR(r.endDay(), 35.0, 1e-9);
  ASSERT_TRUE(r.c.converged);
  EXPECT_LT(r.confirmedDay(), 30.0);
  ASSERT_TRUE(r.c.finalMeanAvailable);
  EXPECT_LT(std::abs(r.c.finalMeanDa), 50.0);
  EXPECT_LT(std::abs(r.c.finalMeanDe), 0.01);
}

TEST(PaperScenarios, S2LiteralDerivativeShiftedOriginIsBoundButNotConvergedWithTheField) {
  const ScenarioRun r = run("s2_paper_shifted.yaml");
  EXPECT_TRUE(r.r.events.empty());
  EXPECT_FALSE(r.c.converged);
  double vMax = 0.0;
  for (const Sample& s : r.r.samples) vMax = std::max(vMax, s.V);
  EXPECT_LT(r.r.samples.back().V, 0.1 * vMax);  // V still falls by an order of magnitude
}

TEST(PaperScenarios, S2PointMassConvergesAsTheIndependentImplementation) {
  const ScenarioRun r = run("s2_point_mass.yaml");
  EXPECT_TRUE(r.r.events.empty());
  ASSERT_TRUE(r.c.converged);
  EXPECT_GT(r.c.tConverged / kSecondsPerDay, 10.0);
  EXPECT_LT(r.c.tConverged / kSecondsPerDay, 20.0);
}

TEST(PaperScenarios, S2RobustNeighbours) {
  const ScenarioRun bound = run("s2_dv4p9_bound.yaml");
  EXPECT_TRUE(bound.r.events.empty());
  EXPECT_NEAR(bound.endDay(), 35.0, 1e-9);
  const ScenarioRun escape = run("s2_dv5p1_exact_shifted_escape.yaml");
  EXPECT_TRUE(hasEvent(escape, "escape"));
  const ScenarioRun boundary = run("s2_exact_shifted.yaml");
  ASSERT_TRUE(hasEvent(boundary, "escape"));
  EXPECT_NEAR(boundary.r.events[0].t / kSecondsPerDay, 18.0, 2.5);  // independent: ~18 d (point mass)
}

TEST(PaperScenarios, S3TransferOsirisRexCompletesInAboutTenDays) {
  const ScenarioRun r = run("s3_transfer_osirisrex.yaml");
  EXPECT_TRUE(r.r.events.empty());
  ASSERT_TRUE(r.c.converged);
  EXPECT_NEAR(r.confirmedDay(), 10.0, 1.5);
}

TEST(PaperScenarios, S4TransferHayabusaCompletesInAboutFiveDays) {
  const ScenarioRun r = run("s4_transfer_hayabusa.yaml");
  EXPECT_TRUE(r.r.events.empty());
  ASSERT_TRUE(r.c.converged);
  EXPECT_NEAR(r.confirmedDay(), 5.5, 1.0);
  const ScenarioRun s3 = run("s3_transfer_osirisrex.yaml");
  EXPECT_LT(r.c.tConverged, s3.c.tConverged);  // the larger sigma transfers faster
}

TEST(PaperScenarios, HalvingRtolMovesTheFinalS2PositionByLessThanOneMetre) {
  Scenario sc = loadScenario((test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml").string());
  const SimulationResult a = simulate(sc);
  sc.integrator.rtol *= 0.5;
  const SimulationResult b = simulate(sc);
  ASSERT_FALSE(a.samples.empty());
  ASSERT_FALSE(b.samples.empty());
  ASSERT_EQ(a.samples.back().t, b.samples.back().t);
  const double d = (a.samples.back().r_ACH - b.samples.back().r_ACH).norm();
  std::printf("S2 35 d: |r(rtol) - r(rtol/2)| = %.3f m (rhs evals %ld vs %ld)\n", d, a.stats.rhsEvals, b.stats.rhsEvals);
  EXPECT_LT(d, 1.0);
}

TEST(PaperScenarios, PolyhedronGravityAgreesWithTheSeriesOutsideTheBrillouinSphere) {
  // Oracle: the polyhedron of the same shape (independent method); at r >= 6 R the 16x16 series
  // differs from it by < 1e-9 of the point-mass term, so half a day of S2 must agree to ~mm.
  SRPGNC_REQUIRE_SHARED();
  Scenario sh = loadScenario((test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml").string());
  sh.duration = 0.5 * kSecondsPerDay;
  Scenario poly = sh;
  poly.gravity = GravityModel::kPolyhedron;
  poly.gravityFile =
      (test::sharedDir() / "data/bennu/radar_nolan2013_EAR_A_I0037_5_BENNUSHAPE_V1_0/data/101955bennu.tab").string();
  const SimulationResult a = simulate(sh), b = simulate(poly);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  const double d = (a.samples.back().r_ACH - b.samples.back().r_ACH).norm();
  std::printf("S2 0.5 d: |r_SH - r_polyhedron| = %.3e m (polyhedron run %.2f s)\n", d, b.wallSeconds);
  EXPECT_LT(d, 1e-2);
}
