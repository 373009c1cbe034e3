// Oracle: the definition of the wrapped angle (same sine and cosine, value in the stated range).
#include <gtest/gtest.h>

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

TEST(Status, EveryStatusHasADistinctName) {
  EXPECT_STREQ(toString(Status::kOk), "ok");
  EXPECT_STREQ(toString(Status::kSingularElements), "singular_elements");
  EXPECT_STRNE(toString(Status::kNearCircular), toString(Status::kNearEquatorial));
}
