// Oracles: (1) the best-case rates of Eq. 19 against a fine grid over true anomaly of the Gauss
// matrix rows (|B row| g0 with the optimal thrust direction); (2) Eq. 20 against central
// differences of Eq. 19; (3) the row x^T K^ against central differences of an independent
// evaluation of V (Eqs. 10-11) in which, as the paper's diagonal approximation states, each
// xdot~_j depends only on its own element (xdot~_a on a, xdot~_e on e; the others frozen);
// (4) chi_Q = -(x^T K^ B)^T reproduces dV/dt = x^T K^ B g for any g (Eq. 16).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "srpgnc/control/qlaw_gain.hpp"
#include "srpgnc/srp/optical_srp.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/orbit/gauss_equations.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::control;
using namespace srpgnc::orbit;

namespace {
constexpr double kMu = 4.0;
constexpr double kG0 = 7.65e-8;

Vec5 randomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec5 x;
  x << 1500.0 + 2000.0 * u(rng), 0.03 + 0.5 * u(rng), 0.3 + 2.5 * u(rng), kTwoPi * u(rng) - kPi, kTwoPi * u(rng) - kPi;
  return x;
}

Vec5 reference() {
  Vec5 r;
  r << 2000.0, 0.0707, 0.5 * kPi, -0.5 * kPi, 0.5 * kPi;
  return r;
}

//! Independent V of Eqs. 10-11, with xdot~ evaluated at the "frozen" point x0 except for the
//! own-element dependence of xdot~_a (on a) and xdot~_e (on e) that Eq. 20 keeps.
double independentV(const Vec5& x, const Vec5& x0, const Vec5& xr, const QlawParams& q) {
  Vec5 xa = x0, xe = x0;
  xa(kA) = x(kA);
  xe(kE) = x(kE);
  QlawRates r0, ra, re;
  EXPECT_EQ(QlawGain::rates(x0, kG0, kMu, q.b, r0), Status::kOk);
  EXPECT_EQ(QlawGain::rates(xa, kG0, kMu, q.b, ra), Status::kOk);
  EXPECT_EQ(QlawGain::rates(xe, kG0, kMu, q.b, re), Status::kOk);
  Vec5 rate = r0.xdotMax;
  rate(kA) = ra.xdotMax(kA);
  rate(kE) = re.xdotMax(kE);
  double sum = 0.0;
  for (int j = 0; j < 5; ++j) {
    const double d = (j == kOmega || j == kRaan) ? std::acos(std::cos(x(j) - xr(j))) : x(j) - xr(j);
    const double xh = d / rate(j);
    const double w = q.w[static_cast<std::size_t>(j)] *
                     (j == kA ? std::pow(1.0 + std::pow((x(kA) - xr(kA)) / (q.m * xr(kA)), q.n), 1.0 / q.r) : 1.0);
    sum += w * xh * xh;
  }
  const double p = std::exp(q.k * (1.0 - x(kA) * (1.0 - x(kE)) / q.rpMin));
  return 0.5 * (1.0 + q.wp * p) * sum;
}

double maxOverTrueAnomaly(const Vec5& x, int row, bool inPlane) {
  double best = 0.0;
  for (int k = 0; k < 200000; ++k) {
    OrbitalElements el{x(kA), x(kE), x(kI), x(kOmega), x(kRaan), kTwoPi * k / 200000.0, 0.0};
    Mat53 B;
    EXPECT_EQ(gaussMatrixSch(el, kMu, B), Status::kOk);
    const double v = inPlane ? std::hypot(B(row, 0), B(row, 1)) : std::abs(B(row, 2));
    best = std::max(best, v);
  }
  return kG0 * best;
}
}  // namespace

TEST(QlawGain, BestCaseRatesMatchGridMaximaOverTrueAnomaly) {
  std::mt19937 rng(test::testSeed());
  for (int k = 0; k < 6; ++k) {
    const Vec5 x = randomState(rng);
    QlawRates rt;
    ASSERT_EQ(QlawGain::rates(x, kG0, kMu, 0.0, rt), Status::kOk);
    // Grid step 3e-5 rad: the maxima are smooth, so the grid error is ~1e-9 relative.
    constexpr double kGridRel = 1e-7;
    EXPECT_TRUE(test::nearMixed(rt.xdotMax(kA), maxOverTrueAnomaly(x, kA, true), 0.0, kGridRel));
    EXPECT_TRUE(test::nearMixed(rt.xdotMax(kE), maxOverTrueAnomaly(x, kE, true), 0.0, kGridRel));
    EXPECT_TRUE(test::nearMixed(rt.xdotMax(kI), maxOverTrueAnomaly(x, kI, false), 0.0, kGridRel));
    EXPECT_TRUE(test::nearMixed(rt.xdotMax(kRaan), maxOverTrueAnomaly(x, kRaan, false), 0.0, kGridRel));
    // With b = 0 the omega rate is the in-plane maximum at f* (Petropoulos 2005).
    EXPECT_TRUE(test::nearMixed(rt.xdotMax(kOmega), maxOverTrueAnomaly(x, kOmega, true), 0.0, kGridRel));
    // The blend with b: (omega_i + b omega_o) / (1 + b), omega_o = raan rate |cos i|.
    QlawRates rb;
    ASSERT_EQ(QlawGain::rates(x, kG0, kMu, 0.01, rb), Status::kOk);
    EXPECT_NEAR(rb.xdotMax(kOmega), (rt.xdotMax(kOmega) + 0.01 * rt.xdotMax(kRaan) * std::abs(std::cos(x(kI)))) / 1.01,
                1e-15 * rb.xdotMax(kOmega));
  }
}

TEST(QlawGain, Eq20PartialsMatchFiniteDifferences) {
  std::mt19937 rng(test::testSeed());
  for (int k = 0; k < 50; ++k) {
    const Vec5 x = randomState(rng);
    QlawRates rt, p, m;
    ASSERT_EQ(QlawGain::rates(x, kG0, kMu, 0.01, rt), Status::kOk);
    for (int j : {static_cast<int>(kA), static_cast<int>(kE)}) {
      const double h = 1e-6 * x(j);
      Vec5 xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      ASSERT_EQ(QlawGain::rates(xp, kG0, kMu, 0.01, p), Status::kOk);
      ASSERT_EQ(QlawGain::rates(xm, kG0, kMu, 0.01, m), Status::kOk);
      const double fd = (p.xdotMax(j) - m.xdotMax(j)) / (2.0 * h);
      EXPECT_TRUE(test::nearMixed(rt.dXdotMaxDx(j), fd, 0.0, 1e-7)) << "element " << j;
    }
    EXPECT_EQ(rt.dXdotMaxDx(kI), 0.0);  // Eq. 20 drops them
  }
}

TEST(QlawGain, GradientMatchesFiniteDifferencesOfIndependentV) {
  std::mt19937 rng(test::testSeed());
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    QlawParams q;
    q.angleDerivative = AngleDistanceDerivative::kExact;
    q.wp = (k % 2 == 0) ? 0.0 : 1.0;  // exercise the penalty partials too
    q.k = 2.0;
    q.rpMin = 900.0;
    QlawGain gain;
    ASSERT_TRUE(gain.configure(q).ok());
    const Vec5 x = randomState(rng);
    GainInput in;
    in.x = x;
    in.xRef = reference();
    in.g0 = kG0;
    in.mu = kMu;
    OrbitalElements el{x(kA), x(kE), x(kI), x(kOmega), x(kRaan), 0.7, 0.0};
    ASSERT_EQ(gaussMatrixAch(el, kMu, in.B_ACH), Status::kOk);
    GainOutput out;
    ASSERT_EQ(gain.evaluate(in, out), Status::kOk);
    EXPECT_TRUE(test::nearMixed(out.V, independentV(x, x, in.xRef, q), 0.0, 1e-13));
    const Vec5 steps = (Vec5() << 1e-4, 1e-8, 1e-7, 1e-7, 1e-7).finished();
    for (int j = 0; j < 5; ++j) {
      Vec5 xp = x, xm = x;
      xp(j) += steps(j);
      xm(j) -= steps(j);
      const double fd = (independentV(xp, x, in.xRef, q) - independentV(xm, x, in.xRef, q)) / (2.0 * steps(j));
      const double scale = std::abs(out.gradV(j)) + 1e-6 * out.V / (std::abs(x(j)) + 1.0);
      const double rel = std::abs(out.gradV(j) - fd) / scale;
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 2e-5) << "state " << k << " element " << j << " analytic " << out.gradV(j) << " fd " << fd;
    }
    // Eq. 16 against finite differences: -chi . g is the rate of the independent V along the
    // Gauss flow xdot = B g, differenced over a step of the flow.
    const Vec3 g(1e-8, -3e-8, 2e-8);
    const Vec5 xdot = in.B_ACH * g;
    const double h =
        1.0 / (xdot.cwiseAbs().cwiseQuotient(steps).maxCoeff() + 1e-300);  // element steps <= the FD steps above
    const double vdotFd =
        (independentV(x + h * xdot, x, in.xRef, q) - independentV(x - h * xdot, x, in.xRef, q)) / (2.0 * h);
    const double scaleV = out.gradV.cwiseProduct(xdot).cwiseAbs().sum();  // no cancellation credit
    EXPECT_NEAR(-out.chi_ACH.dot(g), vdotFd, 2e-5 * scaleV) << "state " << k;
  }
  std::printf("worst relative |x^T K^ - FD gradient| = %.2e\n", worst);
}

TEST(QlawGain, PaperAngleDerivativeDiffersOnlyWhereSinDeltaIsNegative) {
  QlawParams exact, paper;
  exact.angleDerivative = AngleDistanceDerivative::kExact;
  paper.angleDerivative = AngleDistanceDerivative::kPaper;
  QlawGain ge, gp;
  ASSERT_TRUE(ge.configure(exact).ok());
  ASSERT_TRUE(gp.configure(paper).ok());
  GainInput in;
  in.xRef = reference();
  in.g0 = kG0;
  in.mu = kMu;
  in.x << 2700.0, 0.31, 1.48, -0.5 * kPi - 0.3, 0.5 * kPi + 0.2;  // omega below, raan above
  OrbitalElements el{in.x(kA), in.x(kE), in.x(kI), in.x(kOmega), in.x(kRaan), 0.0, 0.0};
  ASSERT_EQ(gaussMatrixAch(el, kMu, in.B_ACH), Status::kOk);
  GainOutput oe, op;
  ASSERT_EQ(ge.evaluate(in, oe), Status::kOk);
  ASSERT_EQ(gp.evaluate(in, op), Status::kOk);
  EXPECT_DOUBLE_EQ(oe.V, op.V);
  EXPECT_DOUBLE_EQ(oe.gradV(kRaan), op.gradV(kRaan));     // sin(delta) > 0: same
  EXPECT_DOUBLE_EQ(oe.gradV(kOmega), -op.gradV(kOmega));  // sin(delta) < 0: opposite sign
  EXPECT_LT(oe.gradV(kOmega), 0.0);                       // exact gradient pushes omega up
  EXPECT_DOUBLE_EQ(oe.gradV(kA), op.gradV(kA));
}

TEST(QlawGain, SingularAndBadInput) {
  QlawGain gain;
  EXPECT_STREQ(gain.configure(QlawParams{}).field, "angle_derivative");  // no silent default
  QlawParams params;
  params.angleDerivative = AngleDistanceDerivative::kPaper;
  ASSERT_TRUE(gain.configure(params).ok());
  GainInput in;
  in.xRef = reference();
  in.g0 = kG0;
  in.mu = kMu;
  GainOutput out;
  in.x << 2000.0, 0.0, 1.0, 0.0, 0.0;
  EXPECT_EQ(gain.evaluate(in, out), Status::kSingularElements);
  in.x << 2000.0, 1.2, 1.0, 0.0, 0.0;
  EXPECT_EQ(gain.evaluate(in, out), Status::kSingularElements);
  in.x << -5.0, 0.2, 1.0, 0.0, 0.0;
  EXPECT_EQ(gain.evaluate(in, out), Status::kSingularElements);
  in.x << NAN, 0.2, 1.0, 0.0, 0.0;
  EXPECT_EQ(gain.evaluate(in, out), Status::kNonFinite);
  EXPECT_TRUE(out.chi_ACH.allFinite() && std::isfinite(out.V));

  struct Bad {
    void (*mutate)(QlawParams&);
    const char* field;
  };
  const Bad bad[] = {{[](QlawParams& p) { p.w[2] = -1.0; }, "w"},     {[](QlawParams& p) { p.wp = -1.0; }, "wp"},
                     {[](QlawParams& p) { p.n = 3.0; }, "n"},         {[](QlawParams& p) { p.m = 0.0; }, "m"},
                     {[](QlawParams& p) { p.r = -2.0; }, "r"},        {[](QlawParams& p) { p.b = -0.1; }, "b"},
                     {[](QlawParams& p) { p.rpMin = 0.0; }, "rp_min"}};
  for (const Bad& b : bad) {
    QlawParams p;
    b.mutate(p);
    const ParamStatus st = gain.configure(p);
    EXPECT_EQ(st.status, Status::kInvalidParameter) << b.field;
    EXPECT_STREQ(st.field, b.field);
  }
}

TEST(QlawGain, OmegaMaxAnomalyMatchesAnIndependentCubicRootWithoutCancellation) {
  // Oracle: x = cos f* is the real root in [-1, 0] of e^2 x^3 + 3 e x^2 + (3 + e^2) x + 2 e = 0
  // (u = x + 1/e solves Cardano's u^3 + u = 2 A, A = (1 - e^2)/(2 e^3)), found here by bisection
  // in long double: no cube roots, no subtraction of large numbers. Before the fix the printed
  // form was 50 % wrong at e = 1e-3 (s - A cancels).
  for (const double e : {1e-4, 3e-4, 1e-3, 1e-2, 0.0707, 0.1, 0.3, 0.5, 0.7, 0.9}) {
    const long double el = e;
    const auto cubic = [el](long double x) {
      return ((el * el * x + 3.0L * el) * x + (3.0L + el * el)) * x + 2.0L * el;
    };
    long double lo = -1.0L, hi = 0.0L;  // cubic(-1) = -(1 - e)^3... < 0 and cubic(0) = 2 e > 0
    for (int it = 0; it < 200; ++it) {
      const long double mid = 0.5L * (lo + hi);
      (cubic(mid) < 0.0L ? lo : hi) = mid;
    }
    const double oracle = static_cast<double>(0.5L * (lo + hi));
    EXPECT_NEAR(QlawGain::cosTrueAnomalyOmegaMax(e), oracle, 1e-13 * std::abs(oracle))
        << "e = " << e;  // measured <= 4e-16 rel
  }
}

namespace {
//! A Q-law gain with the SRP-aware rates over the paper's spacecraft (Table 2) and 15 deg cone.
struct SrpAwareFixture {
  srp::OpticalSrp srp;
  control::QlawGain gain;
  SrpAwareFixture() {
    EXPECT_TRUE(srp.configure({1.0 / 74.0, 0.5, 2.0 / 3.0, 0.5, 0.5, kLambertianCoefficient}).ok());
    control::QlawParams q;
    q.angleDerivative = control::AngleDistanceDerivative::kExact;
    q.bestRates = control::BestCaseRates::kSrpAware;
    EXPECT_TRUE(gain.configure(q).ok());
    EXPECT_TRUE(gain.configureSrp(srp.coefficients(), 15.0 * kDegToRad).ok());
  }
  //! direction * B_j(x, f) . ghat(alpha, beta) per g0.
  double rate(int j, const Vec5& x, double direction, double f, double alpha, double beta) const {
    orbit::OrbitalElements el{x(0), x(1), x(2), x(3), x(4), f, x(0) * (1.0 - x(1) * x(1))};
    Mat53 B;
    EXPECT_EQ(orbit::gaussMatrixAch(el, 4.0, B), Status::kOk);
    return direction * B.row(j).dot(srp.unitAccelerationACH(alpha, beta));
  }
};
}  // namespace

TEST(QlawGain, SrpAwareRatesAreTheBruteForceMaximaOverAnomalyAndCone) {
  // Oracle: a 120 x 16 x 36 grid over (f, alpha, beta) of the rate SRP gives each element towards
  // its target. The method (24 anomalies, golden-section refinement around the best, the
  // attitude law inside) may miss a narrow peak between its anomalies (measured 0.26 % of the
  // rate's amplitude on aarch64's draws) and may exceed the grid by the grid's resolution; both
  // relative to the amplitude max |rate| over the grid (a best rate near zero has no scale).
  SrpAwareFixture fx;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worstAbove = 0.0, worstBelow = 0.0;
  for (int trial = 0; trial < 3; ++trial) {
    Vec5 x;  // the comma initialiser draws in order (a constructor's arguments would not)
    x << 1500.0 + 1500.0 * u(rng), 0.02 + 0.4 * u(rng), 0.3 + 2.5 * u(rng), -3.0 + 6.0 * u(rng), -3.0 + 6.0 * u(rng);
    for (int j = 0; j < 5; ++j) {
      for (const double direction : {1.0, -1.0}) {
        double grid = -1e300, amplitude = 0.0;
        for (int k = 0; k < 120; ++k) {
          for (int ia = 0; ia <= 15; ++ia) {
            for (int ib = 0; ib < 36; ++ib) {
              const double r = fx.rate(j, x, direction, -kPi + kTwoPi * k / 120.0, 15.0 * kDegToRad * ia / 15.0,
                                       -kPi + kTwoPi * ib / 36.0);
              grid = std::max(grid, r);
              amplitude = std::max(amplitude, std::abs(r));
            }
          }
        }
        const double method = fx.gain.srpRatePerG0(j, x, direction, 4.0);
        EXPECT_GE(method, grid - 0.01 * amplitude)
            << "trial " << trial << " element " << j << " direction " << direction;
        EXPECT_LE(method, grid + 0.04 * amplitude)
            << "trial " << trial << " element " << j << " direction " << direction;
        worstAbove = std::max(worstAbove, (method - grid) / amplitude);
        worstBelow = std::max(worstBelow, (grid - method) / amplitude);
      }
    }
  }
  std::printf("SRP-aware rates against the grid's best, per amplitude: at most %.2e above, %.2e below\n", worstAbove,
              worstBelow);
}

TEST(QlawGain, SrpAwarePartialsFollowDanskinsTheorem) {
  // Oracle: central differences of the whole maximum (re-maximised at x +- h); by Danskin's
  // theorem they equal the method's partial at the maximiser held fixed.
  SrpAwareFixture fx;
  const Vec5 x(2400.0, 0.25, 1.4, -1.2, 1.5);
  const Vec5 d(300.0, 0.1, 0.0, 0.0, 0.0);  // a and e above the target: rates for decreasing them
  const double g0 = 7.65e-8;
  control::QlawRates rt;
  ASSERT_EQ(fx.gain.srpRates(x, d, g0, 4.0, rt), Status::kOk);
  for (const int j : {0, 1}) {
    const double best = fx.gain.srpRatePerG0(j, x, -1.0, 4.0);
    ASSERT_GT(best, 0.0);
    EXPECT_NEAR(rt.xdotMax(j), g0 * best, 1e-12 * g0 * best);
    const double h = j == 0 ? 1e-2 : 1e-6;
    Vec5 xp = x, xm = x;
    xp(j) += h;
    xm(j) -= h;
    const double danskin =
        g0 * (fx.gain.srpRatePerG0(j, xp, -1.0, 4.0) - fx.gain.srpRatePerG0(j, xm, -1.0, 4.0)) / (2.0 * h);
    EXPECT_NEAR(rt.dXdotMaxDx(j), danskin, 1e-3 * std::abs(danskin) + 1e-20) << "element " << j;
  }
}
