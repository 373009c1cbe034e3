// The paper's scenarios end to end, each checking its claim. Oracles: the paper's statements
// (S0 escapes in ~8 d; S1 bound, not converged; S2 converges "almost perfectly"; S3 completes in
// ~10 d; S4 in ~5 d) and the independent point-mass implementation quoted in docs/design.md §7 (S0
// energy positive at ~8.1 d; +5.0 mm/s exact/shifted escapes at ~18 d; +4.9 bound; +5.1
// exact/shifted escapes; elements about the centre stay bound and converge; S3/S4 converged at
// ~10 d / ~5.5 d, which matches our "confirmed" time: window start plus two orbits).
// Convergence is always judged about the reference orbit's own origin (docs/design.md §7). On every
// row of every run: alpha <= alpha_max and all values finite (the loop's own contract).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "srpgnc/core/units.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/ground/shape_harmonics.hpp"
#include "srpgnc/io/mesh_file.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::io;
using namespace srpgnc::sim;

namespace {
struct ScenarioRun {
  Scenario sc;
  SimResult r;
  [[nodiscard]] const Convergence& c() const { return r.convergence; }
  [[nodiscard]] double confirmedDay() const { return secondsToDays(r.convergence.tConfirmed); }
  [[nodiscard]] double endDay() const { return secondsToDays(r.tEnd); }
};

ScenarioRun run(const std::string& file, const std::function<void(Scenario&)>& change = {}) {
  ScenarioRun out{loadScenario((test::sourceDir() / "scenarios/paper" / file).string()), {}};
  if (change) change(out.sc);
  out.r = simulate(out.sc.config);
  EXPECT_FALSE(out.r.failed()) << out.r.failureMessage();
  const double alphaMax = out.sc.config.controller.alphaMax;
  for (const Sample& s : out.r.samples) {
    EXPECT_TRUE(allFinite(s)) << "t = " << s.t;
    EXPECT_LE(s.alpha, alphaMax * (1.0 + 1e-12)) << "t = " << s.t;  // the cone constraint on every row
  }
  const Convergence& c = out.r.convergence;
  std::printf("%s: end %.3f d, events %zu%s, converged %s", file.c_str(), out.endDay(), out.r.events.size(),
              out.r.events.empty() ? "" : (std::string(" (") + toString(out.r.events[0].kind) + ")").c_str(),
              c.converged ? "yes" : "no");
  if (c.converged)
    std::printf(" (window start %.2f d, confirmed %.2f d)", secondsToDays(c.tConverged), out.confirmedDay());
  if (c.strictConverged) std::printf(", strict %.2f d", secondsToDays(c.tStrictConverged));
  if (c.finalMeanAvailable) {
    const Vec5& d = c.finalMeanErrors;
    std::printf(", final mean errors da %.2f m de %.5f di %.5f dw %.5f dR %.5f", d(0), d(1), d(2), d(3), d(4));
  }
  std::printf(", wall %.3f s\n", out.r.wallSeconds);
  return out;
}

bool hasEvent(const ScenarioRun& r, EventKind kind) {
  for (const Event& e : r.r.events) {
    if (e.kind == kind) return true;
  }
  return false;
}
bool escaped(const ScenarioRun& r) {
  return hasEvent(r, EventKind::kEscapeEnergy) || hasEvent(r, EventKind::kEscapeRadius);
}

//! The five final one-orbit-mean errors (about the reference origin) within bounds: (a, e) in
//! multiples of the loose criterion, the angles in radians.
void expectFinalErrorsWithin(const ScenarioRun& r, double aeMultiple, double angleBound) {
  ASSERT_TRUE(r.c().finalMeanAvailable);
  const Vec5& d = r.c().finalMeanErrors;
  EXPECT_LT(std::abs(d(0)), aeMultiple * kConvergedDa);
  EXPECT_LT(std::abs(d(1)), aeMultiple * kConvergedDe);
  EXPECT_LT(std::abs(d(2)), angleBound);
  EXPECT_LT(std::abs(d(3)), angleBound);
  EXPECT_LT(std::abs(d(4)), angleBound);
}
}  // namespace

TEST(PaperScenarios, S0UncontrolledEscapesInAboutEightDays) {
  const ScenarioRun r = run("s0_uncontrolled.yaml");
  ASSERT_TRUE(hasEvent(r, EventKind::kEscapeEnergy));
  EXPECT_NEAR(secondsToDays(r.r.events[0].t), 8.1, 0.4);  // independent: 8.1 d (point mass); 16x16: 8.04 d
}

TEST(PaperScenarios, S1ConstantGainStaysBoundButDoesNotConverge) {
  const ScenarioRun r = run("s1_stationkeeping_constant_gain.yaml");
  EXPECT_TRUE(r.r.events.empty());
  EXPECT_NEAR(r.endDay(), 35.0, 1e-9);
  EXPECT_FALSE(r.c().converged);
}

TEST(PaperScenarios, S2QlawConvergesWithTheSixteenBySixteenField) {
  // The paper: "converges to the reference almost perfectly" in 35 days (Figs. 7-8).
  const ScenarioRun r = run("s2_stationkeeping_qlaw.yaml");
  EXPECT_TRUE(r.r.events.empty());
  EXPECT_NEAR(r.endDay(), 35.0, 1e-9);
  ASSERT_TRUE(r.c().converged);
  EXPECT_TRUE(r.c().strictConverged);
  EXPECT_LT(r.confirmedDay(), 35.0);  // known to hold within the run
  // Still inside the criterion at the end (the paper's Fig. 8: a few hundredths of a radian);
  // measured: window start 21.3 d, strict 22.9 d, da 10.4 m, de 0.0003, di 0.009, domega 0.012 rad.
  expectFinalErrorsWithin(r, 1.0, 0.1);
}

TEST(PaperScenarios, S2LiteralDerivativeAboutTheCentreConvergesToo) {
  // docs/design.md §7: elements about the centre converge with either derivative.
  const ScenarioRun r = run("s2_paper_centre.yaml");
  EXPECT_TRUE(r.r.events.empty());
  ASSERT_TRUE(r.c().converged);
  EXPECT_TRUE(r.c().strictConverged);
  expectFinalErrorsWithin(r, 1.0, 0.1);
}

TEST(PaperScenarios, ConvergenceVerdictDoesNotDependOnTheControllerOrigin) {
  // docs/design.md §7: the verdict is judged about the reference origin. Oracle: a and e of
  // r - x_offset x_ACH from the closed forms (vis-viva a = 1 / (2/r - v^2/mu), the eccentricity
  // vector e = ((v^2 - mu/r) r - (r.v) v) / mu), written here apart from the library's
  // conversion. With the controller's elements about the shifted origin they are also the
  // controller's own; about the centre they differ (S2 starts with a = 2707.2 m about the
  // centre and 2675.6 m about the shifted origin).
  const ScenarioRun shifted = run("s2_paper_shifted.yaml");
  const ScenarioRun centre = run("s2_stationkeeping_qlaw.yaml");
  for (const ScenarioRun* r : {&shifted, &centre}) {
    const double xOffset = r->sc.config.controller.xOffset, mu = r->sc.body.mu;
    for (const Sample& s : r->r.samples) {
      const Vec3 rr = s.r_SA_ACH - Vec3(xOffset, 0.0, 0.0), v = s.v_SA_ACH;
      const double a = 1.0 / (2.0 / rr.norm() - v.squaredNorm() / mu);
      const double e = (((v.squaredNorm() - mu / rr.norm()) * rr - rr.dot(v) * v) / mu).norm();
      ASSERT_NEAR(s.elementsRef.a, a, 1e-9 * a);  // [-] a few ulp of the two formulas' rounding
      ASSERT_NEAR(s.elementsRef.e, e, 1e-9);
    }
  }
  for (const Sample& s : shifted.r.samples) ASSERT_EQ(s.elements.a, s.elementsRef.a);
  EXPECT_GT(centre.r.samples.front().elements.a - centre.r.samples.front().elementsRef.a, 30.0);
}

TEST(PaperScenarios, S2PointMassConvergesAsTheIndependentImplementation) {
  // Oracle: the independent implementation stays bound and converges with elements about the
  // centre (docs/design.md §7); the strict criterion and the five final errors say how well.
  const ScenarioRun r = run("s2_point_mass.yaml");
  EXPECT_TRUE(r.r.events.empty());
  ASSERT_TRUE(r.c().converged);
  // It converges (window start 15.8 d) but does not hold: at 35 d the last orbit's mean is
  // da 58 m, de 0.021, domega 0.157 rad. Asserted so that a change in either direction is seen.
  expectFinalErrorsWithin(r, 3.0, 0.3);
  EXPECT_GT(std::abs(r.c().finalMeanErrors(1)), kConvergedDe);
}

TEST(PaperScenarios, S2RobustNeighbours) {
  const ScenarioRun bound = run("s2_dv4p9_bound.yaml");
  EXPECT_TRUE(bound.r.events.empty());
  EXPECT_NEAR(bound.endDay(), 35.0, 1e-9);
  const ScenarioRun escape = run("s2_dv5p1_exact_shifted_escape.yaml");
  EXPECT_TRUE(escaped(escape));
  const ScenarioRun boundary = run("s2_exact_shifted.yaml");
  ASSERT_TRUE(escaped(boundary));
  EXPECT_NEAR(secondsToDays(boundary.r.events[0].t), 18.0, 2.5);  // independent: ~18 d (point mass)
}

TEST(PaperScenarios, StarkRescueKeepsTheEscapingNeighboursConfined) {
  // Oracle: the Stark model (orbit::starkConfinement, tested against its integrated flow). The
  // two S2 variants that escape under the paper's law start unconfined; with the rescue on, the
  // margin is raised while it is negative and the orbit stays bound for the 35 days, ending
  // confined.
  for (const char* file : {"s2_dv5p1_exact_shifted_escape.yaml", "s2_exact_shifted.yaml"}) {
    const ScenarioRun rescued = run(file, [](Scenario& sc) { sc.config.controller.starkRescue = true; });
    EXPECT_LT(rescued.r.starkMarginInitial, 0.0) << file;
    EXPECT_TRUE(rescued.r.events.empty()) << file;
    EXPECT_NEAR(rescued.endDay(), 35.0, 1e-9) << file;
    ASSERT_FALSE(rescued.r.samples.empty());
    EXPECT_TRUE(rescued.r.samples.back().starkConfined) << file;
    EXPECT_GT(rescued.r.control.starkRescueUpdates, 0) << file;
  }
}

TEST(PaperScenarios, S3TransferOsirisRexCompletesInAboutTenDays) {
  const ScenarioRun r = run("s3_transfer_osirisrex.yaml");
  EXPECT_TRUE(r.r.events.empty());
  ASSERT_TRUE(r.c().converged);
  EXPECT_NEAR(r.confirmedDay(), 10.0, 1.5);
  EXPECT_TRUE(r.c().strictConverged);  // measured: strict window start 8.9 d
  // Completed, then held loosely by the literal-derivative law: at 35 d da 6.3 m, de 0.017,
  // angles <= 0.06 rad (the exact derivative holds it: TransfersHoldTheTargetAfterwards...).
  expectFinalErrorsWithin(r, 2.0, 0.1);
}

TEST(PaperScenarios, S4TransferHayabusaCompletesInAboutFiveDays) {
  const ScenarioRun r = run("s4_transfer_hayabusa.yaml");
  EXPECT_TRUE(r.r.events.empty());
  ASSERT_TRUE(r.c().converged);
  EXPECT_NEAR(r.confirmedDay(), 5.5, 1.0);
  EXPECT_TRUE(r.c().strictConverged);  // measured: strict window start 4.0 d
  // At 20 d: da 1.6 m, de 0.0065, domega -0.163 rad (omega is the slowest element here).
  expectFinalErrorsWithin(r, 1.0, 0.3);
  const ScenarioRun s3 = run("s3_transfer_osirisrex.yaml");
  EXPECT_LT(r.c().tConverged, s3.c().tConverged);  // the larger sigma transfers faster
}

TEST(PaperScenarios, TransfersHoldTheTargetAfterwardsWithTheExactDerivative) {
  // Holding a target: the same law keeps a completed transfer on its target, no new scenario.
  // Oracle: every one-orbit mean of the samples' elements about the reference origin after the
  // confirmed convergence, recomputed here, is inside the criterion (50 m, 0.01) to the end of
  // the 35 days. With the literal derivative (the paper scenario) S3's e wanders to 0.09.
  for (const char* file : {"s3_transfer_osirisrex.yaml", "s4_transfer_hayabusa.yaml"}) {
    const ScenarioRun paper = run(file);
    const ScenarioRun exact = run(file, [](Scenario& sc) {
      sc.config.controller.qlaw.angleDerivative = control::AngleDistanceDerivative::kExact;
      sc.config.duration = daysToSeconds(35.0);
    });
    ASSERT_TRUE(exact.c().converged) << file;
    EXPECT_NEAR(exact.c().tConverged, paper.c().tConverged, daysToSeconds(0.1)) << file;
    const auto& ref = exact.sc.config.controller.reference;
    const double period = exact.c().period;
    const std::vector<Sample>& samples = exact.r.samples;
    double worstA = 0.0, worstE = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (samples[i].t < exact.c().tConfirmed) continue;
      double sa = 0.0, se = 0.0;
      std::size_t n = 0, j = i;
      for (; j < samples.size() && samples[j].t < samples[i].t + period; ++j, ++n) {
        sa += samples[j].elementsRef.a - ref.a;
        se += samples[j].elementsRef.e - ref.e;
      }
      if (j == samples.size()) break;  // the last full orbit has been seen
      worstA = std::max(worstA, std::abs(sa / static_cast<double>(n)));
      worstE = std::max(worstE, std::abs(se / static_cast<double>(n)));
    }
    std::printf("%s, exact derivative: after confirmation, worst one-orbit mean |da| %.1f m, |de| %.4f\n", file, worstA,
                worstE);
    EXPECT_LT(worstA, kConvergedDa) << file;
    EXPECT_LT(worstE, kConvergedDe) << file;
  }
}

TEST(PaperScenarios, S2WithCvodeConvergesToo) {
  // The design card's integrator stays first class: the same closed loop with CVODE Adams.
  const ScenarioRun r = run("s2_cvode_adams.yaml");
  EXPECT_TRUE(r.r.events.empty());
  ASSERT_TRUE(r.c().converged);
  expectFinalErrorsWithin(r, 1.0, 0.1);
}

TEST(PaperScenarios, OpenLoopReplayMatchesAConvergedReference) {
  // Oracle: a converged reference. S2's own command sequence (5 days) replayed open loop, so
  // that every integrator solves the same ODE; the reference is Fehlberg 7(8) at fixed 15 s
  // steps, itself within 1e-7 m of 7.5 s steps over 35 days (bin/work_precision).
  class Recorder final : public SimObserver {
   public:
    std::vector<std::array<double, 2>> commands;
    void onControlUpdate(double, const control::ControllerOutput& out) override {
      commands.push_back({out.alpha, out.beta});
    }
  };
  const auto five = [](Scenario& sc) { sc.config.duration = daysToSeconds(5.0); };
  const ScenarioRun closed = run("s2_stationkeeping_qlaw.yaml", five);
  Recorder rec;
  (void)simulate(closed.sc.config, rec);
  SimConfig open = closed.sc.config;
  open.commandSchedule = std::make_shared<const std::vector<std::array<double, 2>>>(rec.commands);
  const auto finalPosition = [&open](IntegratorOptions::Method m, double fixedStep) {
    SimConfig c = open;
    c.integrator.method = m;
    c.integrator.fixedStep = fixedStep;
    const SimResult r = simulate(c);
    EXPECT_FALSE(r.failed());
    return r.samples.back().r_SA_ACH;
  };
  const Vec3 ref = finalPosition(IntegratorOptions::Method::kErkFehlberg78, 15.0);
  const double dp54 = (finalPosition(IntegratorOptions::Method::kErkDp54, 0.0) - ref).norm();
  const double ownDp54 = (finalPosition(IntegratorOptions::Method::kDp54, 0.0) - ref).norm();
  const double adams = (finalPosition(IntegratorOptions::Method::kCvodeAdams, 0.0) - ref).norm();
  std::printf("S2 5 d open-loop replay against fehlberg78 at 15 s: dp54 %.2e m, erk_dp54 %.2e m, cvode_adams %.2e m\n",
              ownDp54, dp54, adams);
  EXPECT_LT(dp54, 1.3e-8);     // measured 1.3e-9 m (35 d: 9e-8 m)
  EXPECT_LT(ownDp54, 1.3e-8);  // the same pair without SUNDIALS
  EXPECT_LT(adams, 5e-2);      // measured 5.3e-3 m: CVODE's restart error (35 d: 1.7 m)
  EXPECT_LT(dp54, 1e-3 * adams);
}

TEST(PaperScenarios, PointMassTrajectoryInAchDoesNotDependOnTheSpinRate) {
  // Oracle: a run-level property. With point-mass gravity the body's spin enters nothing, so S2
  // flown with Bennu's spin and with a spin 7 times faster gives the same ACH trajectory to the
  // integration tolerance (identical here: the spin matrix is not even evaluated).
  const ScenarioRun a = run("s2_point_mass.yaml", [](Scenario& sc) { sc.config.duration = daysToSeconds(2.0); });
  const ScenarioRun b = run("s2_point_mass.yaml", [](Scenario& sc) {
    sc.config.duration = daysToSeconds(2.0);
    sc.config.body.rotation.spinRate *= 7.0;
  });
  ASSERT_EQ(a.r.samples.size(), b.r.samples.size());
  for (std::size_t k = 0; k < a.r.samples.size(); ++k) {
    EXPECT_LT((a.r.samples[k].r_SA_ACH - b.r.samples[k].r_SA_ACH).norm(), 1e-6);
  }
}

TEST(PaperScenarios, SpinRateChangesTheTrajectoryWithTheField) {
  // The counterpart of the property above: the same change with the 16x16 field must move the
  // trajectory (the field rotates with the body), or the test above proves nothing.
  const ScenarioRun a =
      run("s2_stationkeeping_qlaw.yaml", [](Scenario& sc) { sc.config.duration = daysToSeconds(2.0); });
  const ScenarioRun b = run("s2_stationkeeping_qlaw.yaml", [](Scenario& sc) {
    sc.config.duration = daysToSeconds(2.0);
    sc.config.body.rotation.spinRate *= 7.0;
  });
  EXPECT_GT((a.r.samples.back().r_SA_ACH - b.r.samples.back().r_SA_ACH).norm(), 1e-2);  // measured 0.033 m
}

TEST(PaperScenarios, PolyhedronGravityAgreesWithTheSeriesOutsideTheBrillouinSphere) {
  // Oracle: the polyhedron of the same shape (independent method); at r >= 6 R the 16x16 series
  // differs from it by < 1e-9 of the point-mass term, so half a day of S2 must agree to ~mm.
  SRPGNC_REQUIRE_SHARED();
  const auto half = [](Scenario& sc) { sc.config.duration = daysToSeconds(0.5); };
  const ScenarioRun a = run("s2_stationkeeping_qlaw.yaml", half);
  Mesh mesh = loadMesh(
      (test::sharedDir() / "data/bennu/radar_nolan2013_EAR_A_I0037_5_BENNUSHAPE_V1_0/data/101955bennu.tab").string());
  const Vec3 centroid = ground::massProperties(mesh.vertices, mesh.faces).centroid;
  for (Vec3& v : mesh.vertices) v -= centroid;  // the dynamics are about the centre of mass
  auto model = std::make_shared<ground::PolyhedronModel>();
  ASSERT_EQ(model->build(mesh.vertices, mesh.faces, a.sc.body.mu).status, Status::kOk);
  SimConfig poly = a.sc.config;
  poly.truth.gravity = GravityModel::kPolyhedron;
  poly.truth.polyhedron = model;
  const SimResult b = simulate(poly);
  ASSERT_EQ(a.r.samples.size(), b.samples.size());
  const double d = (a.r.samples.back().r_SA_ACH - b.samples.back().r_SA_ACH).norm();
  std::printf("S2 0.5 d: |r_SH - r_polyhedron| = %.3e m (polyhedron run %.2f s)\n", d, b.wallSeconds);
  EXPECT_LT(d, 2e-9);  // measured 2e-10 m: the two fields agree to rounding here, 10x margin
}
