// The velocity gradient of the Stark margin. Oracle: central finite differences of the margin
// itself (orbit::starkConfinement), at states on both branches of b1 (xi >= eta and xi < eta).
#include <gtest/gtest.h>

#include <cmath>

#include "srpgnc/orbit/stark.hpp"

using namespace srpgnc;

TEST(StarkGradient, MatchesCentralDifferencesOfTheMargin) {
  const double mu = 4.0, F = 1.1e-7;
  const Vec3 axis = Vec3::UnitX();
  const Vec3 states[][2] = {{Vec3(300.0, 1800.0, -400.0), Vec3(0.002, -0.01, 0.045)},
                            {Vec3(-500.0, 1500.0, 900.0), Vec3(0.01, 0.03, -0.02)},      // xi < eta
                            {Vec3(1200.0, -300.0, 1500.0), Vec3(-0.005, 0.04, 0.004)}};  // xi > eta
  int checked = 0;
  for (const auto& s : states) {
    const orbit::StarkConfinement c = orbit::starkConfinement(s[0], s[1], mu, F, axis);
    ASSERT_TRUE(std::isfinite(c.margin));
    const Vec3 g = orbit::starkMarginGradientV(s[0], s[1], axis, c);
    const double h = 1e-6;  // [m/s] against speeds of 0.05: truncation ~ h^2, rounding ~ 1e-16/h
    for (int k = 0; k < 3; ++k) {
      const Vec3 dv = h * Vec3::Unit(k);
      const double fd = (orbit::starkConfinement(s[0], s[1] + dv, mu, F, axis).margin -
                         orbit::starkConfinement(s[0], s[1] - dv, mu, F, axis).margin) /
                        (2.0 * h);
      EXPECT_NEAR(g(k), fd, 1e-7 * g.norm()) << k;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 9);
  // No barrier at any energy: no gradient.
  orbit::StarkConfinement none;
  EXPECT_EQ(orbit::starkMarginGradientV(Vec3(1.0, 0.0, 0.0), Vec3::Zero(), axis, none), Vec3::Zero());
}
