// Golden-file regression: a 2-day S2 run at fixed output times against the committed
// trajectory (tools/regen_golden.sh is the only way to change it), with per-column tolerances.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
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
  // Per-column tolerances from the column table (io::trajectoryColumnTable(): [m], [m/s], [-],
  // [rad]); the run is deterministic, the tolerances absorb compiler and libm differences only.
  // Every number column has exactly one: absolute, or relative to the column's largest magnitude
  // for the controller's own signals (V spans 1e9..1e12 here; chi has components that are
  // rounding noise next to the others). Text columns must match exactly.
  std::map<std::string, double> absTol, relTol;
  std::set<std::string> textColumns;
  for (const TrajectoryColumn& c : trajectoryColumnTable()) {
    if (c.value == nullptr) {
      textColumns.insert(std::string(c.name));
      continue;
    }
    EXPECT_TRUE((c.goldenAbs > 0.0) != (c.goldenRel > 0.0)) << "column " << c.name << " needs one tolerance";
    (c.goldenAbs > 0.0 ? absTol : relTol)[std::string(c.name)] = c.goldenAbs > 0.0 ? c.goldenAbs : c.goldenRel;
  }
  const auto isText = [&](const std::string& c) { return textColumns.count(c) != 0; };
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
