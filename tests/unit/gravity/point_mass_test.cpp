// Oracle: central finite differences of the potential (a = -grad U) and Newton's closed form.
#include <gtest/gtest.h>

#include "srpgnc/gravity/point_mass.hpp"
#include "test_support.hpp"

using namespace srpgnc;

TEST(PointMass, AccelerationIsMinusGradientOfPotential) {
  const double mu = 4.0;
  const Vec3 r(700.0, -1200.0, 300.0);
  const double h = 1e-2;
  Vec3 grad;
  for (int k = 0; k < 3; ++k) {
    Vec3 dr = Vec3::Zero();
    dr(k) = h;
    grad(k) = (gravity::pointMassPotential(mu, r + dr) - gravity::pointMassPotential(mu, r - dr)) / (2 * h);
  }
  EXPECT_TRUE(test::nearMixed(gravity::pointMassAcceleration(mu, r), -grad, 0.0, 1e-8));
  EXPECT_NEAR(gravity::pointMassAcceleration(mu, r).norm(), mu / r.squaredNorm(), 1e-20);
}
