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
using namespace srpgnc::io;
using namespace srpgnc::sim;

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
  const auto out = std::filesystem::temp_directory_path() / "srpgnc_golden_trajectory.csv";
  TrajectoryCsvWriter writer(out.string());
  const SimResult r = simulate(sc.config, writer);
  writer.close();
  ASSERT_FALSE(r.failed());
  const auto golden = readCsv((dir / "s2_2day_trajectory.csv").string());
  const auto fresh = readCsv(out.string());
  ASSERT_EQ(golden.size(), fresh.size());
  ASSERT_EQ(golden[0], fresh[0]);  // same columns
  // Per-column tolerances: [m], [m/s], [-], [rad]; the run is deterministic, the tolerances
  // absorb compiler and libm differences only. Every column has one: a column without a
  // tolerance fails the test. V, chi and vdot_control are the controller's own signals (V spans
  // 1e9..1e12 here, so relative), elements_status is text and must match exactly.
  const std::map<std::string, double> absTol = {
      {"t_s", 1e-9},        {"x_ACH_m", 1e-3},    {"y_ACH_m", 1e-3},   {"z_ACH_m", 1e-3},   {"vx_ACH_mps", 1e-9},
      {"vy_ACH_mps", 1e-9}, {"vz_ACH_mps", 1e-9}, {"a_m", 1e-3},       {"e", 1e-9},         {"i_rad", 1e-9},
      {"omega_rad", 1e-8},  {"raan_rad", 1e-9},   {"alpha_rad", 1e-7}, {"beta_rad", 1e-7},  {"d_sun_m", 1.0},
      {"g0_mps2", 1e-18},   {"t_day", 1e-12},     {"f_rad", 1e-8},     {"r_m", 1e-3},       {"energy_m2ps2", 1e-12},
      {"a_ref_m", 1e-3},    {"e_ref", 1e-9},      {"i_ref_rad", 1e-9}, {"omega_ref_rad", 1e-8}, {"raan_ref_rad", 1e-9},
      {"alpha_actual_rad", 1e-7}, {"beta_actual_rad", 1e-7}};
  const auto isText = [](const std::string& c) { return c == "elements_status" || c == "control_mode"; };
  const std::map<std::string, double> relTol = {{"V", 1e-6}, {"chi_x", 1e-6}, {"chi_y", 1e-6}, {"chi_z", 1e-6},
                                                {"vdot_control", 1e-6}};
  for (const std::string& column : golden[0]) {
    EXPECT_TRUE(absTol.count(column) + relTol.count(column) == 1 || isText(column))
        << "column " << column << " has no tolerance";
  }
  // Relative columns are compared against the column's largest magnitude (chi has components
  // that are rounding noise next to the others).
  std::vector<double> colMax(golden[0].size(), 0.0);
  for (std::size_t i = 1; i < golden.size(); ++i) {
    for (std::size_t k = 0; k < golden[0].size(); ++k)
      if (!isText(golden[0][k])) colMax[k] = std::max(colMax[k], std::abs(std::stod(golden[i][k])));
  }
  for (std::size_t i = 1; i < golden.size(); ++i) {
    ASSERT_EQ(golden[i].size(), golden[0].size());
    ASSERT_EQ(fresh[i].size(), golden[0].size());
    for (std::size_t k = 0; k < golden[0].size(); ++k) {
      const std::string& column = golden[0][k];
      if (isText(column)) {
        EXPECT_EQ(fresh[i][k], golden[i][k]) << "row " << i;
        continue;
      }
      const double g = std::stod(golden[i][k]), f = std::stod(fresh[i][k]);
      if (const auto a = absTol.find(column); a != absTol.end()) {
        EXPECT_NEAR(f, g, a->second) << "row " << i << " column " << column;
      } else if (const auto rt = relTol.find(column); rt != relTol.end()) {
        EXPECT_NEAR(f, g, rt->second * colMax[k]) << "row " << i << " column " << column;
      }
    }
  }
}
