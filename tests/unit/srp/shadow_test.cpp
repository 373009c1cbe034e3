// The body's shadow. Oracle: an independent ray trace of the solar disc: rays from the
// spacecraft to a polar grid of points on the Sun's disc (area weights), each tested against the
// body sphere by the closed-form segment-sphere intersection; the fraction lit is the weight of
// the rays that miss. Limiting cases: fully lit far off the axis, 0 deep in the umbra, the
// annular 1 - b^2/a^2 far down the axis, continuity at both boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/srp/shadow.hpp"

using namespace srpgnc;
using namespace srpgnc::srp;

namespace {
constexpr double kSunDistance = 0.8971 * kAstronomicalUnit;  // [m] Bennu's Sun distance at the paper's epoch
constexpr double kBodyRadius = 250.0;                        // [m] body radius

//! Fraction of the Sun's disc (the disc through its centre, normal to the line of sight) seen
//! from r_SB past a sphere of radius kBodyRadius at the origin, by ray tracing nr x nt cells.
double rayTraced(const Vec3& r_SB, const Vec3& r_OB, int nr, int nt) {
  const Vec3 axis = (r_OB - r_SB).normalized();
  const Vec3 u = axis.unitOrthogonal(), w = axis.cross(u);
  double lit = 0.0, total = 0.0;
  for (int i = 0; i < nr; ++i) {
    const double rho = kSunRadius * (i + 0.5) / nr;
    for (int j = 0; j < nt; ++j) {
      const double phi = kTwoPi * (j + 0.5) / nt;
      const Vec3 p = r_OB + rho * (std::cos(phi) * u + std::sin(phi) * w);
      // The segment r_SB + s (p - r_SB), s in [0, 1], against |x| = kBodyRadius.
      const Vec3 dir = p - r_SB;
      const double A = dir.squaredNorm(), B = 2.0 * r_SB.dot(dir), C = r_SB.squaredNorm() - kBodyRadius * kBodyRadius;
      const double disc = B * B - 4.0 * A * C;
      bool blocked = false;
      if (disc >= 0.0) {
        const double s1 = (-B - std::sqrt(disc)) / (2.0 * A), s2 = (-B + std::sqrt(disc)) / (2.0 * A);
        blocked = (s1 > 0.0 && s1 < 1.0) || (s2 > 0.0 && s2 < 1.0);
      }
      total += rho;  // area weight of the cell
      if (!blocked) lit += rho;
    }
  }
  return lit / total;
}

//! A spacecraft at distance r from the centre, at angle theta [rad] from the anti-Sun direction
//! (the Sun along +x).
Vec3 position(double r, double theta) { return r * Vec3(-std::cos(theta), std::sin(theta), 0.0); }
const Vec3 kSun(kSunDistance, 0.0, 0.0);
}  // namespace

TEST(Shadow, PenumbraFractionMatchesTheRayTrace) {
  const double r = 2000.0;
  const ShadowAngles ref = shadowAngles(position(r, 0.0), kSun, kBodyRadius, kSunRadius);
  EXPECT_NEAR(ref.body, std::asin(kBodyRadius / r), 1e-15);
  EXPECT_NEAR(ref.sun, std::asin(kSunRadius / (kSunDistance + r)), 1e-15);
  EXPECT_NEAR(ref.separation, 0.0, 1e-15);
  int partial = 0;
  for (double k = -1.2; k <= 1.21; k += 0.15) {
    // Across the penumbra: theta from b - a - 0.2 a to b + a + 0.2 a.
    const double theta = ref.body + k * ref.sun;
    const Vec3 r_SB = position(r, theta);
    const ShadowAngles g = shadowAngles(r_SB, kSun, kBodyRadius, kSunRadius);
    const double f = sunlitFraction(g);
    const double oracle = rayTraced(r_SB, kSun, 300, 300);
    EXPECT_NEAR(f, oracle, 2e-3) << "k = " << k;
    if (f > 0.01 && f < 0.99) ++partial;
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
  }
  EXPECT_GE(partial, 10);  // the sweep crossed the penumbra
}

TEST(Shadow, LitUmbraAndAnnularLimits) {
  // Far off the axis: fully lit; on the axis behind the body: none.
  EXPECT_EQ(sunlitFraction(shadowAngles(position(2000.0, 0.5), kSun, kBodyRadius, kSunRadius)), 1.0);
  EXPECT_EQ(sunlitFraction(shadowAngles(position(2000.0, 0.0), kSun, kBodyRadius, kSunRadius)), 0.0);
  EXPECT_EQ(sunlitFraction(shadowAngles(Vec3(3000.0, 0.0, 0.0), kSun, kBodyRadius, kSunRadius)), 1.0);  // Sun side
  // 100 km down the axis the body (0.14 deg) is smaller than the Sun (0.31 deg): a ring.
  const Vec3 far = position(1e5, 0.0);
  const ShadowAngles g = shadowAngles(far, kSun, kBodyRadius, kSunRadius);
  ASSERT_LT(g.body, g.sun);
  const double annular = 1.0 - g.body * g.body / (g.sun * g.sun);
  EXPECT_NEAR(sunlitFraction(g), annular, 1e-15);
  EXPECT_NEAR(annular, rayTraced(far, kSun, 300, 300), 2e-3);
  // Inside the body: the body fills half the sky.
  EXPECT_EQ(sunlitFraction(shadowAngles(position(100.0, 0.0), kSun, kBodyRadius, kSunRadius)), 0.0);
}

TEST(Shadow, FractionIsContinuousAtBothBoundariesAndTheRootsChangeSignThere) {
  const double r = 2000.0;
  const ShadowAngles ref = shadowAngles(position(r, 0.0), kSun, kBodyRadius, kSunRadius);
  for (const double edge : {ref.body + ref.sun, ref.body - ref.sun}) {
    const double eps = 1e-6;  // [rad] beyond the Sun's parallax (r sin(theta) / d ~ 2e-9 rad)
    const ShadowAngles in = shadowAngles(position(r, edge - eps), kSun, kBodyRadius, kSunRadius);
    const ShadowAngles out = shadowAngles(position(r, edge + eps), kSun, kBodyRadius, kSunRadius);
    EXPECT_NEAR(sunlitFraction(in), sunlitFraction(out), 1e-4) << edge;
    const bool outer = edge > ref.body;
    const double gIn = outer ? shadowBoundaries(in).penumbra : shadowBoundaries(in).umbra;
    const double gOut = outer ? shadowBoundaries(out).penumbra : shadowBoundaries(out).umbra;
    EXPECT_LT(gIn, 0.0);
    EXPECT_GT(gOut, 0.0);
  }
}

TEST(Shadow, ClearOfTheConeMeansFullyLitAndTheTestIsTight) {
  // Oracle: the fraction itself (c >= a + b is the internal tangent cone). Points all around the
  // body out to 60 km (past the umbra's end and the annular region): wherever the quick test says
  // clear, the fraction is exactly 1; and it says clear for every point whose penumbra root is
  // above 1e-3 of the Sun's and the body's angular radii (tight: no trigonometry skipped where the
  // formula would return 1 far from the cone).
  const Vec3 sun(kSunDistance, 0.0, 0.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), logR(std::log(260.0), std::log(60000.0));
  int clear = 0, near = 0;
  for (int k = 0; k < 200000; ++k) {
    Vec3 dir(u(rng), u(rng), u(rng));
    if (dir.norm() < 1e-3) continue;
    // Half the draws close to the anti-Sun axis, where the cone is.
    if (k % 2 == 0) dir = Vec3(-1.0, 0.02 * dir.y(), 0.02 * dir.z());
    const Vec3 r = std::exp(logR(rng)) * dir.normalized();
    const ShadowAngles g = shadowAngles(r, sun, kBodyRadius, kSunRadius);
    const bool quick = clearOfShadow(r, sun, kBodyRadius, kSunRadius);
    if (quick) {
      ++clear;
      ASSERT_EQ(sunlitFraction(g), 1.0) << r.transpose();
    } else if (shadowBoundaries(g).penumbra > 1e-3 * (g.sun + g.body)) {
      ++near;
    }
  }
  std::printf("clear by the quick test: %d; lit beyond the margin but not clear: %d\n", clear, near);
  EXPECT_GT(clear, 100000);
  EXPECT_EQ(near, 0);
}
