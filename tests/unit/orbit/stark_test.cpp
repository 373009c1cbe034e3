// Confinement in the Stark problem. Oracles: the dynamics themselves, integrated by a textbook
// RK4 written here (E, L and b1 are first integrals: constant along the flow); the saddle point of
// -mu/r - F z, at rest on the axis at z = sqrt(mu/F), whose energy -2 sqrt(mu F) is the critical
// one (margin 0); and brute force: from random states, the integrated xi never passes the
// barrier when the test says confined, and the orbit leaves when it says lost by a clear margin.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "srpgnc/orbit/stark.hpp"

using namespace srpgnc;

namespace {
// Scaled units: mu = 1, r ~ 1, F = 0.11 (F r^2/mu at 2 km from Bennu with the paper's plate).
constexpr double kStarkMu = 1.0, kStarkF = 0.11;
const Vec3 kAxis(1.0, 0.0, 0.0);

using StarkState = std::array<double, 6>;
StarkState starkRate(const StarkState& y) {
  const Vec3 r(y[0], y[1], y[2]);
  const Vec3 a = -kStarkMu * r / std::pow(r.norm(), 3) + kStarkF * kAxis;
  return {y[3], y[4], y[5], a.x(), a.y(), a.z()};
}
void rk4Step(StarkState& y, double h) {
  auto add = [](const StarkState& a, const StarkState& b, double s) {
    StarkState out;
    for (int i = 0; i < 6; ++i) out[i] = a[i] + s * b[i];
    return out;
  };
  const StarkState k1 = starkRate(y), k2 = starkRate(add(y, k1, h / 2)), k3 = starkRate(add(y, k2, h / 2)),
                   k4 = starkRate(add(y, k3, h));
  for (int i = 0; i < 6; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}
orbit::StarkConfinement confinementOf(const StarkState& y) {
  return orbit::starkConfinement(Vec3(y[0], y[1], y[2]), Vec3(y[3], y[4], y[5]), kStarkMu, kStarkF, kAxis);
}
//! A random bound-looking state: r in [0.6, 1.4], speed about circular.
StarkState randomStarkState(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), radius(0.6, 1.4), speed(0.6, 1.25);
  Vec3 r(u(rng), u(rng), u(rng)), v(u(rng), u(rng), u(rng));
  r = radius(rng) * r.normalized();
  v = speed(rng) * std::sqrt(kStarkMu / r.norm()) *
      (v - v.dot(r) / r.squaredNorm() * r + 0.2 * u(rng) * r).normalized();
  return {r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
}
}  // namespace

TEST(Stark, EnergyMomentumAndSeparationConstantAreConstantAlongTheFlow) {
  std::mt19937_64 rng(3);
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    StarkState y = randomStarkState(rng);
    const orbit::StarkConfinement c0 = confinementOf(y);
    for (int step = 0; step < 16000; ++step) {
      rk4Step(y, 2.5e-4);
      if (Vec3(y[0], y[1], y[2]).norm() < 0.05) break;  // a close pass: RK4's error, not the test's
      if (step % 1600 == 1599) {
        const orbit::StarkConfinement c = confinementOf(y);
        worst = std::max({worst, std::abs(c.b1 - c0.b1), std::abs(c.energy - c0.energy), std::abs(c.L - c0.L)});
      }
    }
  }
  std::printf("largest drift of E, L, b1 over 4 time units: %.2e\n", worst);
  EXPECT_LT(worst, 1e-9);
}

TEST(Stark, AtRestOnTheSaddleTheMarginIsZero) {
  const double z = std::sqrt(kStarkMu / kStarkF);
  const orbit::StarkConfinement c = orbit::starkConfinement(z * kAxis, Vec3::Zero(), kStarkMu, kStarkF, kAxis);
  EXPECT_NEAR(c.energy, -2.0 * std::sqrt(kStarkMu * kStarkF), 1e-15);
  EXPECT_NEAR(c.b1, 2.0 * kStarkMu, 1e-14);  // all of 2 mu in xi (eta = 0)
  EXPECT_NEAR(c.margin, 0.0, 1e-14);
  EXPECT_NEAR(c.xiStar, 2.0 * z, 1e-12);  // the barrier at the saddle itself
  // A little below the saddle's energy, on the body's side of it, the state is confined; a
  // little above, it is not.
  EXPECT_TRUE(orbit::starkConfinement(0.9 * z * kAxis, Vec3::Zero(), kStarkMu, kStarkF, kAxis).confined);
  EXPECT_FALSE(orbit::starkConfinement(z * kAxis, Vec3(0.0, 0.0, 0.05), kStarkMu, kStarkF, kAxis).confined);
}

TEST(Stark, NoEnergyConfinesWithoutARealDoubleRoot) {
  // Sunward on the axis moving sunward fast: b1 <= 0 (all of the separation in eta).
  const orbit::StarkConfinement c =
      orbit::starkConfinement(Vec3(-1.0, 0.0, 0.0), Vec3(-0.3, 0.0, 0.0), kStarkMu, kStarkF, kAxis);
  EXPECT_LE(c.b1, 0.0);
  EXPECT_TRUE(std::isinf(c.margin) && c.margin < 0.0);
  EXPECT_FALSE(c.confined);
}

TEST(Stark, BruteForceIntegrationAgreesWithTheVerdict) {
  std::mt19937_64 rng(11);
  int confined = 0, lost = 0, checked = 0;
  for (int k = 0; k < 300; ++k) {
    StarkState y = randomStarkState(rng);
    const orbit::StarkConfinement c = confinementOf(y);
    const double scale = std::abs(c.energy);
    if (std::isfinite(c.margin) && std::abs(c.margin) < 0.05 * scale) continue;  // near the boundary: slow to decide
    ++checked;
    double xiMax = c.xi, rMax = 0.0;
    bool close = false;
    for (int step = 0; step < 40000 && rMax < 20.0; ++step) {
      rk4Step(y, 2e-3);
      const Vec3 r(y[0], y[1], y[2]);
      if (r.norm() < 0.05) {
        close = true;  // a near collision: RK4 loses the integrals there
        break;
      }
      xiMax = std::max(xiMax, r.norm() + r.dot(kAxis));
      rMax = std::max(rMax, r.norm());
    }
    if (close) {
      --checked;
      continue;
    }
    if (c.confined) {
      ++confined;
      EXPECT_LT(xiMax, c.xiStar * 1.5) << k;  // never past the barrier (which lies near xi*)
      EXPECT_LT(rMax, 20.0) << k;
    } else {
      ++lost;
      EXPECT_GE(rMax, 20.0) << k << " margin " << c.margin;  // leaves within 80 time units
    }
  }
  std::printf("brute force: %d confined, %d lost, of %d checked\n", confined, lost, checked);
  EXPECT_GT(confined, 20);
  EXPECT_GT(lost, 20);
}
