// Oracle: Kepler's equation itself (M -> E -> M round trip) and the closed-form relation between
// true and eccentric anomaly (tan(f/2) = sqrt((1+e)/(1-e)) tan(E/2)).
#include <gtest/gtest.h>

#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/ephemeris/kepler.hpp"

using namespace srpgnc;
using namespace srpgnc::ephemeris;

//! Round-trip tolerance: 1e-14 rad (a few ulp of pi).
constexpr double kRoundTripTol = 1e-14;

TEST(Kepler, MeanToEccentricRoundTripOverEccentricities) {
  double worst = 0.0;
  for (int ie = 0; ie <= 99; ++ie) {
    const double e = 0.01 * ie;
    for (int im = -180; im <= 180; ++im) {
      const double m = (im / 180.0) * kPi * 0.999999;
      const double ecc = eccentricAnomalyFromMean(m, e);
      const double back = meanAnomalyFromEccentric(ecc, e);
      worst = std::max(worst, std::abs(back - m));
      ASSERT_NEAR(back, m, kRoundTripTol) << "e = " << e << " M = " << m;
    }
  }
  std::printf("worst |M - M(E(M))| = %.3e rad\n", worst);
}

TEST(Kepler, NearZeroMeanAnomalyAtHighEccentricity) {
  // The hardest corner for Newton-type solvers: e = 0.99, M -> 0.
  for (double m : {1e-12, 1e-8, 1e-4, 1e-2}) {
    const double ecc = eccentricAnomalyFromMean(m, 0.99);
    EXPECT_NEAR(meanAnomalyFromEccentric(ecc, 0.99), m, kRoundTripTol);
  }
}

TEST(Kepler, TrueEccentricConversionMatchesHalfAngleFormula) {
  for (double e : {0.0, 0.2, 0.7, 0.95}) {
    for (double ecc = -3.0; ecc <= 3.0; ecc += 0.25) {
      const double f = trueAnomalyFromEccentric(ecc, e);
      const double expected = 2.0 * std::atan(std::sqrt((1.0 + e) / (1.0 - e)) * std::tan(0.5 * ecc));
      EXPECT_NEAR(f, expected, 1e-13);
      EXPECT_NEAR(eccentricAnomalyFromTrue(f, e), ecc, 1e-13);
    }
  }
}
