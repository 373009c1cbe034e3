// Oracle: the CLI prints the same environment numbers as the library (DESIGN.md §3 values), and
// maps bad input to exit code 2 with a message naming the problem.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <cstdio>
#include <string>

#include "test_support.hpp"

namespace {
struct Result {
  int code;
  std::string output;
};
Result run(const std::string& args) {
  const std::string cmd = std::string(SRPGNC_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}
}  // namespace

TEST(Cli, EphemerisPrintsBennuEnvironment) {
  const std::string body = (srpgnc::test::sourceDir() / "scenarios/bodies/bennu.yaml").string();
  const Result r = run("ephemeris --body " + body + " --epoch '2025-01-01T00:00:00 TDB'");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("= 0.8971"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("g0                7.65"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("x_ACH"), std::string::npos) << r.output;
}

TEST(Cli, BadInputExitsWithCode2) {
  Result r = run("ephemeris --body /nonexistent.yaml --epoch '2025-01-01T00:00:00 TDB'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/nonexistent.yaml: cannot open file"), std::string::npos) << r.output;
  r = run("ephemeris --bodyy x");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown option '--bodyy'"), std::string::npos) << r.output;
  r = run("frobnicate");
  EXPECT_EQ(r.code, 2);
  r = run("version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("srpgnc 0.1.0"), std::string::npos);
}

TEST(Cli, NonFiniteRunExitsWithCode3AndWritesOnlyFiniteNumbers) {
  // Before: sigma 1e-308 finished with exit 0 and every controller update written as zeros.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "srpgnc_cli_nonfinite";
  fs::create_directories(dir);
  std::ifstream in(srpgnc::test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.replace(s.find("0.013513513513513514"), 20, "1e-308");
  const std::string paper = (srpgnc::test::sourceDir() / "scenarios/paper").string();
  for (const std::string rel : {"../bodies/bennu.yaml", "../../data/bennu/bennu_radar_16x16.csv"}) {
    s.replace(s.find(rel), rel.size(), paper + "/" + rel);
  }
  std::ofstream(dir / "s2.yaml") << s;
  const Result r = run("run " + (dir / "s2.yaml").string() + " --out " + (dir / "out").string() + " --quiet");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("non_finite_state"), std::string::npos) << r.output;
  std::ifstream csv(dir / "out/trajectory.csv");
  std::string line;
  std::getline(csv, line);  // header
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
    EXPECT_EQ(line.find("inf"), std::string::npos) << line;
  }
  std::ifstream summary(dir / "out/summary.json");
  std::stringstream js;
  js << summary.rdbuf();
  EXPECT_NE(js.str().find("\"non_finite_state\""), std::string::npos);
  fs::remove_all(dir);
}
