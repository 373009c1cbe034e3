// The body's shadow in the closed loop. Oracles: closed forms for a circular orbit in the body's
// heliocentric orbital plane (the ACH x-y plane) about a point mass, the body on a circular
// heliocentric orbit: the angle from the anti-Sun axis grows at n - n_sun, so the penumbra is
// crossed in 2 (a + b) / (n - n_sun) and the umbra in 2 (b - a) / (n - n_sun), with a and b the
// apparent radii of the Sun and the body; every sample's sunlit fraction against the disc
// overlap at that closed-form angle; the SRP force scaled by exactly the fraction; and the
// ray-sampled shadow of a sphere mesh against the same closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "bennu_fixture.hpp"
#include "srpgnc/ground/polyhedron_model.hpp"
#include "polyhedron_truth.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/units.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "srpgnc/sim/truth_dynamics.hpp"
#include "srpgnc/srp/shadow.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::sim;

namespace {
constexpr double kShadowMu = 4.0;    // [m^3/s^2]
constexpr double kShadowR = 2000.0;  // [m] orbit radius
constexpr double kBodyR = 250.0;     // [m] shadowing sphere
constexpr double kTheta0 = -0.3;     // [rad] start, before the shadow axis at theta = 0
constexpr double kCadence = 20.0;    // [s]

//! Kepler about a point mass, no tide, no SRP on the orbit (the shadow's timing is geometry).
SimConfig circularThroughTheShadow(double theta0 = kTheta0) {
  SimConfig c;
  c.epoch = time::Epoch::fromJulianDate(2460676.5);
  c.duration = 24000.0;
  c.body.mu = kShadowMu;
  c.body.orbit = test::bennuHorizons2011();
  c.body.orbit.e = 0.0;  // a constant Sun distance and turn rate of the ACH axes
  c.body.rotation.pole = frames::PoleModel::kAlongAchZ;
  c.body.rotation.spinRate = kTwoPi / hoursToSeconds(4.29);
  c.truth.srpParams = {1.0 / 74.0, 0.5, 2.0 / 3.0, 0.5, 0.5, kLambertianCoefficient};
  c.truth.srp = false;
  c.truth.solarTide = false;
  c.truth.shadow = ShadowModel::kSphere;
  c.truth.shadowRadius = kBodyR;
  c.controller.alphaMax = degToRad(15.0);
  c.controller.mu = kShadowMu;
  c.controller.srp = c.truth.srpParams;
  c.controller.origin = control::ElementOrigin::kCentre;
  c.controller.qlaw.angleDerivative = control::AngleDistanceDerivative::kPaper;
  c.controller.reference = {kShadowR, 0.01, 0.5, 0.0, 0.0, 0.0, 0.0};
  const double v = std::sqrt(kShadowMu / kShadowR);
  c.r0_ACH = kShadowR * Vec3(std::cos(theta0), std::sin(theta0), 0.0);  // +x_ACH: away from the Sun
  c.v0_ACH = v * Vec3(-std::sin(theta0), std::cos(theta0), 0.0);
  c.events.impactRadius = 290.0;
  c.outputCadence = kCadence;
  c.integrator.rtol = 1e-12;
  c.integrator.atolPosition = 1e-9;
  c.integrator.atolVelocity = 1e-12;
  return c;
}
}  // namespace

TEST(ShadowInTheLoop, CircularOrbitCrossesPenumbraAndUmbraInTheirClosedFormTimes) {
  const SimConfig c = circularThroughTheShadow();
  const SimResult res = simulate(c);
  ASSERT_FALSE(res.failed()) << res.failureMessage();
  const double d = c.body.orbit.a;
  const double nSun = std::sqrt(c.body.orbit.muSun / (d * d * d));
  const double rate = std::sqrt(kShadowMu / (kShadowR * kShadowR * kShadowR)) - nSun;  // [rad/s] in ACH
  const double a = std::asin(kSunRadius / (d + kShadowR)), b = std::asin(kBodyR / kShadowR);
  std::printf("penumbra %.3f s, umbra %.3f s (closed form %.3f, %.3f)\n", res.timeInShadow, res.timeInUmbra,
              2.0 * (a + b) / rate, 2.0 * (b - a) / rate);
  EXPECT_EQ(res.shadowEntries, 1);
  // The parallax of the Sun (r / d ~ 1.5e-8 of the angle: 2e-4 s) and the boundaries' refinement
  // (1 microsecond past each): within 1e-3 s of the 3.2-hour crossing (the solver's own root
  // times, from its interpolant, were 0.06 s off).
  EXPECT_NEAR(res.timeInShadow, 2.0 * (a + b) / rate, 1e-3);
  EXPECT_NEAR(res.timeInUmbra, 2.0 * (b - a) / rate, 1e-3);
  int partial = 0;
  for (const Sample& s : res.samples) {
    const double theta = kTheta0 + rate * s.t;
    const double expected = srp::sunlitFraction({a, b, std::abs(theta)});
    ASSERT_NEAR(s.sunlit, expected, 1e-6) << "t = " << s.t;
    if (expected > 0.0 && expected < 1.0) ++partial;
  }
  EXPECT_GE(partial, 20);  // samples inside the penumbra, on both sides
}

TEST(ShadowInTheLoop, SrpIsScaledByTheSunlitFraction) {
  SimConfig shadowed = circularThroughTheShadow();
  shadowed.truth.srp = true;
  SimConfig lit = shadowed;
  lit.truth.shadow = ShadowModel::kNone;
  const TruthDynamics withShadow(shadowed), without(lit);
  SimConfig gravityOnly = lit;
  gravityOnly.truth.srp = false;
  const TruthDynamics kepler(gravityOnly);
  int partial = 0;
  for (double theta = -0.2; theta <= 0.2; theta += 0.001) {
    const Vec3 r_ACH = kShadowR * Vec3(std::cos(theta), std::sin(theta), 0.0);
    const double t = 100.0;
    const Vec3 r_N = withShadow.at(t).dcm_ACH_N.transpose() * r_ACH;
    const double f = withShadow.sunlitFraction(t, r_N);
    const Vec3 g = kepler.acceleration(t, r_N);
    const Vec3 srpFull = without.acceleration(t, r_N) - g, srpShadowed = withShadow.acceleration(t, r_N) - g;
    EXPECT_TRUE(test::nearMixed(srpShadowed, f * srpFull, 1e-20, 1e-9)) << theta;
    EXPECT_EQ(without.sunlitFraction(t, r_N), 1.0);
    if (f > 0.0 && f < 1.0) ++partial;
  }
  EXPECT_GE(partial, 2);
}

TEST(ShadowInTheLoop, ShapeShadowOfASphereMeshFollowsTheSphere) {
  // Oracle: the sphere formula at the closed-form angle (as above), within the ray sampling's
  // error (ground/shape_shadow.hpp: 256 rays, 0.016 at worst on this mesh in its own test), and the
  // circumscribing sphere's cones as the integration's stops.
  constexpr double kTheta0Near = -0.132;  // [rad] just before the penumbra (each step costs 5120 faces)
  SimConfig c = circularThroughTheShadow(kTheta0Near);
  test::usePolyhedronTruth(c, test::ellipsoid(kBodyR, kBodyR, kBodyR, 4), kShadowMu);
  if (HasFatalFailure()) return;
  c.truth.shadow = ShadowModel::kShape;
  c.truth.shadowRadius = 0.0;
  c.duration = 600.0;  // through the penumbra (470 s) into the umbra
  const SimResult res = simulate(c);
  ASSERT_FALSE(res.failed()) << res.failureMessage();
  const double d = c.body.orbit.a;
  const double rate =
      std::sqrt(kShadowMu / (kShadowR * kShadowR * kShadowR)) - std::sqrt(c.body.orbit.muSun / (d * d * d));
  const double a = std::asin(kSunRadius / (d + kShadowR)), b = std::asin(kBodyR / kShadowR);
  EXPECT_EQ(res.shadowEntries, 1);
  int partial = 0;
  double worst = 0.0;
  for (const Sample& s : res.samples) {
    const double expected = srp::sunlitFraction({a, b, std::abs(kTheta0Near + rate * s.t)});
    worst = std::max(worst, std::abs(s.sunlit - expected));
    if (expected > 0.0 && expected < 1.0) ++partial;
  }
  std::printf("shape shadow of a sphere mesh in the loop: worst |sunlit - sphere| %.4f over %d penumbra samples\n",
              worst, partial);
  EXPECT_GE(partial, 15);  // the penumbra's 8 minutes at the 20 s cadence
  EXPECT_LE(worst, 0.03);
}
