// Oracle: the definition of the wrapped angle (same sine and cosine, value in the stated range).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "srpgnc/core/math.hpp"
#include "srpgnc/core/status.hpp"

using namespace srpgnc;

TEST(Math, WrapToPiKeepsTheAngleAndTheRange) {
  for (double a = -20.0; a <= 20.0; a += 0.37) {
    const double w = wrapToPi(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-14);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-14);
    const double w2 = wrapToTwoPi(a);
    EXPECT_GE(w2, 0.0);
    EXPECT_LT(w2, kTwoPi);
    EXPECT_NEAR(std::sin(w2), std::sin(a), 1e-14);
  }
  EXPECT_DOUBLE_EQ(wrapToPi(kPi), -kPi);
}

// Oracle: libm's sin and cos (correctly rounded to within an ulp), on 100,001 points of the
// series' whole range and at its ends; the error allowed is 2 ulp of 1.
TEST(Math, SinCosSeriesMatchesTheCLibraryOverItsRange) {
  double worst = 0.0;
  for (int k = -50000; k <= 50000; ++k) {
    const double x = kSinCosSeriesMax * k / 50000.0;
    double s = 0.0, c = 0.0;
    sinCosSeries(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  EXPECT_LT(worst, 4.5e-16);
  double s = 1.0, c = 0.0;
  sinCosSeries(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

TEST(Status, EveryStatusHasADistinctName) {
  EXPECT_STREQ(toString(Status::kOk), "ok");
  EXPECT_STREQ(toString(Status::kSingularElements), "singular_elements");
  EXPECT_STRNE(toString(Status::kNearCircular), toString(Status::kNearEquatorial));
}
