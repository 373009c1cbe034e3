// Oracles: degree 0 = point mass; a zonal C20 field = the closed-form J2 acceleration
// (Vallado 2013 Eq. 8-30); a = -grad U and d a/d r by central differences; the Laplace equation
// (trace of the gradient = 0 outside the masses); continuity across the polar axis.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>
#include <random>

#include "srpgnc/gravity/point_mass.hpp"
#include "srpgnc/gravity/sh_gravity.hpp"
#include "sh_reference.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::gravity;

namespace {
using Coeffs = ShCoefficients<16>;

Coeffs randomField(std::uint32_t seed, int degree) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  Coeffs c;
  c.mu = 4.0;
  c.radius = 290.0;
  c.degree = degree;
  c.c(0, 0) = 1.0;
  for (int n = 2; n <= degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      c.c(n, m) = 0.02 / (n * n) * n01(rng);  // Kaula-like decay
      c.s(n, m) = m == 0 ? 0.0 : 0.02 / (n * n) * n01(rng);
    }
  }
  return c;
}

Vec3 randomPoint(std::mt19937& rng, double rMin, double rMax) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u(rMin, rMax);
  const Vec3 direction = test::drawVec3(rng, n01).normalized();
  return direction * u(rng);
}
}  // namespace

TEST(ShGravity, NormalizationFactors) {
  EXPECT_NEAR(shNormalization(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(shNormalization(2, 0), std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(shNormalization(2, 2), std::sqrt(5.0 / 12.0), 1e-15);
  EXPECT_NEAR(shNormalization(4, 4), std::sqrt(18.0 / 40320.0), 1e-17);
}

TEST(ShGravity, DegreeZeroIsAPointMass) {
  Coeffs c = randomField(1, 16);
  c.degree = 0;
  ShGravity<16> g;
  ASSERT_TRUE(g.configure(c).ok());
  std::mt19937 rng(test::testSeed());
  for (int k = 0; k < 100; ++k) {
    const Vec3 r = randomPoint(rng, 300.0, 5000.0);
    Vec3 a;
    ASSERT_EQ(g.acceleration(r, a), Status::kOk);
    EXPECT_TRUE(test::nearMixed(a, pointMassAcceleration(4.0, r), 0.0, 1e-15));
    double u = 0.0;
    ASSERT_EQ(g.potential(r, u), Status::kOk);
    EXPECT_NEAR(u, pointMassPotential(4.0, r), 1e-15 * std::abs(u));
  }
}

TEST(ShGravity, ZonalC20IsTheClosedFormJ2Field) {
  Coeffs c;
  c.mu = 4.0;
  c.radius = 290.0;
  c.degree = 2;
  c.c(0, 0) = 1.0;
  c.c(2, 0) = -0.0126;
  ShGravity<16> g;
  ASSERT_TRUE(g.configure(c).ok());
  const double j2 = 0.0126 * std::sqrt(5.0);
  std::mt19937 rng(test::testSeed());
  for (int k = 0; k < 100; ++k) {
    const Vec3 r = randomPoint(rng, 300.0, 5000.0);
    const double rn = r.norm(), z2 = r.z() * r.z() / (rn * rn);
    const double f = -1.5 * j2 * 4.0 * 290.0 * 290.0 / std::pow(rn, 5);
    const Vec3 expected = pointMassAcceleration(4.0, r) +
                          f * Vec3(r.x() * (1.0 - 5.0 * z2), r.y() * (1.0 - 5.0 * z2), r.z() * (3.0 - 5.0 * z2));
    Vec3 a;
    ASSERT_EQ(g.acceleration(r, a), Status::kOk);
    EXPECT_TRUE(test::nearMixed(a, expected, 0.0, 1e-14));
  }
}

TEST(ShGravity, AccelerationIsMinusGradientOfPotentialAndGradientIsItsJacobian) {
  const Coeffs c = randomField(7, 16);
  ShGravity<16> g;
  ASSERT_TRUE(g.configure(c).ok());
  std::mt19937 rng(test::testSeed());
  double worstA = 0.0, worstG = 0.0;
  for (int k = 0; k < 50; ++k) {
    const Vec3 r = randomPoint(rng, 320.0, 1200.0);
    Vec3 a, a2;
    Mat3 G;
    ASSERT_EQ(g.acceleration(r, a), Status::kOk);
    ASSERT_EQ(g.accelerationAndGradient(r, a2, G), Status::kOk);
    EXPECT_TRUE(test::nearMixed(a2, a, 0.0, 1e-13));
    const double h = 1e-3 * r.norm() * 1e-2;  // 1e-5 r: truncation ~ (h/r)^2 ~ 1e-10
    Vec3 grad;
    Mat3 jac;
    for (int i = 0; i < 3; ++i) {
      Vec3 dr = Vec3::Zero();
      dr(i) = h;
      double up = 0.0, um = 0.0;
      ASSERT_EQ(g.potential(r + dr, up), Status::kOk);
      ASSERT_EQ(g.potential(r - dr, um), Status::kOk);
      grad(i) = (up - um) / (2 * h);
      Vec3 ap, am;
      ASSERT_EQ(g.acceleration(r + dr, ap), Status::kOk);
      ASSERT_EQ(g.acceleration(r - dr, am), Status::kOk);
      jac.col(i) = (ap - am) / (2 * h);
    }
    worstA = std::max(worstA, (a + grad).norm() / a.norm());
    worstG = std::max(worstG, (G - jac).norm() / G.norm());
    EXPECT_TRUE(test::nearMixed(a, Vec3(-grad), 0.0, 2e-9));  // measured 2.3e-10 (finite-difference error)
    EXPECT_LT((G - jac).norm(), 3e-9 * G.norm());             // measured 2.7e-10
    EXPECT_LT((G - G.transpose()).norm(), 1e-14 * G.norm());
    EXPECT_LT(std::abs(G.trace()), 1e-12 * G.norm());  // Laplace: no mass outside R
  }
  std::printf("worst |a + grad U|/|a| %.2e, worst |G - FD|/|G| %.2e\n", worstA, worstG);
}

TEST(ShGravity, PolarAxisAndEquatorAreFiniteAndContinuous) {
  const Coeffs c = randomField(11, 16);
  ShGravity<16> g;
  ASSERT_TRUE(g.configure(c).ok());
  for (double z : {600.0, -600.0}) {
    Vec3 pole, near;
    Mat3 G;
    ASSERT_EQ(g.accelerationAndGradient(Vec3(0.0, 0.0, z), pole, G), Status::kOk);
    EXPECT_TRUE(pole.allFinite() && G.allFinite());
    for (double eps : {1e-3, 1e-6, 1e-9}) {
      ASSERT_EQ(g.acceleration(Vec3(eps, -eps, z), near), Status::kOk);
      // Continuous: the change is the gradient times the step (|G| ~ 2|a|/r), no jump at the axis.
      EXPECT_LT((near - pole).norm(), 5.0 * std::sqrt(2.0) * eps / 600.0 * pole.norm()) << eps;
    }
  }
  Vec3 eq, eqNear;
  ASSERT_EQ(g.acceleration(Vec3(400.0, 300.0, 0.0), eq), Status::kOk);
  ASSERT_EQ(g.acceleration(Vec3(400.0, 300.0, 1e-6), eqNear), Status::kOk);
  EXPECT_TRUE(eq.allFinite());
  EXPECT_LT((eq - eqNear).norm(), 1e-8 * eq.norm());
}

TEST(ShGravity, StatusesAndBadConfiguration) {
  ShGravity<16> g;
  Coeffs c = randomField(3, 8);
  ASSERT_TRUE(g.configure(c).ok());
  Vec3 a;
  EXPECT_EQ(g.acceleration(Vec3(100.0, 0.0, 0.0), a), Status::kInsideReferenceSphere);
  EXPECT_TRUE(a.allFinite());
  EXPECT_EQ(g.acceleration(Vec3::Zero(), a), Status::kNonFinite);
  EXPECT_EQ(g.acceleration(Vec3(NAN, 1.0, 1.0), a), Status::kNonFinite);
  EXPECT_TRUE(a.allFinite());

  c.degree = 17;
  EXPECT_STREQ(g.configure(c).field, "degree");
  c = randomField(3, 8);
  c.radius = -1.0;
  EXPECT_STREQ(g.configure(c).field, "radius");
  c = randomField(3, 8);
  c.mu = 0.0;
  EXPECT_STREQ(g.configure(c).field, "mu");
  c = randomField(3, 8);
  c.c(3, 1) = NAN;
  EXPECT_EQ(g.configure(c).status, Status::kNonFinite);
  c = randomField(3, 8);
  c.c(0, 0) = 0.9;
  EXPECT_STREQ(g.configure(c).field, "C00");
}

TEST(ShGravity, EveryKernelPathMatchesTheIndependentEvaluator) {
  // Oracle: test::shAccelerationOracle (tests/support/sh_reference.hpp), the per-order partial
  // sums of Eq. 3.33 over a full harmonic table, sharing no code with the kernel. Every path of
  // the kernel against it (the run-time-degree loop, the compile-time full-degree loop, the
  // dispatched one, and the AVX2 build where it exists and the CPU has it) over random points
  // from 1 R to 20 R, the poles included, and several degrees; and the paths against each other
  // to 1e-15 (the portable build runs the plain C++ kernel only).
  std::mt19937 rng(test::testSeed());
  double worst = 0.0;
  for (int degree : {0, 1, 2, 5, 15, 16}) {
    ShGravity<16> g;
    const ShCoefficients<16> field = randomField(7u + static_cast<std::uint32_t>(degree), degree);
    ASSERT_TRUE(g.configure(field).ok());
    std::vector<Vec3> points = {Vec3(0.0, 0.0, 600.0), Vec3(0.0, 0.0, -4000.0), Vec3(1e-9, 0.0, 900.0)};
    for (int k = 0; k < 300; ++k) points.push_back(randomPoint(rng, 290.0, 5800.0));
    for (const Vec3& r : points) {
      const Vec3 ref = test::shAccelerationOracle(field, r);
      Vec3 plain;
      ASSERT_EQ(ShGravity<16>::kernel(g, r, plain), Status::kOk);
      const auto check = [&](Status st, const Vec3& value, const char* path) {
        ASSERT_EQ(st, Status::kOk) << path;
        const double rel = (value - ref).norm() / ref.norm();
        worst = std::max(worst, rel);
        EXPECT_LT(rel, 1e-14) << path << " degree " << degree << " r " << r.transpose();
        EXPECT_LT((value - plain).norm(), 1e-15 * plain.norm()) << path << " against the plain kernel";
      };
      Vec3 a;
      check(Status::kOk, plain, "run-time degree");
      check(g.acceleration(r, a), a, "dispatch");
      if (degree == 16) check(ShGravity<16>::kernelFull(g, r, a), a, "compile-time degree");
#if defined(SRPGNC_SH_AVX2_DISPATCH)
      if (shAvx2Available()) check(shAccelerationAvx2(g, r, a), a, "avx2");
#endif
    }
  }
  std::printf("worst relative difference to the independent evaluator: %.2e\n", worst);
  // Unconfigured: a status and zeros, never a number with kOk.
  const ShGravity<16> none;
  Vec3 a = Vec3::Constant(1.0);
  EXPECT_EQ(none.acceleration(Vec3(1000.0, 0.0, 0.0), a), Status::kNotConfigured);
  EXPECT_EQ(a, Vec3::Zero());
}
