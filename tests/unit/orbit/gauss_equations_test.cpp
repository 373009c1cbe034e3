// Oracle: central finite differences of the Cartesian -> elements map under small velocity
// impulses along r, theta and h (d x = B dv), over random orbits; the ACH form against the
// same differences taken with the impulse in ACH axes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/math.hpp"
#include "srpgnc/frames/rotations.hpp"
#include "srpgnc/orbit/gauss_equations.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::orbit;

namespace {
Vec5 elementVector(const OrbitalElements& el) {
  Vec5 x;
  x << el.a, el.e, el.i, el.omega, el.raan;
  return x;
}
Vec5 elementDifference(const OrbitalElements& p, const OrbitalElements& m) {
  Vec5 d = elementVector(p) - elementVector(m);
  d(kOmega) = wrapToPi(d(kOmega));
  d(kRaan) = wrapToPi(d(kRaan));
  return d;
}
}  // namespace

TEST(GaussEquations, MatchesFiniteDifferencesOfTheElementMap) {
  std::mt19937 rng(test::testSeed());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double mu = 4.0;
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    OrbitalElements el;
    el.a = 500.0 + 5000.0 * u(rng);
    el.e = 0.02 + 0.8 * u(rng);
    el.i = 0.1 + (kPi - 0.2) * u(rng);
    el.omega = kTwoPi * u(rng) - kPi;
    el.raan = kTwoPi * u(rng) - kPi;
    el.f = kTwoPi * u(rng) - kPi;
    Vec3 r, v;
    ASSERT_EQ(cartesianFromElements(el, mu, r, v), Status::kOk);
    ASSERT_EQ(elementsFromCartesian(r, v, mu, el), Status::kOk);
    Mat53 B_SCH, B_ACH;
    ASSERT_EQ(gaussMatrixSch(el, mu, B_SCH), Status::kOk);
    ASSERT_EQ(gaussMatrixAch(el, mu, B_ACH), Status::kOk);
    const Mat3 dcm_SCH_X = dcmSchFromElements(el);
    const double dv = 1e-6 * v.norm();  // [m/s] step: truncation ~ dv^2, rounding ~ 1e-16/dv
    for (int axis = 0; axis < 3; ++axis) {
      const Vec3 impulse_SCH = dv * Vec3::Unit(axis);
      const Vec3 impulse = dcm_SCH_X.transpose() * impulse_SCH;
      OrbitalElements plus, minus;
      ASSERT_EQ(elementsFromCartesian(r, v + impulse, mu, plus), Status::kOk);
      ASSERT_EQ(elementsFromCartesian(r, v - impulse, mu, minus), Status::kOk);
      const Vec5 fd = elementDifference(plus, minus) / (2.0 * dv);
      const Vec5 analytic = B_SCH.col(axis);
      // Same impulse through the frame-of-the-elements form.
      const Vec5 analyticX = B_ACH * impulse / dv;
      for (int row = 0; row < 5; ++row) {
        const double scale = B_SCH.row(row).norm();
        const double rel = std::abs(analytic(row) - fd(row)) / scale;
        worst = std::max(worst, rel);
        ASSERT_LT(rel, 1e-6) << "orbit " << k << " row " << row << " axis " << axis;
        ASSERT_LT(std::abs(analyticX(row) - analytic(row)) / scale, 1e-12);
      }
    }
  }
  std::printf("worst relative |B - FD| (scaled by row norm) %.3e\n", worst);
}

TEST(GaussEquations, SingularElementsGiveStatusAndZeroMatrix) {
  Mat53 B;
  OrbitalElements circular{2000.0, 0.0, 1.0, 0.0, 0.0, 0.3, 0.0};
  EXPECT_EQ(gaussMatrixSch(circular, 4.0, B), Status::kSingularElements);
  EXPECT_TRUE(B.isZero(0.0));
  OrbitalElements equatorial{2000.0, 0.1, 0.0, 0.0, 0.0, 0.3, 0.0};
  EXPECT_EQ(gaussMatrixAch(equatorial, 4.0, B), Status::kSingularElements);
  EXPECT_TRUE(B.allFinite());
  OrbitalElements hyperbolic{-2000.0, 1.3, 1.0, 0.0, 0.0, 0.3, 0.0};
  EXPECT_EQ(gaussMatrixSch(hyperbolic, 4.0, B), Status::kSingularElements);
}
