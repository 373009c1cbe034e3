// Oracle: an independent long-double evaluation of the naive difference of the two inverse
// squares (64-bit mantissa, 11 more bits than double); and the closed-form leading term of the
// tide, muSun/d^3 (3 (r.x)x - r) (Hill's approximation), to which it must converge.
#include <gtest/gtest.h>

#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/gravity/solar_tide.hpp"
#include "test_support.hpp"

using namespace srpgnc;

namespace {
Vec3 naiveLongDouble(const Vec3& r_SA, const Vec3& r_AO) {
  long double s[3], a[3];
  for (int k = 0; k < 3; ++k) {
    s[k] = static_cast<long double>(r_AO(k)) + static_cast<long double>(r_SA(k));
    a[k] = r_AO(k);
  }
  const long double ds = sqrtl(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  const long double da = sqrtl(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  Vec3 out;
  for (int k = 0; k < 3; ++k) {
    out(k) = static_cast<double>(-static_cast<long double>(kMuSun) * (s[k] / (ds * ds * ds) - a[k] / (da * da * da)));
  }
  return out;
}
Vec3 naiveDouble(const Vec3& r_SA, const Vec3& r_AO) {
  const Vec3 s = r_AO + r_SA;
  return -kMuSun * (s / std::pow(s.norm(), 3) - r_AO / std::pow(r_AO.norm(), 3));
}
}  // namespace

TEST(SolarTide, MatchesLongDoubleWhereTheNaiveFormLosesDigits) {
  const Vec3 r_AO = Vec3(0.8971 * kAstronomicalUnit, 0.0, 0.0);
  const Vec3 r_AO_tilted = Vec3(0.6, -0.7, 0.05).normalized() * 0.8971 * kAstronomicalUnit;
  double worstBattin = 0.0, worstNaive = 0.0;
  for (const Vec3& sun : {r_AO, r_AO_tilted}) {
    for (const Vec3& r : {Vec3(2000.0, 0.0, 0.0), Vec3(0.0, 1500.0, -800.0), Vec3(-300.0, 40.0, 2500.0)}) {
      const Vec3 ref = naiveLongDouble(r, sun);
      const double relB = (gravity::solarTidalAcceleration(kMuSun, r, sun) - ref).norm() / ref.norm();
      const double relN = (naiveDouble(r, sun) - ref).norm() / ref.norm();
      worstBattin = std::max(worstBattin, relB);
      worstNaive = std::max(worstNaive, relN);
    }
  }
  std::printf("relative error vs long double: cancellation-free %.2e, naive double %.2e\n", worstBattin, worstNaive);
  // d/|r| ~ 1e8, so the naive difference loses ~8 of 16 digits in double (~1e-8 relative) and
  // of 19 in long double (the reference keeps ~1e-11). The cancellation-free form must sit at
  // the reference's floor, and the naive double form far above it (the test can tell them apart).
  EXPECT_LT(worstBattin, 5e-11);
  EXPECT_GT(worstNaive, 1e-9);
}

TEST(SolarTide, ConvergesToHillApproximation) {
  const double d = 0.8971 * kAstronomicalUnit;
  const Vec3 r_AO(d, 0.0, 0.0);
  const Vec3 r(1200.0, -500.0, 900.0);
  const Vec3 hill = kMuSun / (d * d * d) * Vec3(3.0 * r.x() - r.x(), -r.y(), -r.z());
  // Next term is O(|r|/d) ~ 1e-8 relative.
  EXPECT_TRUE(test::nearMixed(gravity::solarTidalAcceleration(kMuSun, r, r_AO), hill, 0.0, 1e-7));
}

TEST(SolarTide, BattinFunctionMatchesDefinition) {
  for (double q : {-0.5, -1e-3, 1e-6, 0.1, 2.0}) {
    EXPECT_NEAR(gravity::battinF(q), std::pow(1.0 + q, 1.5) - 1.0, 1e-15 * (1.0 + std::abs(q)));
  }
  EXPECT_NEAR(gravity::battinF(1e-12) / 1e-12, 1.5, 1e-9);  // derivative at 0 without cancellation
}
