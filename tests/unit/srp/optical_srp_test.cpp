// Oracles: paper Table 2 (C1..C3 = 0.667, 0.111, 0.667), the vector form of Eq. 1 (an
// independent expression of Eq. 3 through n and s), Eq. 4 for the cone angle, the limiting case
// alpha = 0, and the scaling laws g ~ sigma and g ~ 1/d^2.
#include <gtest/gtest.h>

#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/srp/optical_srp.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::srp;

namespace {
OpticalSrpParams osirisRex() {
  OpticalSrpParams p;
  p.sigma = 1.0 / 74.0;
  p.rho = 0.5;
  p.s = 2.0 / 3.0;
  p.epsFront = 0.8;
  p.epsBack = 0.8;
  return p;
}
constexpr double kD = 0.8971 * kAstronomicalUnit;
}  // namespace

TEST(OpticalSrp, Table2Coefficients) {
  OpticalSrp srp;
  ASSERT_TRUE(srp.configure(osirisRex()).ok());
  EXPECT_NEAR(srp.coefficients().c1, 0.667, 0.0005);
  EXPECT_NEAR(srp.coefficients().c2, 0.111, 0.0005);
  EXPECT_NEAR(srp.coefficients().c3, 0.667, 0.0005);
}

TEST(OpticalSrp, SunFacingGivesFullForceAlongX) {
  OpticalSrp srp;
  ASSERT_TRUE(srp.configure(osirisRex()).ok());
  for (double beta : {0.0, 1.0, 4.0}) {
    const Vec3 g = srp.accelerationACH(0.0, beta, kD);
    EXPECT_TRUE(test::nearMixed(g, Vec3(srp.g0(kD) * srp.coefficients().sum(), 0.0, 0.0), 0.0, 1e-15));
  }
  // docs/design.md §3: at 0.8971 au and sigma = 1/74, g0 = 7.651e-8 m/s^2.
  EXPECT_NEAR(srp.g0(kD), 7.651e-8, 0.0005e-8);
}

TEST(OpticalSrp, Eq3EqualsTheVectorFormOfEq1) {
  OpticalSrp srp;
  ASSERT_TRUE(srp.configure(osirisRex()).ok());
  const OpticalCoefficients& c = srp.coefficients();
  for (double alpha = 0.0; alpha <= 0.5 * kPi; alpha += 0.1) {
    for (double beta = -3.0; beta <= 3.0; beta += 0.7) {
      const Vec3 n = panelNormalACH(alpha, beta);
      const Vec3 s = Vec3::UnitX();
      const double cosA = -n.dot(s);  // alpha is the angle between -n and the sunlight
      const Vec3 eq1 = -(c.c1 * cosA * cosA + c.c2 * cosA) * n + c.c3 * cosA * s;
      EXPECT_TRUE(test::nearMixed(srp.unitAccelerationACH(alpha, beta), eq1, 1e-15, 1e-14));
      EXPECT_NEAR(n.norm(), 1.0, 1e-15);
      // Eq. 4: cone angle.
      const Vec3 g = srp.unitAccelerationACH(alpha, beta);
      EXPECT_NEAR(srp.coneAngle(alpha), std::atan2(std::hypot(g.y(), g.z()), g.x()), 1e-14);
    }
  }
}

TEST(OpticalSrp, ForceLeansAwayFromTheClockDirection) {
  // n = (-cos a, sin a sin b, sin a cos b): the lateral force is opposite to n's lateral part.
  OpticalSrp srp;
  ASSERT_TRUE(srp.configure(osirisRex()).ok());
  const Vec3 g = srp.unitAccelerationACH(0.2, 0.0);
  EXPECT_LT(g.z(), 0.0);
  EXPECT_NEAR(g.y(), 0.0, 1e-16);
}

TEST(OpticalSrp, ScalesWithSigmaAndInverseSquareDistance) {
  OpticalSrp a, b;
  OpticalSrpParams p = osirisRex();
  ASSERT_TRUE(a.configure(p).ok());
  p.sigma *= 2.0;
  ASSERT_TRUE(b.configure(p).ok());
  const Vec3 g1 = a.accelerationACH(0.1, 0.5, kD);
  EXPECT_TRUE(test::nearMixed(b.accelerationACH(0.1, 0.5, kD), 2.0 * g1, 0.0, 1e-15));
  EXPECT_TRUE(test::nearMixed(a.accelerationACH(0.1, 0.5, 2.0 * kD), 0.25 * g1, 0.0, 1e-15));
  // P(d_E) = E_E / c (the definition of the constants).
  EXPECT_NEAR(solarPressure(kSunEarthDistancePaper), kSolarFluxAtEarth / kSpeedOfLightPaper, 1e-20);
}

struct BadParamCase {
  const char* name;
  void (*mutate)(OpticalSrpParams&);
  Status status;
  const char* field;
};

TEST(OpticalSrp, InvalidParametersNameTheField) {
  const BadParamCase cases[] = {
      {"negative sigma", [](OpticalSrpParams& p) { p.sigma = -0.01; }, Status::kInvalidParameter, "sigma"},
      {"zero sigma", [](OpticalSrpParams& p) { p.sigma = 0.0; }, Status::kInvalidParameter, "sigma"},
      {"rho > 1", [](OpticalSrpParams& p) { p.rho = 1.5; }, Status::kInvalidParameter, "rho"},
      {"rho < 0", [](OpticalSrpParams& p) { p.rho = -0.1; }, Status::kInvalidParameter, "rho"},
      {"s > 1", [](OpticalSrpParams& p) { p.s = 2.0; }, Status::kInvalidParameter, "s"},
      {"eps_front < 0", [](OpticalSrpParams& p) { p.epsFront = -1.0; }, Status::kInvalidParameter, "eps_front"},
      {"eps_back > 1", [](OpticalSrpParams& p) { p.epsBack = 1.1; }, Status::kInvalidParameter, "eps_back"},
      {"both emissivities 0", [](OpticalSrpParams& p) { p.epsFront = p.epsBack = 0.0; }, Status::kInvalidParameter,
       "eps_front"},
      {"lambertian > 1", [](OpticalSrpParams& p) { p.lambertian = 1.2; }, Status::kInvalidParameter, "lambertian"},
      {"NaN rho", [](OpticalSrpParams& p) { p.rho = std::nan(""); }, Status::kNonFinite, "rho"},
      {"inf sigma", [](OpticalSrpParams& p) { p.sigma = INFINITY; }, Status::kNonFinite, "sigma"},
  };
  for (const BadParamCase& c : cases) {
    OpticalSrpParams p = osirisRex();
    c.mutate(p);
    OpticalSrp srp;
    const ParamStatus st = srp.configure(p);
    EXPECT_EQ(st.status, c.status) << c.name;
    EXPECT_STREQ(st.field, c.field) << c.name;
  }
}
