// Oracles, for every integration method: Kepler's two-body motion (after whole periods the
// state returns; energy is constant; with re-initialisations every 300 s the result still
// matches the closed-form propagation), a root function against the closed-form crossing, and
// the failure contract (a NaN right-hand side is a named NumericalError; too few steps is a
// named failure, mapped by the CLI to exit code 3). Tolerances are per method, each within 10x of
// what is measured (printed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/ephemeris/kepler.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/sim/integrator.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::sim;
using Method = IntegratorOptions::Method;

// A named namespace, not an anonymous one: the parametrised fixture below is the base of
// classes gtest defines outside it.
namespace integrator_test {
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
double distance(const State6& a, const State6& b) {
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

//! One method with the bounds its measured errors set (about 10x above them).
struct Case {
  Method method;
  double fixedStep;    //!< [s] (rk4 only)
  double returnBound;  //!< [m] |r - r0| after 3 periods
  double energyBound;  //!< [-] relative energy drift after 3 periods
  double reinitBound;  //!< [m] |r - r_Kepler| after 2000 restarts
};
const Case kCases[] = {
    // method                  step   return  energy  restarts       measured (return, energy, restarts)
    {Method::kCvodeAdams, 0.0, 4e-5, 7e-9, 0.12},       // 4.0e-6 m, 6.8e-10, 1.2e-2 m
    {Method::kCvodeBdf, 0.0, 2e-2, 7e-7, 0.4},          // 2.2e-3 m, 7.1e-8, 3.9e-2 m
    {Method::kErkDp54, 0.0, 2e-4, 7e-9, 5e-8},          // 2.0e-5 m, 6.6e-10, 5.1e-9 m
    {Method::kDp54, 0.0, 2e-4, 7e-9, 5e-8},             // measured below (RecordProperty)
    {Method::kErkVerner65, 0.0, 3e-4, 1.2e-8, 8e-10},   // 2.9e-5 m, 1.2e-9, 7.5e-11 m
    {Method::kErkFehlberg78, 0.0, 5e-5, 1.3e-9, 3e-9},  // 4.3e-6 m, 1.3e-10, 2.5e-10 m
    {Method::kRk4, 30.0, 7e-9, 1e-14, 5e-9},            // 6.3e-10 m, 8.7e-16, 4.7e-10 m
};

IntegratorOptions optionsFor(const Case& c) {
  IntegratorOptions o;
  o.method = c.method;
  o.fixedStep = c.fixedStep;
  return o;
}

class EveryMethod : public ::testing::TestWithParam<Case> {};
}  // namespace integrator_test
using namespace integrator_test;

TEST_P(EveryMethod, TwoBodyReturnsAfterWholePeriods) {
  const Case& c = GetParam();
  orbit::OrbitalElements el;
  const State6 y0 = initial(el);
  const double period = kTwoPi * std::sqrt(std::pow(el.a, 3) / kMu);
  const auto integ = makeIntegrator(optionsFor(c), twoBody, 0, {});
  integ->reset(0.0, y0);
  State6 y{};
  double t = 0.0;
  ASSERT_EQ(integ->advance(3.0 * period, 3.0 * period, t, y), Integrator::Outcome::kReached);
  EXPECT_NEAR(t, 3.0 * period, 1e-6);
  const auto energy = [](const State6& x) {
    return 0.5 * (x[3] * x[3] + x[4] * x[4] + x[5] * x[5]) - kMu / std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  };
  const double drift = std::abs(energy(y) - energy(y0)) / std::abs(energy(y0));
  std::printf("%s: 3 periods (%.1f d): |r - r0| = %.3e m, energy drift %.2e, rhs evals %ld\n",
              nameOf(kIntegratorMethodNames, c.method), 3 * period / 86400, distance(y, y0), drift,
              integ->stats().rhsEvals);
  EXPECT_LT(distance(y, y0), c.returnBound);
  EXPECT_LT(drift, c.energyBound);
}

TEST_P(EveryMethod, ReinitialisedEveryControlPeriodStillMatchesKepler) {
  const Case& c = GetParam();
  orbit::OrbitalElements el;
  const State6 y0 = initial(el);
  const auto integ = makeIntegrator(optionsFor(c), twoBody, 0, {});
  State6 y = y0;
  double t = 0.0;
  integ->reset(0.0, y);
  for (int k = 1; k <= 2000; ++k) {  // 2000 x 300 s ~ 7 days
    ASSERT_EQ(integ->advance(300.0 * k, 300.0 * k, t, y), Integrator::Outcome::kReached);
    integ->reset(t, y);
  }
  // Closed form: advance the mean anomaly.
  const double n = std::sqrt(kMu / std::pow(el.a, 3));
  const double e0 = ephemeris::eccentricAnomalyFromTrue(el.f, el.e);
  const double m = ephemeris::meanAnomalyFromEccentric(e0, el.e) + n * t;
  orbit::OrbitalElements elT = el;
  elT.f = ephemeris::trueAnomalyFromEccentric(ephemeris::eccentricAnomalyFromMean(m, el.e), el.e);
  Vec3 r, v;
  ASSERT_EQ(orbit::cartesianFromElements(elT, kMu, r, v), Status::kOk);
  const State6 kepler{r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
  std::printf("%s: 7 d with 2000 re-initialisations: |r - r_kepler| = %.3e m, %ld rhs evals\n",
              nameOf(kIntegratorMethodNames, c.method), distance(y, kepler), integ->stats().rhsEvals);
  EXPECT_LT(distance(y, kepler), c.reinitBound);
  EXPECT_EQ(integ->stats().reinits, 2000);
  EXPECT_GT(integ->stats().rhsEvals, 2000);  // counters survive the re-initialisations
}

TEST_P(EveryMethod, RootStopsAtTheCrossing) {
  const Case& c = GetParam();
  orbit::OrbitalElements el;
  const State6 y0 = initial(el);
  // Root: r = 1900 m (between periapsis 1600 m and apoapsis 2400 m).
  const auto integ = makeIntegrator(optionsFor(c), twoBody, 1, [](double, const State6& x, double* g) {
    g[0] = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 1900.0;
  });
  integ->reset(0.0, y0);
  State6 y{};
  double t = 0.0;
  ASSERT_EQ(integ->advance(1e6, 1e6, t, y), Integrator::Outcome::kRoot);
  EXPECT_NE(integ->rootsFound()[0], 0);
  EXPECT_NEAR(std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]), 1900.0, 1e-3);
  // Closed form of the crossing time: r = p/(1 + e cos f) = 1900 m on the way out from f0 = 0.3.
  const double p = el.a * (1.0 - el.e * el.e);
  const double f = std::acos((p / 1900.0 - 1.0) / el.e);
  const double nMean = std::sqrt(kMu / std::pow(el.a, 3));
  const auto meanAt = [&](double ff) {
    return ephemeris::meanAnomalyFromEccentric(ephemeris::eccentricAnomalyFromTrue(ff, el.e), el.e);
  };
  // [s] The root is located on the method's interpolant: Fehlberg 7(8) takes steps of hours
  // here, over which the interpolant misplaces the crossing by 0.053 s (measured; the state at it
  // is right to 1e-3 m above).
  EXPECT_NEAR(t, (meanAt(f) - meanAt(el.f)) / nMean, c.method == Method::kErkFehlberg78 ? 0.1 : 1e-2);
}

TEST_P(EveryMethod, FailingRightHandSideIsANamedError) {
  const Case& c = GetParam();
  orbit::OrbitalElements el;
  const State6 y0 = initial(el);
  const auto integ = makeIntegrator(optionsFor(c),
                                    [](double t, const State6& x, State6& dx) {
                                      twoBody(t, x, dx);
                                      if (t > 1000.0) dx[3] = NAN;  // injected failure
                                      return 0;
                                    },
                                    0, {});
  integ->reset(0.0, y0);
  State6 y{};
  double t = 0.0;
  try {
    (void)integ->advance(5000.0, 5000.0, t, y);
    FAIL() << "no error";
  } catch (const NumericalError& ex) {
    const bool cvode = c.method == Method::kCvodeAdams || c.method == Method::kCvodeBdf;
    const char* expected = c.method == Method::kDp54
                               ? "dp54: the right-hand side failed unrecoverably (a value not finite)"
                           : cvode ? "CVode failed: CV_"
                                   : "ERKStepEvolve failed: ARK_";
    EXPECT_NE(std::string(ex.what()).find(expected), std::string::npos) << ex.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           return std::string(nameOf(kIntegratorMethodNames, param.param.method));
                         });

TEST(Integrators, TooFewStepsIsExitCode3FromTheCli) {
  for (const std::string method : {"cvode_adams", "erk_dp54", "dp54"}) {
    const auto dir = test::sourceDir() / "scenarios/paper";
    std::ifstream in(dir / "s2_stationkeeping_qlaw.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::size_t at = text.find("  method: ");
    text.replace(at, text.find('\n', at) - at, "  method: " + method + "\n  max_steps: 2");
    text.replace(text.find("body: ../bodies/bennu.yaml"), 26, "body: " + (dir / "../bodies/bennu.yaml").string());
    text.replace(text.find("file: ../../data/bennu/bennu_radar_16x16.csv"), 44,
                 "file: " + (dir / "../../data/bennu/bennu_radar_16x16.csv").string());
    const auto path = std::filesystem::temp_directory_path() / ("srpgnc_fail_" + method + ".yaml");
    std::ofstream(path) << text;
    const auto outDir = std::filesystem::temp_directory_path() / ("srpgnc_fail_run_" + method);
    const std::string cmd =
        std::string(SRPGNC_CLI) + " run " + path.string() + " --out " + outDir.string() + " --quiet 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    std::string output;
    char buf[512];
    while (fgets(buf, sizeof buf, pipe) != nullptr) output += buf;
    const int status = pclose(pipe);
    EXPECT_EQ(WEXITSTATUS(status), 3) << output;
    EXPECT_NE(output.find(method == "dp54" ? "dp54: too much work" : "TOO_MUCH_WORK"), std::string::npos) << output;
    // Outputs are written for the data produced, with no NaN.
    std::ifstream csv(outDir / "trajectory.csv");
    std::string all((std::istreambuf_iterator<char>(csv)), {});
    EXPECT_FALSE(all.empty());
    EXPECT_EQ(all.find("nan"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(outDir / "summary.json"));
  }
}

// Order of every fixed-step path. Oracle: the closed form of three forced harmonic oscillators
// x_k'' + x_k = cos(W_k t), x_k(0) = 1, x_k'(0) = 0: x_k = (1 - 1/(1 - W_k^2)) cos t +
// cos(W_k t) / (1 - W_k^2), smooth and explicitly time-dependent. Halving the step of a method of
// order p divides the global error by 2^p; the bound asks for 3/4 of it (RK4: >= 12). ARKODE 6.4
// treats any table whose last node is c = 1 as first-same-as-last and reuses its last stage as
// the next step's first (RK4 then falls to order ~1.6): this test fails without the workaround in
// erk_integrator.cpp.
namespace {
constexpr double kForcing[3] = {0.3, 1.7, 2.9};
int forcedOscillators(double t, const State6& y, State6& dy) {
  for (int k = 0; k < 3; ++k) {
    dy[static_cast<std::size_t>(k)] = y[static_cast<std::size_t>(k + 3)];
    dy[static_cast<std::size_t>(k + 3)] = -y[static_cast<std::size_t>(k)] + std::cos(kForcing[k] * t);
  }
  return 0;
}
State6 forcedOscillatorsExact(double t) {
  State6 y{};
  for (int k = 0; k < 3; ++k) {
    const double w = kForcing[k], c = 1.0 / (1.0 - w * w);
    y[static_cast<std::size_t>(k)] = (1.0 - c) * std::cos(t) + c * std::cos(w * t);
    y[static_cast<std::size_t>(k + 3)] = -(1.0 - c) * std::sin(t) - c * w * std::sin(w * t);
  }
  return y;
}
double fixedStepError(Method method, double h, double tEnd) {
  IntegratorOptions o;
  o.method = method;
  o.fixedStep = h;
  const auto integ = makeIntegrator(o, forcedOscillators, 0, {});
  State6 y = forcedOscillatorsExact(0.0);
  integ->reset(0.0, y);
  double t = 0.0;
  EXPECT_EQ(integ->advance(tEnd, tEnd, t, y), Integrator::Outcome::kReached);
  const State6 exact = forcedOscillatorsExact(tEnd);
  double err = 0.0;
  for (std::size_t k = 0; k < 6; ++k) err = std::max(err, std::abs(y[k] - exact[k]));
  return err;
}
}  // namespace

TEST(Integrators, EveryFixedStepPathHasItsOrder) {
  struct OrderCase {
    Method method;
    int order;
    double h;  //!< [s] coarse step: errors far above rounding at h/2
  };
  const OrderCase cases[] = {{Method::kRk4, 4, 0.2},
                             {Method::kErkDp54, 5, 0.4},
                             {Method::kDp54, 5, 0.4},
                             {Method::kErkVerner65, 6, 0.5},
                             {Method::kErkFehlberg78, 8, 0.8}};
  for (const OrderCase& c : cases) {
    const double coarse = fixedStepError(c.method, c.h, 40.0), fine = fixedStepError(c.method, 0.5 * c.h, 40.0);
    const double ratio = coarse / fine, needed = 0.75 * std::pow(2.0, c.order);
    std::printf("%s: h %.2f error %.3e, h/2 %.3e, ratio %.1f (order %d: >= %.0f)\n",
                nameOf(kIntegratorMethodNames, c.method), c.h, coarse, fine, ratio, c.order, needed);
    EXPECT_GE(ratio, needed) << nameOf(kIntegratorMethodNames, c.method);
    EXPECT_GT(fine, 1e-13) << "rounding floor reached: the ratio says nothing";
  }
}

// dp54's root search over several functions and several crossings. Oracle: the closed form of the
// crossing times of r = 1900 m and r = 2000 m on an ellipse (periapsis 1600 m, apoapsis 2400 m):
// out through 1900, then 2000, back through 2000, then 1900; each return names only the function
// that crossed, and the integration goes on from the root.
TEST(Integrators, Dp54FindsEachCrossingInTurn) {
  orbit::OrbitalElements el;
  const State6 y0 = initial(el);
  IntegratorOptions o;
  o.method = Method::kDp54;
  const auto integ = makeIntegrator(o, twoBody, 2, [](double, const State6& x, double* g) {
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    g[0] = r - 1900.0;
    g[1] = r - 2000.0;
  });
  integ->reset(0.0, y0);
  const double p = el.a * (1.0 - el.e * el.e), nMean = std::sqrt(kMu / std::pow(el.a, 3));
  const auto timeAt = [&](double f) {  // [s] from the initial true anomaly, f in (f0, f0 + 2 pi)
    const auto mean = [&](double ff) {
      return ephemeris::meanAnomalyFromEccentric(ephemeris::eccentricAnomalyFromTrue(ff, el.e), el.e);
    };
    double dm = mean(f) - mean(el.f);
    if (dm < 0.0) dm += kTwoPi;
    return dm / nMean;
  };
  const double f1900 = std::acos((p / 1900.0 - 1.0) / el.e), f2000 = std::acos((p / 2000.0 - 1.0) / el.e);
  const struct {
    double t;
    std::size_t which;
  } expected[] = {{timeAt(f1900), 0}, {timeAt(f2000), 1}, {timeAt(kTwoPi - f2000), 1}, {timeAt(kTwoPi - f1900), 0}};
  double t = 0.0;
  State6 y{};
  for (const auto& e : expected) {
    ASSERT_EQ(integ->advance(1e7, 1e7, t, y), Integrator::Outcome::kRoot);
    EXPECT_NEAR(t, e.t, 1e-2);
    EXPECT_NE(integ->rootsFound()[e.which], 0);
    EXPECT_EQ(integ->rootsFound()[1 - e.which], 0);
  }
}
