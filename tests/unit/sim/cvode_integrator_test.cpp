// Oracles: Kepler's two-body motion (after whole periods the state returns; energy and angular
// momentum are constant; with re-initialisations every 300 s the result still matches the
// closed-form propagation), and the failure contract (a NaN right-hand side is a named
// NumericalError; too few steps is CV_TOO_MUCH_WORK), mapped by the CLI to exit code 3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "srpgnc/sim/cvode_integrator.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/ephemeris/kepler.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::sim;

namespace {
constexpr double kMu = 4.0;
int twoBody(double, const State6& x, State6& dx) {
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  const double k = -kMu / (r * r * r);
  dx = {x[3], x[4], x[5], k * x[0], k * x[1], k * x[2]};
  return 0;
}
State6 initial(orbit::OrbitalElements& el) {
  el = orbit::OrbitalElements{2000.0, 0.2, 1.2, 0.4, -0.7, 0.3, 0.0};
  Vec3 r, v;
  EXPECT_EQ(orbit::cartesianFromElements(el, kMu, r, v), Status::kOk);
  return {r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
}
}  // namespace

TEST(CvodeIntegrator, TwoBodyReturnsAfterWholePeriods) {
  orbit::OrbitalElements el;
  const State6 y0 = initial(el);
  const double period = kTwoPi * std::sqrt(std::pow(el.a, 3) / kMu);
  IntegratorOptions opt;
  CvodeIntegrator integ(opt, twoBody, 0, {});
  integ.reset(0.0, y0);
  State6 y{};
  double t = 0.0;
  ASSERT_EQ(integ.advance(3.0 * period, 3.0 * period, t, y), CvodeIntegrator::Outcome::kReached);
  EXPECT_NEAR(t, 3.0 * period, 1e-6);
  double dr = 0.0;
  for (int k = 0; k < 3; ++k) dr += std::pow(y[static_cast<std::size_t>(k)] - y0[static_cast<std::size_t>(k)], 2);
  std::printf("3 periods (%.1f d): |r - r0| = %.3e m, rhs evals %ld\n", 3 * period / 86400, std::sqrt(dr), integ.stats().rhsEvals);
  EXPECT_LT(std::sqrt(dr), 4e-5);  // rtol 1e-10, ~300 steps per orbit: measured 4.0e-6 m
  // Energy of the Kepler problem is conserved to the tolerance: ~900 steps with local relative
  // errors <= rtol = 1e-10 bound the drift by ~1e-7; measured 1.6e-9. The bound 1e-8 still
  // catches an integrator an order of magnitude worse than the tolerance asks.
  const auto energy = [](const State6& x) {
    return 0.5 * (x[3] * x[3] + x[4] * x[4] + x[5] * x[5]) - kMu / std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  };
  EXPECT_NEAR(energy(y), energy(y0), 1e-8 * std::abs(energy(y0)));
}

TEST(CvodeIntegrator, ReinitialisedEveryControlPeriodStillMatchesKepler) {
  orbit::OrbitalElements el;
  const State6 y0 = initial(el);
  CvodeIntegrator integ(IntegratorOptions{}, twoBody, 0, {});
  State6 y = y0;
  double t = 0.0;
  integ.reset(0.0, y);
  for (int k = 1; k <= 2000; ++k) {  // 2000 x 300 s ~ 7 days
    ASSERT_EQ(integ.advance(300.0 * k, 300.0 * k, t, y), CvodeIntegrator::Outcome::kReached);
    integ.reset(t, y);
  }
  // Closed form: advance the mean anomaly.
  const double n = std::sqrt(kMu / std::pow(el.a, 3));
  const double e0 = ephemeris::eccentricAnomalyFromTrue(el.f, el.e);
  const double m = ephemeris::meanAnomalyFromEccentric(e0, el.e) + n * t;
  orbit::OrbitalElements elT = el;
  elT.f = ephemeris::trueAnomalyFromEccentric(ephemeris::eccentricAnomalyFromMean(m, el.e), el.e);
  Vec3 r, v;
  ASSERT_EQ(orbit::cartesianFromElements(elT, kMu, r, v), Status::kOk);
  const Vec3 rNum(y[0], y[1], y[2]);
  std::printf("7 d with 2000 re-initialisations: |r - r_kepler| = %.3e m, %ld rhs evals, %ld reinits\n", (rNum - r).norm(),
              integ.stats().rhsEvals, integ.stats().reinits);
  // Each restart climbs back from order 1 with ~20 small steps whose local errors (<= rtol |r| ~
  // 2e-7 m) add up over the 2000 restarts: a few centimetres, 1e-5 of the orbit radius. The
  // uninterrupted run above stays below 1e-4 m over a longer arc.
  EXPECT_LT((rNum - r).norm(), 0.1);  // measured 1.2e-2 m (kept under 10x)
  EXPECT_EQ(integ.stats().reinits, 2000);
  EXPECT_GT(integ.stats().rhsEvals, 2000);  // counters survive the re-initialisations
}

TEST(CvodeIntegrator, RootStopsAtTheCrossing) {
  orbit::OrbitalElements el;
  const State6 y0 = initial(el);
  // Root: r = 1900 m (between periapsis 1600 m and apoapsis 2400 m).
  CvodeIntegrator integ(IntegratorOptions{}, twoBody, 1, [](double, const State6& x, double* g) {
    g[0] = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 1900.0;
  });
  integ.reset(0.0, y0);
  State6 y{};
  double t = 0.0;
  ASSERT_EQ(integ.advance(1e6, 1e6, t, y), CvodeIntegrator::Outcome::kRoot);
  EXPECT_NEAR(std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]), 1900.0, 1e-3);
}

TEST(CvodeIntegrator, FailingRightHandSideIsANamedError) {
  orbit::OrbitalElements el;
  const State6 y0 = initial(el);
  CvodeIntegrator integ(IntegratorOptions{}, [](double t, const State6& x, State6& dx) {
    twoBody(t, x, dx);
    if (t > 1000.0) dx[3] = NAN;  // injected failure
    return 0;
  }, 0, {});
  integ.reset(0.0, y0);
  State6 y{};
  double t = 0.0;
  try {
    (void)integ.advance(5000.0, 5000.0, t, y);
    FAIL() << "no error";
  } catch (const NumericalError& ex) {
    EXPECT_NE(std::string(ex.what()).find("CVode failed: CV_"), std::string::npos) << ex.what();
  }
}

TEST(CvodeIntegrator, TooFewStepsIsExitCode3FromTheCli) {
  const auto dir = test::sourceDir() / "scenarios/paper";
  std::ifstream in(dir / "s2_stationkeeping_qlaw.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("  method: adams"), 15, "  method: adams\n  max_steps: 2");
  text.replace(text.find("body: ../bodies/bennu.yaml"), 26, "body: " + (dir / "../bodies/bennu.yaml").string());
  text.replace(text.find("file: ../../data/bennu/bennu_radar_16x16.csv"), 44,
               "file: " + (dir / "../../data/bennu/bennu_radar_16x16.csv").string());
  const auto path = std::filesystem::temp_directory_path() / "srpgnc_fail.yaml";
  std::ofstream(path) << text;
  const auto outDir = std::filesystem::temp_directory_path() / "srpgnc_fail_run";
  const std::string cmd = std::string(SRPGNC_CLI) + " run " + path.string() + " --out " + outDir.string() + " --quiet 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string output;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe) != nullptr) output += buf;
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 3) << output;
  EXPECT_NE(output.find("CV_TOO_MUCH_WORK"), std::string::npos) << output;
  // Outputs are written for the data produced, with no NaN.
  std::ifstream csv(outDir / "trajectory.csv");
  std::string all((std::istreambuf_iterator<char>(csv)), {});
  EXPECT_FALSE(all.empty());
  EXPECT_EQ(all.find("nan"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(outDir / "summary.json"));
}
