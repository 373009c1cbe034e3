// Oracles: a brute-force grid over (alpha, beta) (the law must be at least as good as every
// grid point and within the grid's resolution error of the best one); limiting cases (chi = 0,
// chi along x); the closed-form reasoning of docs/design.md §3 (for strongly negative chi_x with
// alpha_max = 90 deg the best attitude is alpha = pi/2, where Eq. 9's stationary point would
// increase V).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "srpgnc/control/attitude_law.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::control;

namespace {
srp::OpticalSrp table2Srp() {
  srp::OpticalSrp srp;
  EXPECT_TRUE(srp.configure({1.0 / 74.0, 0.5, 2.0 / 3.0, 0.8, 0.8, kLambertianCoefficient}).ok());
  return srp;
}
srp::OpticalCoefficients table2() { return table2Srp().coefficients(); }

struct Grid {
  std::vector<Vec3> ghat;
  double dAlpha, dBeta;
};

Grid makeGrid(const SrpAttitudeLaw& law, int nAlpha, int nBeta) {
  Grid g;
  g.dAlpha = law.alphaMax() / nAlpha;
  g.dBeta = kTwoPi / nBeta;
  // ghat from the force model itself (Eq. 3 in srp::OpticalSrp), not from the law.
  const srp::OpticalSrp srp = table2Srp();
  for (int ia = 0; ia <= nAlpha; ++ia) {
    for (int ib = 0; ib < nBeta; ++ib) g.ghat.push_back(srp.unitAccelerationACH(ia * g.dAlpha, ib * g.dBeta));
  }
  return g;
}

void bruteForceCheck(double alphaMaxDeg) {
  SrpAttitudeLaw law;
  ASSERT_TRUE(law.configure(table2(), alphaMaxDeg * kDegToRad).ok());
  const Grid grid = makeGrid(law, 150, 360);
  // Resolution error of the grid at the optimum: J is smooth, so the nearest grid point is
  // within (dAlpha/2, dBeta/2) and |J| differs by at most ~ |chi| (dAlpha^2 + dBeta^2) (the
  // second derivatives of chi . ghat are bounded by 2 |chi| for C1 + C2 + C3 < 2).
  const double resolution = grid.dAlpha * grid.dAlpha + grid.dBeta * grid.dBeta;
  std::mt19937 rng(test::testSeed());
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> logMag(-6.0, 6.0);
  double worstBetter = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const Vec3 direction = test::drawVec3(rng, n01).normalized();
    const Vec3 chi = direction * std::pow(10.0, logMag(rng));
    AttitudeCommand cmd;
    const Status st = law.solve(chi, cmd);
    ASSERT_TRUE(st == Status::kOk || st == Status::kNoControlAuthority);
    ASSERT_GE(cmd.alpha, 0.0);
    ASSERT_LE(cmd.alpha, law.alphaMax());
    ASSERT_NEAR(cmd.jPerG0, law.costPerG0(chi, cmd.alpha, cmd.beta), 1e-12 * chi.norm());
    // The command's cosines and sines (carried through the Newton steps) against std::cos/sin.
    ASSERT_NEAR(cmd.cosAlpha, std::cos(cmd.alpha), 1e-14);
    ASSERT_NEAR(cmd.sinAlpha, std::sin(cmd.alpha), 1e-14);
    ASSERT_NEAR(cmd.cosBeta, std::cos(cmd.beta), 1e-15);
    ASSERT_NEAR(cmd.sinBeta, std::sin(cmd.beta), 1e-15);
    double gridMin = INFINITY;
    for (const Vec3& g : grid.ghat) gridMin = std::min(gridMin, -chi.dot(g));
    // Never worse than any grid point (up to rounding) ...
    ASSERT_LE(cmd.jPerG0, gridMin + 1e-12 * chi.norm()) << "chi = " << chi.transpose();
    // ... and not better than the grid can resolve (so the grid really is an oracle).
    ASSERT_GE(cmd.jPerG0, gridMin - 2.0 * resolution * chi.norm()) << "chi = " << chi.transpose();
    worstBetter = std::max(worstBetter, (gridMin - cmd.jPerG0) / chi.norm());
    // The status against the grid: an attitude that decreases V beyond the grid's resolution
    // means authority; no grid attitude decreasing V at all means none.
    if (gridMin < -2.0 * resolution * chi.norm()) {
      EXPECT_EQ(st, Status::kOk) << "chi = " << chi.transpose();
    }
    if (gridMin > 0.0) {
      EXPECT_EQ(st, Status::kNoControlAuthority) << "chi = " << chi.transpose();
    }
  }
  std::printf("alpha_max = %.0f deg: law beats the 151x360 grid by at most %.3e |chi| (resolution bound %.3e)\n",
              alphaMaxDeg, worstBetter, 2.0 * resolution);
}
}  // namespace

TEST(SrpAttitudeLaw, BruteForceGridAlphaMax15) { bruteForceCheck(15.0); }
TEST(SrpAttitudeLaw, BruteForceGridAlphaMax90) { bruteForceCheck(90.0); }

TEST(SrpAttitudeLaw, StronglyNegativeChiXWithNinetyDegreesTurnsEdgeOn) {
  SrpAttitudeLaw law;
  ASSERT_TRUE(law.configure(table2(), 0.5 * kPi).ok());
  const Vec3 chi(-10.0, 0.3, -0.4);
  AttitudeCommand cmd;
  EXPECT_EQ(law.solve(chi, cmd), Status::kNoControlAuthority);
  EXPECT_DOUBLE_EQ(cmd.alpha, 0.5 * kPi);
  EXPECT_NEAR(cmd.jPerG0, 0.0, 1e-15);
  // docs/design.md §3: Eq. 9's single Newton step alone lands on an interior point that increases V.
  const double k = chi.x() / std::hypot(chi.y(), chi.z());
  const double alpha0 = std::atan(0.25 * (-3.0 * k + std::sqrt(8.0 + 9.0 * k * k)));
  EXPECT_GT(law.costPerG0(chi, alpha0, cmd.beta), 0.0);
}

TEST(SrpAttitudeLaw, FifteenDegreeClampIsThePaperClamp) {
  SrpAttitudeLaw law;
  ASSERT_TRUE(law.configure(table2(), 15.0 * kDegToRad).ok());
  AttitudeCommand cmd;
  // Mostly lateral chi: the unconstrained optimum is beyond 15 deg, so the clamp is active.
  EXPECT_EQ(law.solve(Vec3(0.01, 1.0, 0.0), cmd), Status::kOk);
  EXPECT_DOUBLE_EQ(cmd.alpha, 15.0 * kDegToRad);
  EXPECT_NEAR(cmd.beta, std::atan2(-1.0, -0.0), 1e-15);
}

TEST(SrpAttitudeLaw, DegenerateChi) {
  SrpAttitudeLaw law;
  ASSERT_TRUE(law.configure(table2(), 15.0 * kDegToRad).ok());
  AttitudeCommand cmd;
  EXPECT_EQ(law.solve(Vec3::Zero(), cmd), Status::kOk);
  EXPECT_EQ(cmd.alpha, 0.0);
  EXPECT_EQ(cmd.jPerG0, 0.0);
  EXPECT_EQ(law.solve(Vec3(2.0, 0.0, 0.0), cmd), Status::kOk);  // push along +x: Sun-facing
  EXPECT_EQ(cmd.alpha, 0.0);
  EXPECT_EQ(law.solve(Vec3(-2.0, 0.0, 0.0), cmd), Status::kNoControlAuthority);  // least force
  EXPECT_DOUBLE_EQ(cmd.alpha, 15.0 * kDegToRad);
  EXPECT_EQ(law.solve(Vec3(NAN, 0.0, 1.0), cmd), Status::kNonFinite);
  EXPECT_EQ(cmd.alpha, 0.0);
  EXPECT_TRUE(std::isfinite(cmd.beta) && std::isfinite(cmd.jPerG0));
}

TEST(SrpAttitudeLaw, OptimalInputBeatsSunFacingAndSampledInputs) {
  SrpAttitudeLaw law;
  ASSERT_TRUE(law.configure(table2(), 15.0 * kDegToRad).ok());
  std::mt19937 rng(test::testSeed());
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> ua(0.0, 15.0 * kDegToRad), ub(-kPi, kPi);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 chi = test::drawVec3(rng, n01);
    AttitudeCommand cmd;
    const Status st = law.solve(chi, cmd);
    EXPECT_LE(cmd.jPerG0, law.costPerG0(chi, 0.0, 0.0) + 1e-14);
    for (int s = 0; s < 20; ++s) {
      const double alpha = ua(rng);
      EXPECT_LE(cmd.jPerG0, law.costPerG0(chi, alpha, ub(rng)) + 1e-14);
    }
    // Whenever some admissible attitude decreases V, the law does (V never increases by choice).
    if (st == Status::kOk) {
      EXPECT_LT(cmd.jPerG0, 0.0);
    }
  }
}

TEST(SrpAttitudeLaw, RejectsAlphaMaxOutsideRange) {
  SrpAttitudeLaw law;
  for (double a : {0.0, -0.1, 1.6, 3.0}) {
    const ParamStatus st = law.configure(table2(), a);
    EXPECT_EQ(st.status, Status::kInvalidParameter) << a;
    EXPECT_STREQ(st.field, "alpha_max");
  }
  EXPECT_EQ(law.configure(table2(), NAN).status, Status::kNonFinite);
  EXPECT_TRUE(law.configure(table2(), 0.5 * kPi).ok());
}
