// Oracle: the CLI prints the same environment numbers as the library (DESIGN.md §3 values), and
// maps bad input to exit code 2 with a message naming the problem.
#include <gtest/gtest.h>

#include <array>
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
