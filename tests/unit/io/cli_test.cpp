// Oracle: the CLI prints the same environment numbers as the library (docs/design.md §3 values), and
// maps bad input to exit code 2 with a message naming the problem.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <cstdio>
#include <string>
#include <vector>

#include "io_test_support.hpp"
#include "test_support.hpp"

namespace {
using Result = srpgnc::test::CliResult;
Result run(const std::string& args) { return srpgnc::test::runCli(args); }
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
  r = run("ephemeris --body b --epoch e --bodyy x");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("srpgnc ephemeris: The following arguments were not expected: x --bodyy"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("(srpgnc ephemeris --help for usage)"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  r = run("frobnicate");
  EXPECT_EQ(r.code, 2);
  r = run("version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("srpgnc 0.1.0"), std::string::npos);
}

TEST(Cli, DegenerateInputIsRejectedUpFrontNamingItsKey) {
  // Before: sigma 1e-308 finished with exit 0 and every controller update written as zeros. Now
  // the reader's physical bound names the key (exit 2); a non-finite state that still arises in
  // a run is a non_finite_state event (Simulate.NonFiniteControllerSignalIsAnEventNotAZero).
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
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("s2.yaml:16:20: key 'spacecraft.sigma_m2_per_kg': value '1e-308' must be in"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/summary.json"));
  fs::remove_all(dir);
}

TEST(Cli, OutputFailuresHaveTheirOwnExitCodeAndLeaveNoFinishedLookingFiles) {
  // Before: --out /dev/full and a full disk reported success (0-byte files, exit 0).
  namespace fs = std::filesystem;
  const std::string s2 = (srpgnc::test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml").string();
  Result r = run("run " + s2 + " --out /dev/full --quiet");
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("/dev/full: cannot create the output folder"), std::string::npos) << r.output;
  // A file-size limit stands in for a full disk: the write fails, exit 5, nothing named
  // trajectory.csv or summary.json is left behind, and an older run's files are gone too.
  const fs::path dir = fs::temp_directory_path() / "srpgnc_cli_full";
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << "{\"old\": true}\n";
  r = run("run " + s2 + " --out " + dir.string() + " --quiet");  // baseline without a limit works
  EXPECT_EQ(r.code, 0) << r.output;
  const std::string limited = "bash -c 'ulimit -f 64; trap \"\" XFSZ; exec " + std::string(SRPGNC_CLI) + " run " + s2 +
                              " --out " + dir.string() + " --quiet' 2>&1";
  FILE* pipe = popen(limited.c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 5) << out;
  EXPECT_NE(out.find("trajectory.csv: write failed"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  fs::remove_all(dir);
}

TEST(Cli, InterruptedRunStopsAtTheNextTickAndSaysSo) {
  // A ten-year S2 (minutes of work), signalled once its trajectory.csv temporary exists: the
  // signal always arrives during the run, on any machine, so the test never skips itself.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "srpgnc_cli_sigint";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "long.yaml") << srpgnc::test::s2ScenarioText(3650);
  const fs::path outDir = dir / "out";
  const std::string cmd = std::string(SRPGNC_CLI) + " run " + (dir / "long.yaml").string() + " --out " +
                          outDir.string() + " --quiet & pid=$!; for i in $(seq 6000); do compgen -G \"" +
                          (outDir / "trajectory.csv.*.partial").string() +
                          "\" > /dev/null && break; sleep 0.005; done; kill -INT $pid; wait $pid; echo exit=$?";
  FILE* pipe = popen(("bash -c '" + cmd + "' 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  pclose(pipe);
  EXPECT_NE(out.find("exit=130"), std::string::npos) << out;
  EXPECT_NE(out.find("interrupted by signal 2"), std::string::npos) << out;
  std::ifstream summary(dir / "out" / "summary.json");
  std::stringstream js;
  js << summary.rdbuf();
  EXPECT_NE(js.str().find("\"complete\": false"), std::string::npos) << js.str();
  EXPECT_NE(js.str().find("\"stopped\""), std::string::npos) << js.str();
  fs::remove_all(dir);
}

TEST(Cli, NumericOptionsAreRangeCheckedAndStrayArgumentsRejected) {
  // Before: --degree 1e10 was an undefined cast and --degree "" parsed as 0.
  const std::string shape = "/nonexistent.obj";
  for (const std::string v : {"1e10", "''", "16.5", "-1", "17", "nan"}) {
    const Result r =
        run("gravity-from-shape " + shape + " --degree " + v + " --mu 4 --ref-radius-m auto --out /tmp/x.csv");
    EXPECT_EQ(r.code, 2) << v << ": " << r.output;
    EXPECT_NE(r.output.find("--degree"), std::string::npos) << v << ": " << r.output;
  }
  for (const std::string v : {"0", "-4", "nan", "x"}) {
    const Result r =
        run("gravity-from-shape " + shape + " --degree 2 --mu " + v + " --ref-radius-m auto --out /tmp/x.csv");
    EXPECT_EQ(r.code, 2) << v << ": " << r.output;
    EXPECT_NE(r.output.find("--mu"), std::string::npos) << v << ": " << r.output;
  }
  for (const std::string v : {"0", "-1", "inf", "12m", "''"}) {
    const Result r =
        run("gravity-from-shape " + shape + " --degree 2 --mu 4 --ref-radius-m " + v + " --out /tmp/x.csv");
    EXPECT_EQ(r.code, 2) << v << ": " << r.output;
    EXPECT_NE(r.output.find("--ref-radius-m"), std::string::npos) << v << ": " << r.output;
  }
  for (const std::string v : {"0", "1025", "2.5"}) {
    const Result r = run("campaign /nonexistent.yaml --jobs " + v);
    EXPECT_EQ(r.code, 2) << v << ": " << r.output;
    EXPECT_NE(r.output.find("--jobs"), std::string::npos) << v << ": " << r.output;
  }
  Result r = run("version extra");
  EXPECT_EQ(r.code, 2) << r.output;
  r = run("ephemeris stray --body x --epoch y");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("not expected: stray"), std::string::npos) << r.output;
  r = run("");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("A subcommand is required"), std::string::npos) << r.output;
  const std::string obj = (std::filesystem::temp_directory_path() / "srpgnc_same.obj").string();
  std::ofstream(obj) << "v 1 0 0\n";
  r = run("gravity-from-shape " + obj + " --degree 2 --mu 4 --ref-radius-m auto --out " + obj);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("is the input shape file"), std::string::npos) << r.output;
}

const std::vector<std::string> kCommands = {"run",       "campaign",           "validate", "plot",
                                            "ephemeris", "gravity-from-shape", "version"};

TEST(Cli, EverySubcommandAnswersHelpAndValidateChecksWithoutRunning) {
  for (const std::string& command : kCommands) {
    const Result r = run(command + " --help");
    EXPECT_EQ(r.code, 0) << command;
    EXPECT_NE(r.output.find("Usage: srpgnc " + command), std::string::npos) << r.output;
    const Result top = run("--help");
    EXPECT_NE(top.output.find("  " + command + " "), std::string::npos) << "srpgnc --help lacks " << command;
  }
  EXPECT_EQ(run("--version").code, 0);
  const std::string paper = (srpgnc::test::sourceDir() / "scenarios").string();
  Result r = run("validate " + paper + "/paper/s2_stationkeeping_qlaw.yaml");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("valid scenario 's2_stationkeeping_qlaw'"), std::string::npos) << r.output;
  r = run("validate " + paper + "/examples/s2_polyhedron.yaml");  // the shipped shape, data/bennu/
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("valid scenario 's2_polyhedron'"), std::string::npos) << r.output;
  r = run("validate " + paper + "/campaigns/capture_8mmps.yaml");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("valid campaign 'capture_8mmps' (1000 cases"), std::string::npos) << r.output;
  r = run("validate " + paper + "/bodies/bennu.yaml");  // not a scenario: the missing key is named
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("missing required key"), std::string::npos) << r.output;
  r = run("plot /nonexistent_folder");
  EXPECT_EQ(r.code, 2) << r.output;
}

TEST(Cli, DocsMatchTheHelpText) {
  // docs/cli.md carries each command's help text (tools/regen_cli_doc.py writes it): it must be
  // what the executable prints today.
  std::ifstream in(srpgnc::test::sourceDir() / "docs/cli.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), {});
  std::vector<std::string> all = kCommands;
  all.insert(all.begin(), "srpgnc");
  for (const std::string& command : all) {
    const Result r = run(command == "srpgnc" ? "--help" : command + " --help");
    const std::string block = "<!-- help: " + command + " -->\n```text\n" + r.output + "```\n<!-- /help -->";
    EXPECT_NE(doc.find(block), std::string::npos) << "docs/cli.md: the help block of '" << command
                                                  << "' differs from the executable's; run tools/regen_cli_doc.py";
  }
}

// Failed writes. Oracle: the kernel's own refusal, a file-size limit of 0 (every write to a
// regular file fails with EFBIG; the CLI ignores SIGXFSZ, which would otherwise kill it with
// exit 153) and /dev/full (ENOSPC). Every subcommand that writes exits 5 naming the file and
// leaves no output and no NAME.partial behind. Before: gravity-from-shape --out /dev/full
// printed "wrote /dev/full" with exit 0 (it had renamed a regular file over the device node).
namespace {
std::vector<std::string> filesUnder(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  if (!std::filesystem::exists(dir)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(e.path().filename().string());
  }
  return out;
}
}  // namespace

TEST(Cli, EveryWritingSubcommandReportsAFailedWriteAsExit5) {
  namespace fs = std::filesystem;
  const fs::path src = srpgnc::test::sourceDir();
  const fs::path dir = fs::temp_directory_path() / "srpgnc_cli_write_failure";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string shape = (src / "data/bennu/101955bennu_nolan2013.tab").string();
  // A run folder to plot, written without the limit.
  ASSERT_EQ(run("run --out " + (dir / "plotme").string() + " --quiet").code, 0);
  const std::vector<std::string> before = filesUnder(dir / "plotme");
  fs::create_directories(dir / "g");
  for (const srpgnc::test::WritingCommand& c : srpgnc::test::writingCommands(dir)) {
    const srpgnc::test::CliResult r =
        srpgnc::test::runProgram("bash", "-c 'ulimit -f 0; exec " + std::string(SRPGNC_CLI) + " " + c.args + "'");
    EXPECT_EQ(r.code, 5) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find("srpgnc: output error: "), std::string::npos) << c.name << ": " << r.output;
    std::vector<std::string> left = filesUnder(c.folder);
    if (std::string(c.name) == "plot") {
      EXPECT_EQ(left, before) << "plot: a picture or a partial file was left";
    } else if (std::string(c.name) == "campaign") {
      // The journal (the resumable record, docs/campaigns.md) may stay; nothing else.
      for (const std::string& f : left) EXPECT_EQ(f, "cases.partial.csv") << c.name;
    } else {
      EXPECT_TRUE(left.empty()) << c.name << ": left " << (left.empty() ? "" : left.front());
    }
  }
  const Result full = run("gravity-from-shape " + shape + " --degree 4 --mu 4 --ref-radius-m auto --out /dev/full");
  EXPECT_EQ(full.code, 5) << full.output;
  EXPECT_NE(full.output.find("/dev/full: write failed (No space left on device)"), std::string::npos) << full.output;
  EXPECT_TRUE(fs::is_character_file("/dev/full")) << "the device node must survive";
  fs::remove_all(dir);
}

// validate makes every check run makes. Oracle: run itself. S2 at a 60 s control period (the
// paper's sensitivity setting) was "valid" for validate and refused by run ("controller.deadband
// needs 1 to 4096 control updates per orbit", with no deadband configured); a deadband that is
// off now imposes nothing, and one that is on keeps every stride-th update of a long orbit.
TEST(Cli, ValidateAndRunAgreeOnAShortControlPeriod) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "srpgnc_cli_validate_run";
  fs::create_directories(dir);
  std::string text = srpgnc::test::s2ScenarioText(0.5);
  text.replace(text.find("control_period_s: 300"), 21, "control_period_s: 60");
  for (const bool deadband : {false, true}) {
    std::string scenario = text;
    if (deadband) scenario.insert(scenario.find("  element_origin: centre"), "  deadband: {a_m: 50, e: 0.01}\n");
    std::ofstream(dir / "s2_60s.yaml") << scenario;
    const Result v = run("validate " + (dir / "s2_60s.yaml").string());
    const Result r = run("run " + (dir / "s2_60s.yaml").string() + " --out " + (dir / "out").string() + " --quiet");
    EXPECT_EQ(v.code, 0) << (deadband ? "deadband on: " : "deadband off: ") << v.output;
    EXPECT_EQ(r.code, 0) << (deadband ? "deadband on: " : "deadband off: ") << r.output;
  }
  fs::remove_all(dir);
}
