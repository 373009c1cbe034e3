// Golden-file regression: a 2-day S2 run at fixed output times against the committed
// trajectory (tools/regen_golden.sh is the only way to change it), with per-column tolerances.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "srpgnc/io/run_outputs.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::app;

namespace {
std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}
}  // namespace

TEST(Golden, S2TwoDayTrajectoryMatchesTheCommittedOne) {
  const auto dir = test::sourceDir() / "tests/regression/golden";
  const Scenario sc = loadScenario((dir / "s2_2day.yaml").string());
  const SimulationResult r = simulate(sc);
  const auto out = std::filesystem::temp_directory_path() / "srpgnc_golden_trajectory.csv";
  writeTrajectoryCsv(out.string(), r);
  const auto golden = readCsv((dir / "s2_2day_trajectory.csv").string());
  const auto fresh = readCsv(out.string());
  ASSERT_EQ(golden.size(), fresh.size());
  ASSERT_EQ(golden[0], fresh[0]);  // same columns
  // Per-column tolerances: [m], [m/s], [-], [rad]; the run is deterministic, the tolerances
  // absorb compiler and libm differences only.
  const std::map<std::string, double> tol = {
      {"t_s", 1e-9},       {"x_ACH_m", 1e-3},   {"y_ACH_m", 1e-3},   {"z_ACH_m", 1e-3},     {"vx_ACH_mps", 1e-9},
      {"vy_ACH_mps", 1e-9}, {"vz_ACH_mps", 1e-9}, {"a_m", 1e-3},      {"e", 1e-9},           {"i_rad", 1e-9},
      {"omega_rad", 1e-8},  {"raan_rad", 1e-9},  {"alpha_rad", 1e-7}, {"beta_rad", 1e-7},   {"d_sun_m", 1.0},
      {"g0_mps2", 1e-18},   {"r_m", 1e-3}};
  for (std::size_t i = 1; i < golden.size(); ++i) {
    for (std::size_t k = 0; k < golden[0].size(); ++k) {
      const auto it = tol.find(golden[0][k]);
      if (it == tol.end()) continue;
      const double g = std::stod(golden[i][k]), f = std::stod(fresh[i][k]);
      EXPECT_NEAR(f, g, it->second) << "row " << i << " column " << golden[0][k];
    }
  }
}
