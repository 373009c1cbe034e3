// Inputs that used to hang, stream for ever or corrupt a campaign, each through the real
// executable. Oracles: the process's exit code and first error line (docs/reliability.md: 2 for
// bad input, naming the file), a bound on its wall time enforced by `timeout` (a hang is exit
// 137 after SIGKILL, never a wait), and for the journal an uninterrupted run of the same campaign (identical
// cases.csv but for the wall-time column).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "srpgnc/io/campaign.hpp"
#include "io_test_support.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {
using Result = srpgnc::test::CliResult;
//! The CLI with `args`, killed after 60 s (exit 137: a hang).
Result cli(const std::string& args) { return srpgnc::test::runCli(args, 60); }
std::string readText(const fs::path& p) { return srpgnc::test::fileText(p); }
fs::path scratch(const std::string& name) { return srpgnc::test::scratchDir("robust_" + name); }
std::string s2Text(double days) { return srpgnc::test::s2ScenarioText(days); }
void replaceOnce(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}
//! Nine nested anchors of nine aliases: 9^9 nodes to a reader that walks the aliases.
std::string billionLaughs() {
  std::string y = "  l0: &l0 [x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k < 9; ++k) {
    y += "  l" + std::to_string(k) + ": &l" + std::to_string(k) + " [";
    for (int j = 0; j < 9; ++j) y += std::string(j ? ", " : "") + "*l" + std::to_string(k - 1);
    y += "]\n";
  }
  return y;
}
}  // namespace

TEST(InputRobustness, AnchorsAndAliasesAreRefusedNamingTheLine) {
  const fs::path dir = scratch("laughs");
  // In a body file's free-text provenance block, and in a scenario key.
  const fs::path bodies = srpgnc::test::sourceDir() / "scenarios/bodies";
  std::string body = readText(bodies / "bennu.yaml");
  const std::size_t at = body.find("provenance: >");
  ASSERT_NE(at, std::string::npos);
  body = body.substr(0, at) + "provenance:\n" + billionLaughs();  // the free-text block as a map of aliases
  std::ofstream(dir / "body.yaml") << body;
  std::string scenario = s2Text(0.1);
  replaceOnce(scenario, "body: " + (bodies / "bennu.yaml").lexically_normal().string(),
              "body: " + (dir / "body.yaml").string());
  std::ofstream(dir / "laughs_body.yaml") << scenario;
  const Result r = cli("run " + (dir / "laughs_body.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "body.yaml").string() + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("anchor"), std::string::npos) << r.output;

  std::string keyed = s2Text(0.1);
  replaceOnce(keyed, "  rho: 0.5", "  rho: &r 0.5\n  s_probe: *r");
  std::ofstream(dir / "alias_key.yaml") << keyed;
  const Result k = cli("validate " + (dir / "alias_key.yaml").string());
  EXPECT_EQ(k.code, 2) << k.output;
  EXPECT_NE(k.output.find("alias_key.yaml:"), std::string::npos) << k.output;
  // validate of a campaign without `cases` (or `base`) names the missing key, not a scenario's.
  std::ofstream(dir / "base_ok.yaml") << s2Text(0.1);
  std::ofstream(dir / "no_cases.yaml") << "name: c\nbase: " << (dir / "base_ok.yaml").string() << "\nseed: 1\n";
  const Result c = cli("validate " + (dir / "no_cases.yaml").string());
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_NE(c.output.find("missing required key 'cases'"), std::string::npos) << c.output;
  fs::remove_all(dir);
}

TEST(InputRobustness, SpecialAndHugeFilesAreRefusedBeforeTheyAreRead) {
  const fs::path dir = scratch("special");
  ASSERT_EQ(mkfifo((dir / "fifo.yaml").c_str(), 0600), 0);  // no writer: open() would block for ever
  { std::ofstream sparse(dir / "huge.csv"); }
  fs::resize_file(dir / "huge.csv", std::uintmax_t{8} << 30);  // 8 GiB, sparse: no disk used
  fs::create_directory_symlink(dir / "loop_b", dir / "loop_a");
  fs::create_directory_symlink(dir / "loop_a", dir / "loop_b");
  const std::string loop = (dir / "loop_a" / "x.yaml").string();
  const std::string longName = (dir / std::string(300, 'n')).string();

  std::string hugeField = s2Text(0.1);
  const std::string field =
      (srpgnc::test::sourceDir() / "data/bennu/bennu_radar_16x16.csv").lexically_normal().string();
  replaceOnce(hugeField, "file: " + field, "file: " + (dir / "huge.csv").string());
  std::ofstream(dir / "huge_field.yaml") << hugeField;
  std::string loopBody = s2Text(0.1);
  replaceOnce(loopBody,
              "body: " + (srpgnc::test::sourceDir() / "scenarios/bodies/bennu.yaml").lexically_normal().string(),
              "body: " + loop);
  std::ofstream(dir / "loop_body.yaml") << loopBody;

  struct Case {
    std::string args, expected;
  };
  const std::string out = " --out " + (dir / "out").string();
  const Case cases[] = {
      {"run /dev/zero" + out, "/dev/zero: is a character device"},
      {"run " + (dir / "fifo.yaml").string() + out, "fifo.yaml: is a FIFO"},
      {"campaign " + (dir / "fifo.yaml").string() + out, "fifo.yaml: is a FIFO"},
      {"validate " + (dir / "fifo.yaml").string(), "fifo.yaml: is a FIFO"},
      {"run " + dir.string() + out, "is a directory"},
      {"run " + (dir / "huge_field.yaml").string() + out, "huge.csv: 8589934592 bytes, more than"},
      {"gravity-from-shape /dev/zero --degree 2 --mu 4 --ref-radius-m auto --out " + (dir / "g.csv").string(),
       "/dev/zero: is a character device"},
      {"gravity-from-shape " + (dir / "huge.csv").string() + " --degree 2 --mu 4 --ref-radius-m auto --out " +
           (dir / "g.csv").string(),
       "8589934592 bytes"},
      {"run " + loop + out, "Too many levels of symbolic links"},
      {"run " + (dir / "loop_body.yaml").string() + out, "Too many levels of symbolic links"},
      {"run " + longName + out, "File name too long"},
      {"run ''" + out, "the path is empty"},
  };
  for (const Case& c : cases) {
    const Result r = cli(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
  fs::remove_all(dir);
}

TEST(InputRobustness, SeedsAreIntegers) {
  const fs::path dir = scratch("seed");
  std::ofstream(dir / "base.yaml") << s2Text(0.05);
  const auto campaign = [&](const std::string& seed) {
    std::ofstream(dir / "c.yaml")
        << "name: seeds\nbase: base.yaml\ncases: 1\nseed: " << seed
        << "\ndispersions:\n  insertion:\n    dv_magnitude_mmps: {distribution: fixed, value: 5}\n";
    return cli("validate " + (dir / "c.yaml").string());
  };
  for (const std::string bad : {"7.9", "-1", "1e3", "18446744073709551616", "x"}) {
    const Result r = campaign(bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("key 'seed'"), std::string::npos) << r.output;
  }
  EXPECT_EQ(campaign("18446744073709551615").code, 0) << "2^64 - 1 is a seed";
  EXPECT_EQ(campaign("7").code, 0);
  std::string withErrors = s2Text(0.05) + "errors:\n  seed: 7.9\n";
  std::ofstream(dir / "errors_seed.yaml") << withErrors;
  const Result e = cli("validate " + (dir / "errors_seed.yaml").string());
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("errors.seed"), std::string::npos) << e.output;
  fs::remove_all(dir);
}

TEST(InputRobustness, ADamagedJournalIsNeverCopied) {
  const fs::path dir = scratch("journal");
  std::ofstream(dir / "base.yaml") << s2Text(0.5);
  std::ofstream(dir / "c.yaml")
      << "name: j\nbase: base.yaml\ncases: 30\nseed: 3\ndispersions:\n  insertion:\n"
         "    dv_magnitude_mmps: {distribution: uniform, lo: 2, hi: 9}\n    direction: isotropic\n";
  const std::string run = "campaign " + (dir / "c.yaml").string() + " --quiet --jobs 2 --out ";
  ASSERT_EQ(cli(run + (dir / "whole").string()).code, 0);
  const std::vector<std::string> whole = srpgnc::test::casesWithoutWall(dir / "whole/cases.csv");
  // A journal as a kill leaves it: the header lines and the first 20 rows with their checksums.
  const srpgnc::io::CampaignSpec spec = srpgnc::io::loadCampaign((dir / "c.yaml").string());
  std::istringstream rows(readText(dir / "whole/cases.csv"));
  std::string header, line;
  std::getline(rows, header);
  std::vector<std::string> lines;
  while (std::getline(rows, line)) lines.push_back(srpgnc::io::journalLine(line));
  ASSERT_EQ(lines.size(), 30U);
  const auto damage = [](std::string l, const std::string& from, const std::string& to) {
    const std::size_t at = l.find(from);
    return at == std::string::npos ? l : l.replace(at, from.size(), to);
  };
  std::string journal = srpgnc::io::journalHeader(spec) + header + "\n";
  for (int k = 0; k < 20; ++k) journal += lines[static_cast<std::size_t>(k)];
  journal = damage(journal, "converged", "convergef");  // a flipped outcome
  std::string nanRow = lines[5];
  nanRow.replace(nanRow.find(",", nanRow.find("converged")) + 1, 3, "nan");  // a number turned to nan
  journal = damage(journal, lines[5], nanRow);
  journal += lines[7];                                   // a duplicated line
  journal += lines[20].substr(0, lines[20].size() / 2);  // a line cut by the kill
  fs::create_directories(dir / "resumed");
  std::ofstream(dir / "resumed/cases.partial.csv") << journal;
  const Result r = cli(run + (dir / "resumed").string() + " --resume");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("damaged or cut journal line"), std::string::npos) << r.output;
  EXPECT_EQ(srpgnc::test::casesWithoutWall(dir / "resumed/cases.csv"), whole) << "a damaged row reached cases.csv";
  // The campaign changed since the journal was written: refused, naming what changed.
  std::ofstream(dir / "resumed/cases.partial.csv") << srpgnc::io::journalHeader(spec) << header << "\n" << lines[0];
  std::ofstream(dir / "c.yaml", std::ios::app) << "keep_trajectories: none\n";
  const Result changed = cli(run + (dir / "resumed").string() + " --resume");
  EXPECT_EQ(changed.code, 2) << changed.output;
  EXPECT_NE(changed.output.find("changed: campaign"), std::string::npos) << changed.output;
  std::ofstream(dir / "base.yaml", std::ios::app) << "# an edit\n";
  const Result base = cli(run + (dir / "resumed").string() + " --resume");
  EXPECT_NE(base.output.find("campaign, base"), std::string::npos) << base.output;
  fs::remove_all(dir);
}

TEST(InputRobustness, CampaignJsonEchoesTheBytesTheCasesWereBuiltFrom) {
  const fs::path dir = scratch("echo");
  std::ofstream(dir / "base.yaml") << s2Text(0.05);
  const std::string text =
      "name: echo\nbase: base.yaml\ncases: 1\nseed: 1\ndispersions:\n  insertion:\n"
      "    dv_magnitude_mmps: {distribution: fixed, value: 5}\n";
  std::ofstream(dir / "c.yaml") << text;
  const srpgnc::io::CampaignSpec spec = srpgnc::io::loadCampaign((dir / "c.yaml").string());
  std::ofstream(dir / "c.yaml") << "# edited while the campaign ran\n";
  const std::string json = srpgnc::io::campaignJson(spec, {}, 1.0, 1);
  std::string escaped = text;
  for (std::size_t at = 0; (at = escaped.find('\n', at)) != std::string::npos; at += 2) escaped.replace(at, 1, "\\n");
  EXPECT_NE(json.find(escaped), std::string::npos) << json;
  EXPECT_EQ(json.find("edited while"), std::string::npos);
  fs::remove_all(dir);
}

// Settings that were accepted and silently did something else. Oracle: the key named in the
// error (docs: scenarios/README.md).
TEST(InputRobustness, SettingsThatCannotMeanWhatTheySayAreErrors) {
  const fs::path dir = scratch("silent");
  struct Case {
    std::string from, to, key;
  };
  const Case cases[] = {
      // 5e-324 deg/s underflowed to 0 rad/s: an instantaneous slew.
      {"  alpha_max_deg: 15", "  alpha_max_deg: 15\n  max_slew_rate_deg_s: 5e-324", "max_slew_rate_deg_s"},
      // The guard steers: without a controller it would fly anyway.
      {"  type: qlaw", "  type: none\n  escape_guard_apoapsis_km: 3.5", "escape_guard_apoapsis_km"},
  };
  for (const Case& c : cases) {
    std::string text = s2Text(0.1);
    replaceOnce(text, c.from, c.to);
    std::ofstream(dir / "s.yaml") << text;
    const Result v = cli("validate " + (dir / "s.yaml").string());
    EXPECT_EQ(v.code, 2) << c.key << ": " << v.output;
    EXPECT_NE(v.output.find(c.key), std::string::npos) << v.output;
  }
  std::string slow = s2Text(0.1);
  replaceOnce(slow, "  alpha_max_deg: 15", "  alpha_max_deg: 15\n  max_slew_rate_deg_s: 1e-4");
  std::ofstream(dir / "s.yaml") << slow;
  EXPECT_EQ(cli("validate " + (dir / "s.yaml").string()).code, 0) << "a slow but real limit is accepted";
  fs::remove_all(dir);
}

// An output error during a campaign. Oracle: the exit code and the journal. A kept trajectory
// that cannot be written (trajectories/ is a file here, so no case's file can be created) was
// turned into a numerical_failure row per case with exit 0; now the campaign stops at the first
// output error with exit 5 naming the path, and no row in the journal says numerical_failure.
TEST(InputRobustness, AnOutputErrorStopsTheCampaignAndChangesNoOutcome) {
  const fs::path dir = scratch("keep");
  std::ofstream(dir / "base.yaml") << s2Text(0.05);
  std::ofstream(dir / "c.yaml")
      << "name: k\nbase: base.yaml\ncases: 40\nseed: 3\nkeep_trajectories: all\ndispersions:\n"
         "  insertion:\n    dv_magnitude_mmps: {distribution: uniform, lo: 2, hi: 9}\n    direction: isotropic\n";
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "trajectories") << "a file where the folder should be\n";
  const Result r = cli("campaign " + (dir / "c.yaml").string() + " --quiet --jobs 2 --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 5) << r.output;
  EXPECT_NE(r.output.find("output error: " + (dir / "out" / "trajectories").string()), std::string::npos) << r.output;
  EXPECT_EQ(readText(dir / "out" / "cases.partial.csv").find("numerical_failure"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out" / "cases.csv"));
  fs::remove_all(dir);
}

// Draws. Oracle: the reader's own bounds. A sigma far wider than its key's interval is refused
// where it is read; a draw that still makes an invalid scenario (a normal mu_scale below 0) is
// an invalid_draw row naming the key, counted apart from numerical failures (it was a
// numerical_failure row).
TEST(InputRobustness, InvalidDrawsAreTheirOwnOutcome) {
  const fs::path dir = scratch("draws");
  std::ofstream(dir / "base.yaml") << s2Text(0.05);
  const auto campaign = [&](const std::string& sigma) {
    std::ofstream(dir / "c.yaml") << "name: d\nbase: base.yaml\ncases: 40\nseed: 5\ndispersions:\n  truth:\n"
                                     "    mu_scale: {distribution: normal, mean: 1, sigma: "
                                  << sigma << "}\n";
  };
  campaign("1e9");
  const Result wide = cli("validate " + (dir / "c.yaml").string());
  EXPECT_EQ(wide.code, 2) << wide.output;
  EXPECT_NE(wide.output.find("sigma"), std::string::npos) << wide.output;
  campaign("1.0");  // about 16 % of the draws below 0
  const Result r = cli("campaign " + (dir / "c.yaml").string() + " --quiet --jobs 2 --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string cases = readText(dir / "out" / "cases.csv");
  EXPECT_NE(cases.find("invalid_draw"), std::string::npos) << cases;
  EXPECT_EQ(cases.find("numerical_failure"), std::string::npos) << cases;
  const std::string json = readText(dir / "out" / "campaign.json");
  EXPECT_NE(json.find("\"invalid_draw\""), std::string::npos) << json;
  fs::remove_all(dir);
}

// Where a campaign's bad value was written. Oracle: the line numbers of the files the test
// writes. The merged base and overrides are a copy without positions: errors were reported at
// 1:1 of the base file, also for a value written in the campaign's overrides.
TEST(InputRobustness, ErrorsOfABaseOrAnOverrideNameTheirOwnFileAndLine) {
  const fs::path dir = scratch("marks");
  std::string base = s2Text(0.05);
  replaceOnce(base, "  rho: 0.5", "  rho: 1.5");
  std::ofstream(dir / "bad_base.yaml") << base;
  std::size_t baseLine = 1;
  for (std::size_t at = 0; (at = base.find('\n', at)) != std::string::npos && at < base.find("  rho: 1.5"); ++at)
    ++baseLine;
  std::ofstream(dir / "good_base.yaml") << s2Text(0.05);
  const std::string dispersions =
      "dispersions:\n  insertion:\n    dv_magnitude_mmps: {distribution: fixed, value: 5}\n";
  std::ofstream(dir / "c1.yaml") << "name: m\nbase: bad_base.yaml\ncases: 1\nseed: 1\n" << dispersions;
  std::ofstream(dir / "c2.yaml")
      << "name: m\nbase: good_base.yaml\ncases: 1\nseed: 1\noverrides:\n  spacecraft:\n    rho: 2.0\n"
      << dispersions;
  const Result b = cli("validate " + (dir / "c1.yaml").string());
  EXPECT_EQ(b.code, 2) << b.output;
  EXPECT_NE(b.output.find((dir / "bad_base.yaml").string() + ":" + std::to_string(baseLine) + ":"), std::string::npos)
      << "line " << baseLine << ": " << b.output;
  const Result o = cli("validate " + (dir / "c2.yaml").string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find((dir / "c2.yaml").string() + ":7:"), std::string::npos)
      << o.output;  // "    rho: 2.0" is line 7
  EXPECT_NE(o.output.find("overrides.spacecraft.rho"), std::string::npos) << o.output;
  fs::remove_all(dir);
}
