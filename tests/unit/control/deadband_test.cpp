// DeadbandMonitor. Oracle: the brute-force mean of the last window of errors, recomputed from
// the whole history at every update.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "srpgnc/control/deadband.hpp"

using namespace srpgnc;

namespace {
//! Drive a monitor configured for `updatesPerOrbit` through errors that drift through the band
//! and out again with orbit-period oscillations; every answer against the brute force: the
//! errors at every stride-th update kept, the mean of the last `window` kept ones decided at a
//! kept update, the last decision held at the others.
void checkAgainstBruteForce(std::size_t updatesPerOrbit, std::size_t expectedStride) {
  control::DeadbandMonitor m;
  const control::DeadbandParams band{50.0, 0.01};
  ASSERT_TRUE(m.configure(band, updatesPerOrbit).ok());
  ASSERT_EQ(m.stride(), expectedStride);
  const std::size_t window = m.window();
  ASSERT_LE(window, control::DeadbandMonitor::kCapacity);
  ASSERT_NEAR(static_cast<double>(window * m.stride()), static_cast<double>(updatesPerOrbit),
              0.5 * static_cast<double>(m.stride()));
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> da, de;
  int inside = 0, outside = 0;
  bool last = false;
  const double n = static_cast<double>(updatesPerOrbit);
  for (std::size_t k = 0; k < 8 * updatesPerOrbit; ++k) {
    const double x = static_cast<double>(k);
    const double drift = 200.0 * std::cos(x / (0.5 * n));
    const double a = drift + 80.0 * std::sin(x * 2.0 * M_PI / n) + 5.0 * noise(rng);
    const double e = drift / 4000.0 + 0.02 * std::sin(x * 2.0 * M_PI / n + 1.0) + 1e-4 * noise(rng);
    const bool got = m.update(a, e);
    bool expected = last;
    if (k % m.stride() == 0) {
      da.push_back(a);
      de.push_back(e);
      expected = false;
      if (da.size() >= window) {
        double sa = 0.0, se = 0.0;
        for (std::size_t j = da.size() - window; j < da.size(); ++j) {
          sa += da[j];
          se += de[j];
        }
        expected = std::abs(sa / static_cast<double>(window)) < band.bandA &&
                   std::abs(se / static_cast<double>(window)) < band.bandE;
      }
      last = expected;
    }
    ASSERT_EQ(got, expected) << "update " << k;
    (got ? inside : outside)++;
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 100);
  EXPECT_FALSE(m.update(NAN, 0.0)) << "a non-finite error is never inside";
}
}  // namespace

TEST(Deadband, InsideExactlyWhenTheLastOrbitsMeansAreInTheBand) { checkAgainstBruteForce(97, 1); }

TEST(Deadband, AnOrbitOfMoreUpdatesThanTheCapacityKeepsEveryStrideth) {
  // S2's 2 km orbit (2.94 d) at a 1 s control period: 254,000 updates per orbit.
  checkAgainstBruteForce(3 * control::DeadbandMonitor::kCapacity + 5, 4);
}

TEST(Deadband, OffAndBadParameters) {
  control::DeadbandMonitor m;
  ASSERT_TRUE(m.configure({}, 10).ok());
  EXPECT_FALSE(m.enabled());
  EXPECT_FALSE(m.update(0.0, 0.0));
  EXPECT_TRUE(m.configure({}, 1000000).ok()) << "a deadband that is off imposes nothing";
  EXPECT_FALSE(m.configure({50.0, 0.0}, 10).ok()) << "one band without the other";
  EXPECT_FALSE(m.configure({-1.0, 0.01}, 10).ok());
  EXPECT_TRUE(m.configure({50.0, 0.01}, 0).ok()) << "fewer than one update per orbit: every update is the window";
  EXPECT_EQ(m.window(), 1U);
}
