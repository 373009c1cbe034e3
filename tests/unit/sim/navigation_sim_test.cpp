// Oracles: a brute-force visibility test on the mesh, written here (every face against the line of
// sight by its plane crossing and the edge sides, the landmark's own faces left out); the truth
// the filter estimates (its error against its own 3-sigma bounds, and the chi-square bands of the
// NEES and NIS over Monte Carlo runs, Bar-Shalom et al. 2001 §5.4); the perfect-knowledge run.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "test_support.hpp"

using namespace srpgnc;

namespace {

io::Scenario navigationScenario(double days) {
  io::Scenario sc = io::loadScenario((test::sourceDir() / "scenarios/examples/s2_navigation.yaml").string());
  sc.config.duration = days * kSecondsPerDay;
  return sc;
}

//! Does the open segment from a to b cross the triangle (p0, p1, p2)? By the plane's crossing
//! point and the three edge sides (a different construction from the library's Moller-Trumbore).
bool segmentCrosses(const Vec3& a, const Vec3& b, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const Vec3 n = (p1 - p0).cross(p2 - p0);
  const double da = n.dot(a - p0), db = n.dot(b - p0);
  if (da * db >= 0.0) return false;  // both ends on one side (or one on the plane)
  const Vec3 x = a + (da / (da - db)) * (b - a);
  const Vec3 e[3] = {p1 - p0, p2 - p1, p0 - p2};
  const Vec3 q[3] = {p0, p1, p2};
  for (int k = 0; k < 3; ++k)
    if (n.dot(e[k].cross(x - q[k])) < 0.0) return false;
  return true;
}

//! The upper bound of the two-sided 95 % band of chi-square(k)/k (Wilson-Hilferty).
double chiSquareMean(double k, double z) {
  const double c = 2.0 / (9.0 * k);
  return std::pow(1.0 - c + z * std::sqrt(c), 3.0);
}

// Under AddressSanitizer the brute-force face loop runs about 100x slower: fewer views there.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kVisibilityTrials = 16;
#else
constexpr int kVisibilityTrials = 40;
#endif

}  // namespace

TEST(NavigationTruth, ALandmarkIsSeenOnlyLitFacingInViewAndUnhidden) {
  const io::Scenario sc = navigationScenario(0.1);
  sim::TruthDynamics dynamics(sc.config);
  const sim::Navigation nav(sc.config, dynamics);
  const auto& shape = *sc.config.navigation.shape;
  const auto vertices = shape.vertices();
  const auto faces = shape.faces();
  std::mt19937_64 rng(test::testSeed());
  std::normal_distribution<double> g(0.0, 1.0);
  const double cosFov = std::cos(sc.config.navigation.camera.halfFieldOfView);
  long seen = 0, hidden = 0, dark = 0, away = 0, outside = 0, checked = 0;
  for (int trial = 0; trial < kVisibilityTrials; ++trial) {
    const Vec3 r = (700.0 + 1500.0 * std::abs(g(rng)) / 2.0) * Vec3(g(rng), g(rng), g(rng)).normalized();
    const Vec3 sun = Vec3(g(rng), g(rng), g(rng)).normalized();
    for (std::size_t k = 0; k < nav.landmarksTruth().size(); ++k) {
      const Vec3& l = nav.landmarksTruth()[k];
      const Vec3& n = nav.landmarkNormals()[k];
      const Vec3 toL = l - r;
      const double cosOff = -r.dot(toL) / (r.norm() * toL.norm());
      const double litMargin = n.dot(sun), faceMargin = n.dot(-toL.normalized());
      // Leave out the cases within rounding of a threshold.
      if (std::abs(litMargin) < 1e-9 || std::abs(faceMargin) < 1e-9 || std::abs(cosOff - cosFov) < 1e-9) continue;
      // The face loop only where it decides (lit, facing, in view): the rest are unseen anyway.
      const bool candidate = litMargin > 0.0 && faceMargin > 0.0 && cosOff >= cosFov;
      bool blocked = false;
      for (const auto& f : candidate ? faces : decltype(faces){}) {
        const Vec3 &p0 = vertices[static_cast<std::size_t>(f.v[0])], &p1 = vertices[static_cast<std::size_t>(f.v[1])],
                   &p2 = vertices[static_cast<std::size_t>(f.v[2])];
        if (p0 == l || p1 == l || p2 == l) continue;  // the landmark's own faces
        if (segmentCrosses(r, l, p0, p1, p2)) {
          blocked = true;
          break;
        }
      }
      const bool expected = litMargin > 0.0 && faceMargin > 0.0 && cosOff >= cosFov && !blocked;
      ASSERT_EQ(nav.visible(r, sun, k), expected) << "trial " << trial << " landmark " << k << " lit " << litMargin
                                                  << " facing " << faceMargin << " blocked " << blocked;
      ++checked;
      seen += expected ? 1 : 0;
      dark += litMargin <= 0.0 ? 1 : 0;
      away += litMargin > 0.0 && faceMargin <= 0.0 ? 1 : 0;
      outside += litMargin > 0.0 && faceMargin > 0.0 && cosOff < cosFov ? 1 : 0;
      hidden += litMargin > 0.0 && faceMargin > 0.0 && cosOff >= cosFov && blocked ? 1 : 0;
    }
  }
  std::printf("%ld landmark views: %ld seen, %ld dark, %ld facing away, %ld outside the view, %ld hidden\n", checked,
              seen, dark, away, outside, hidden);
  // Every rule was exercised, the ray test too (the radar shape is not convex).
  EXPECT_GT(seen, 2 * kVisibilityTrials);
  EXPECT_GT(dark, 2 * kVisibilityTrials);
  EXPECT_GT(away, kVisibilityTrials / 4);
  EXPECT_GT(outside, 0);
  EXPECT_GT(hidden, 0);
}

TEST(NavigationInTheLoop, RecoversFromALargeInitialErrorAndAWrongSrpScale) {
  // 100 m and 1 mm/s off, the SRP 20 % stronger than the spacecraft's knowledge of it: after two
  // days the estimate is within its bounds and the scale within 2 % of the truth.
  io::Scenario sc = navigationScenario(3.0);
  sc.config.truth.srpParams.sigma *= 1.2;
  sim::NavigationConfig& n = sc.config.navigation;
  n.drawInitialError = false;
  n.initialPositionError_ACH = Vec3(60.0, -60.0, 52.0);  // |dr| = 99.5 m
  n.initialVelocityError_ACH = Vec3(0.0, 1e-3, 0.0);
  n.initialSrpScale = 1.0;
  const sim::SimResult res = sim::simulate(sc.config);
  ASSERT_TRUE(res.navigationEnabled);
  const sim::NavigationStats& s = res.navigation;
  std::printf("rms %.3f m, %.2e m/s, 3-sigma coverage %.4f, SRP scale %.5f +- %.5f (truth %.5f), rejected %ld\n",
              s.rmsPositionError(), s.rmsVelocityError(), s.coverage3Sigma(), s.srpScaleEstimate, s.srpScaleSigma,
              s.srpScaleTruth, s.rejected);
  EXPECT_NEAR(s.srpScaleTruth, 1.2, 1e-12);
  EXPECT_LT(s.rmsPositionError(), 1.0);
  EXPECT_LT(s.rmsVelocityError(), 1e-4);
  EXPECT_GE(s.coverage3Sigma(), 0.99);
  EXPECT_NEAR(s.srpScaleEstimate, s.srpScaleTruth, 0.02 * s.srpScaleTruth);
  EXPECT_LT(std::abs(s.srpScaleEstimate - s.srpScaleTruth), 3.0 * s.srpScaleSigma + 1e-4);
  EXPECT_EQ(s.count(Status::kFilterDiverged), 0);
  // Every sample carries the error of the latest step, inside a few sigma once settled.
  for (const sim::Sample& x : res.samples) {
    ASSERT_TRUE(x.nav.active);
    if (x.t >= 2.0 * kSecondsPerDay) {
      for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(x.nav.dr_ACH[i]), 5.0 * x.nav.sigmaR_ACH[i]) << x.t;
    }
  }
}

TEST(NavigationInTheLoop, NeesAndNisLieInTheirChiSquareBands) {
  // N runs of S2 differing in the seed (initial error drawn from P0, measurement noise). At each
  // of the sampled steps after the first half day, the N-run mean NEES (6 states) lies in the
  // 95 % band of chi-square(6N)/N, and so does the N-run NIS of the step in the band of its
  // degrees of freedom: a consistent filter misses a band at about 5 % of the steps (asserted:
  // 10 % and 15 %, the steps being correlated in time); the NIS pooled over every run and step
  // lies in its band.
#if defined(__SANITIZE_ADDRESS__)
  constexpr int kRuns = 12;
  constexpr double kDays = 0.75;
#else
  constexpr int kRuns = 100;
  constexpr double kDays = 1.0;
#endif
  io::Scenario sc = navigationScenario(kDays);
  sc.config.navigation.settleTime = 0.5 * kSecondsPerDay;
  std::vector<double> neesSum, nisSum;  // per step, over the runs
  std::vector<long> nisDof;
  for (int run = 0; run < kRuns; ++run) {
    sc.config.navigation.seed = 1000 + static_cast<std::uint64_t>(run);
    const sim::SimResult res = sim::simulate(sc.config);
    ASSERT_TRUE(res.navigationEnabled);
    std::size_t step = 0;
    for (const sim::Sample& x : res.samples) {
      if (x.t < sc.config.navigation.settleTime || !x.nav.active) continue;
      if (neesSum.size() <= step) {
        neesSum.push_back(0.0);
        nisSum.push_back(0.0);
        nisDof.push_back(0);
      }
      neesSum[step] += x.nav.nees;
      nisSum[step] += x.nav.nis;
      nisDof[step] += x.nav.nisDof;
      ++step;
    }
  }
  const double n = kRuns;
  const double neesLo = chiSquareMean(6.0 * n, -1.96) * 6.0, neesHi = chiSquareMean(6.0 * n, 1.96) * 6.0;
  int neesOut = 0, nisOut = 0, nisSteps = 0;
  double neesMean = 0.0;
  for (std::size_t k = 0; k < neesSum.size(); ++k) {
    const double m = neesSum[k] / n;
    neesMean += m / static_cast<double>(neesSum.size());
    neesOut += (m < neesLo || m > neesHi) ? 1 : 0;
    if (nisDof[k] > 0) {
      const double dof = static_cast<double>(nisDof[k]), v = nisSum[k] / dof;
      ++nisSteps;
      const bool out = v < chiSquareMean(dof, -1.96) || v > chiSquareMean(dof, 1.96);
      nisOut += out ? 1 : 0;
    }
  }
  std::printf(
      "%d runs, %zu steps: mean NEES %.3f (band of one step [%.3f, %.3f]), outside at %d steps; NIS outside "
      "its band at %d of %d steps\n",
      kRuns, neesSum.size(), neesMean, neesLo, neesHi, neesOut, nisOut, nisSteps);
  double nisAll = 0.0, dofAll = 0.0;
  for (std::size_t k = 0; k < nisSum.size(); ++k) {
    nisAll += nisSum[k];
    dofAll += static_cast<double>(nisDof[k]);
  }
  std::printf("pooled NIS %.4f per dof over %.0f, band [%.4f, %.4f]\n", nisAll / dofAll, dofAll,
              chiSquareMean(dofAll, -1.96), chiSquareMean(dofAll, 1.96));
  ASSERT_GT(neesSum.size(), 20u);
  const double steps = static_cast<double>(neesSum.size());
  EXPECT_GT(neesMean, neesLo);
  EXPECT_LT(neesMean, neesHi);
  EXPECT_LE(neesOut, 0.10 * steps);  // 0 of 73 with 100 runs
  EXPECT_GT(nisAll / dofAll, chiSquareMean(dofAll, -1.96));
  EXPECT_LT(nisAll / dofAll, chiSquareMean(dofAll, 1.96));
  EXPECT_LE(nisOut, 0.15 * nisSteps);  // 8 of 73 with 100 runs: the 1-dof range-only steps
}
