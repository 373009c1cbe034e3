// DeadbandMonitor. Oracle: the brute-force mean of the last window of errors, recomputed from
// the whole history at every update.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "srpgnc/control/deadband.hpp"

using namespace srpgnc;

TEST(Deadband, InsideExactlyWhenTheLastOrbitsMeansAreInTheBand) {
  control::DeadbandMonitor m;
  const control::DeadbandParams band{50.0, 0.01};
  const std::size_t window = 97;
  ASSERT_TRUE(m.configure(band, window).ok());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> da, de;
  int inside = 0, outside = 0;
  for (int k = 0; k < 3000; ++k) {
    // Errors that drift through the band and out again, with orbit-period oscillations.
    const double drift = 200.0 * std::cos(k / 400.0);
    da.push_back(drift + 80.0 * std::sin(k * 2.0 * M_PI / 97.0) + 5.0 * noise(rng));
    de.push_back(drift / 4000.0 + 0.02 * std::sin(k * 2.0 * M_PI / 97.0 + 1.0) + 1e-4 * noise(rng));
    const bool got = m.update(da.back(), de.back());
    bool expected = false;
    if (da.size() >= window) {
      double sa = 0.0, se = 0.0;
      for (std::size_t j = da.size() - window; j < da.size(); ++j) {
        sa += da[j];
        se += de[j];
      }
      expected = std::abs(sa / window) < band.bandA && std::abs(se / window) < band.bandE;
    }
    ASSERT_EQ(got, expected) << "update " << k;
    (got ? inside : outside)++;
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 100);
  EXPECT_FALSE(m.update(NAN, 0.0)) << "a non-finite error is never inside";
}

TEST(Deadband, OffAndBadParameters) {
  control::DeadbandMonitor m;
  ASSERT_TRUE(m.configure({}, 10).ok());
  EXPECT_FALSE(m.enabled());
  EXPECT_FALSE(m.update(0.0, 0.0));
  EXPECT_FALSE(m.configure({50.0, 0.0}, 10).ok()) << "one band without the other";
  EXPECT_FALSE(m.configure({-1.0, 0.01}, 10).ok());
  EXPECT_FALSE(m.configure({50.0, 0.01}, 0).ok());
  EXPECT_FALSE(m.configure({50.0, 0.01}, control::DeadbandMonitor::kCapacity + 1).ok());
}
