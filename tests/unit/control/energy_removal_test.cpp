// The best Stark-energy removal per orbit. Oracles: a brute-force attitude grid over the cone
// at every sample (the law's attitude is the grid's best or better); and the flight itself, a
// textbook RK4 written here flying the greedy attitude (chi = -v) for one orbit in the Stark
// problem: its energy change is W to first order in the force (the orbit barely moves).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "srpgnc/control/attitude_law.hpp"
#include "srpgnc/control/energy_removal.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/ephemeris/kepler.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/orbit/stark.hpp"
#include "srpgnc/srp/optical_srp.hpp"

using namespace srpgnc;

namespace {
constexpr double kRemovalMu = 4.0, kRemovalG0 = 7.65e-8;
struct RemovalSetup {
  srp::OpticalSrp srp;
  control::SrpAttitudeLaw law;
  RemovalSetup() {
    EXPECT_TRUE(srp.configure({1.0 / 74.0, 0.5, 2.0 / 3.0, 0.5, 0.5, kLambertianCoefficient}).ok());
    EXPECT_TRUE(law.configure(srp.coefficients(), 15.0 * kDegToRad).ok());
  }
};
orbit::OrbitalElements removalOrbit() {
  orbit::OrbitalElements el;
  el.a = 2200.0;
  el.e = 0.15;
  el.i = 1.4;
  el.omega = -1.2;
  el.raan = 1.7;
  return el;
}
}  // namespace

TEST(EnergyRemoval, TheLawsAttitudeIsAtLeastTheGridsBestAtEverySample) {
  const RemovalSetup s;
  const orbit::OrbitalElements el = removalOrbit();
  constexpr int kSamples = 64;
  control::EnergyRemoval w;
  ASSERT_EQ(control::energyRemovalPerOrbit(el, kRemovalMu, s.law, s.srp.coefficients(), kRemovalG0, kSamples, w),
            Status::kOk);
  // The same quadrature with a 61 x 181 attitude grid: never below the law's (the law is optimal).
  const double cSum = s.srp.coefficients().sum(), period = kTwoPi * std::sqrt(std::pow(el.a, 3) / kRemovalMu);
  double grid = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    orbit::OrbitalElements at = el;
    at.f = ephemeris::trueAnomalyFromEccentric(ephemeris::eccentricAnomalyFromMean(kTwoPi * k / kSamples, el.e), el.e);
    Vec3 r, v;
    ASSERT_EQ(orbit::cartesianFromElements(at, kRemovalMu, r, v), Status::kOk);
    double best = 1e300;
    for (int i = 0; i <= 60; ++i) {
      for (int j = 0; j <= 180; ++j) {
        const Vec3 a =
            s.srp.accelerationACH(15.0 * kDegToRad * i / 60.0, kTwoPi * j / 180.0, 1.0) / s.srp.g0(1.0);  // ghat
        best = std::min(best, v.dot(a) - cSum * v.x());
      }
    }
    grid += kRemovalG0 * best;
  }
  grid *= period / kSamples;
  EXPECT_LT(w.perOrbit, 0.0);
  EXPECT_LE(w.perOrbit, grid + 1e-12 * std::abs(grid));
  EXPECT_NEAR(w.perOrbit / grid, 1.0, 2e-3);  // the grid's spacing (0.25 deg, 2 deg)
}

TEST(EnergyRemoval, OneOrbitFlownGreedilyLosesWToFirstOrder) {
  const RemovalSetup s;
  const orbit::OrbitalElements el = removalOrbit();
  control::EnergyRemoval w;
  ASSERT_EQ(control::energyRemovalPerOrbit(el, kRemovalMu, s.law, s.srp.coefficients(), kRemovalG0, 256, w),
            Status::kOk);
  Vec3 r, v;
  orbit::OrbitalElements start = el;
  start.f = 0.3;
  ASSERT_EQ(orbit::cartesianFromElements(start, kRemovalMu, r, v), Status::kOk);
  const double F = kRemovalG0 * s.srp.coefficients().sum();
  const auto accel = [&](const Vec3& rr, const Vec3& vv) {
    control::AttitudeCommand cmd;
    (void)s.law.solve(-vv, cmd);
    const Vec3 ghat = s.srp.accelerationACH(cmd.alpha, cmd.beta, 1.0) / s.srp.g0(1.0);
    return Vec3(-kRemovalMu * rr / std::pow(rr.norm(), 3) + kRemovalG0 * ghat);
  };
  const double e0 = orbit::starkConfinement(r, v, kRemovalMu, F, Vec3::UnitX()).energy;
  constexpr int kSteps = 20000;
  const double h = w.period / kSteps;
  for (int k = 0; k < kSteps; ++k) {
    const Vec3 k1r = v, k1v = accel(r, v);
    const Vec3 k2r = v + 0.5 * h * k1v, k2v = accel(r + 0.5 * h * k1r, k2r);
    const Vec3 k3r = v + 0.5 * h * k2v, k3v = accel(r + 0.5 * h * k2r, k3r);
    const Vec3 k4r = v + h * k3v, k4v = accel(r + h * k3r, k4r);
    r += h / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
    v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
  const double flown = orbit::starkConfinement(r, v, kRemovalMu, F, Vec3::UnitX()).energy - e0;
  std::printf("one orbit: W %.4e, flown %.4e m^2/s^2\n", w.perOrbit, flown);
  // The orbit drifts within the orbit (second order in F r^2/mu ~ 0.1): a few per cent.
  EXPECT_NEAR(flown / w.perOrbit, 1.0, 0.05);
}

TEST(EnergyRemoval, RejectsAnUnboundOrbit) {
  const RemovalSetup s;
  orbit::OrbitalElements el = removalOrbit();
  el.e = 1.2;
  control::EnergyRemoval w;
  EXPECT_EQ(control::energyRemovalPerOrbit(el, kRemovalMu, s.law, s.srp.coefficients(), kRemovalG0, 64, w),
            Status::kInvalidParameter);
}
