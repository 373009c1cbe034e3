#pragma once
// Helpers shared by the tests: mixed absolute/relative comparison, seeded randomness, paths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "srpgnc/core/types.hpp"

namespace srpgnc::test {

//! |actual - expected| <= abs + rel |expected|
inline ::testing::AssertionResult nearMixed(double actual, double expected, double absTol, double relTol) {
  const double err = std::abs(actual - expected);
  const double tol = absTol + relTol * std::abs(expected);
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << actual << " expected " << expected << " |err| " << err
                                       << " > tol " << tol;
}

inline ::testing::AssertionResult nearMixed(const Vec3& actual, const Vec3& expected, double absTol, double relTol) {
  const double err = (actual - expected).norm();
  const double tol = absTol + relTol * expected.norm();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual (" << actual.transpose() << ") expected (" << expected.transpose()
                                       << ") |err| " << err << " > tol " << tol;
}

//! Three draws of `dist` in this order, as a vector. Vec3(d(rng), d(rng), d(rng)) is not: the
//! order in which a function's arguments are evaluated is unspecified (GCC evaluates them right
//! to left on x86-64 and left to right on aarch64), so the same seed would test other points.
template <class Rng, class Dist>
[[nodiscard]] Vec3 drawVec3(Rng& rng, Dist& dist) {
  const double x = dist(rng);
  const double y = dist(rng);
  const double z = dist(rng);
  return Vec3(x, y, z);
}

//! Seed for randomised tests: SRPGNC_TEST_SEED if set, else a fixed default; always printed so a
//! failure can be replayed.
inline std::uint32_t testSeed() {
  std::uint32_t seed = 20250101u;
  if (const char* env = std::getenv("SRPGNC_TEST_SEED"))
    seed = static_cast<std::uint32_t>(std::strtoul(env, nullptr, 10));
  std::printf("[ seed     ] SRPGNC_TEST_SEED=%u\n", seed);
  return seed;
}

//! Repository source directory (for scenarios/ and data/).
inline std::filesystem::path sourceDir() { return SRPGNC_SOURCE_DIR; }
//! The reference folder (CMake SRPGNC_SHARED_DIR: the paper, shape data with provenance); tests that need it call GTEST_SKIP when it is absent.
inline std::filesystem::path sharedDir() { return SRPGNC_SHARED_DIR; }
inline bool sharedAvailable() { return std::filesystem::exists(sharedDir() / "DESIGN.md"); }

//! The paper's S2 scenario text with its body and field paths made absolute (so that the text
//! can be written anywhere) and `duration_day` set to `days`.
inline std::string s2ScenarioText(double days) {
  const std::filesystem::path paper = sourceDir() / "scenarios/paper";
  std::ifstream in(paper / "s2_stationkeeping_qlaw.yaml");
  std::string s((std::istreambuf_iterator<char>(in)), {});
  s.replace(s.find("duration_day: 35"), 16, "duration_day: " + std::to_string(days));
  for (const std::string rel : {"../bodies/bennu.yaml", "../../data/bennu/bennu_radar_16x16.csv"}) {
    s.replace(s.find(rel), rel.size(), (paper / rel).lexically_normal().string());
  }
  return s;
}

}  // namespace srpgnc::test

#define SRPGNC_REQUIRE_SHARED()                                                                           \
  do {                                                                                                    \
    if (!::srpgnc::test::sharedAvailable())                                                               \
      GTEST_SKIP() << "reference folder (SRPGNC_SHARED_DIR) not found at " << ::srpgnc::test::sharedDir() \
                   << " (set -DSRPGNC_SHARED_DIR=...); this test needs its reference data";               \
  } while (0)
