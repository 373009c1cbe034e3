// Oracle: the macro's contract. With asserts live (Debug) a failed SRPGNC_ASSERT aborts after
// printing the condition, the place and the values it was given; in Release it is compiled out
// and does not even evaluate its arguments.
#include <gtest/gtest.h>

#include "srpgnc/core/assert.hpp"

#ifndef NDEBUG
TEST(Assert, PrintsTheConditionThePlaceAndTheValues) {
  const double alpha = -0.5, alphaMax = 0.25;
  EXPECT_DEATH(SRPGNC_ASSERT(alpha >= 0.0, alpha, alphaMax),
               "assertion failed: alpha >= 0.0 at .*assert_test.cpp:[0-9]+ with alpha, alphaMax = -0.5, 0.25");
  SRPGNC_ASSERT(alphaMax > 0.0, alphaMax);  // a true condition does nothing
}
#else
TEST(Assert, IsCompiledOutInRelease) {
  int evaluated = 0;
  SRPGNC_ASSERT((++evaluated, false), evaluated);
  EXPECT_EQ(evaluated, 0);
}
#endif
