// Oracles: the samplers against their distributions (Kolmogorov-Smirnov for isotropic
// directions: cos(theta) and azimuth uniform; moments of the normal and uniform draws);
// determinism (a draw depends on (seed, K) only); a case against `srpgnc run` of its exported
// scenario (bit for bit); the campaign's files for --jobs 1 and 2, and after a kill and
// --resume, against an uninterrupted run (identical but for the wall-time column); Wilson
// intervals against their closed form at known points.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "srpgnc/io/campaign.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/run_outputs.hpp"
#include "io_test_support.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::io;
namespace fs = std::filesystem;

namespace {
//! Largest |F_n(x) - F(x)| for samples of a distribution with CDF F.
template <class Cdf>
double ksStatistic(std::vector<double> x, Cdf cdf) {
  std::sort(x.begin(), x.end());
  double d = 0.0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, std::abs(f - static_cast<double>(i) / n), std::abs(static_cast<double>(i + 1) / n - f)});
  }
  return d;
}

//! A short S2 (2 days unless told) and a campaign over it, in a fresh folder.
fs::path makeCampaign(const std::string& name, long cases, const std::string& extraDispersions = "", int days = 2) {
  const fs::path dir = fs::temp_directory_path() / ("srpgnc_campaign_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "base.yaml") << test::s2ScenarioText(days);
  std::ofstream(dir / "campaign.yaml")
      << "name: " << name << "\nbase: base.yaml\ncases: " << cases
      << "\nseed: 7\ndispersions:\n  insertion:\n    dv_magnitude_mmps: {distribution: uniform, lo: 4, hi: 12}\n"
         "    direction: isotropic\n    position_sigma_m: 2.0\n"
      << extraDispersions;
  return dir;
}

int sh(const std::string& cmd) { return WEXITSTATUS(std::system(cmd.c_str())); }

// Under AddressSanitizer a case runs about 20x slower: the kill tests need fewer cases to be
// killed part-way (their oracle, the uninterrupted run, is the same either way), and 1-day cases.
#if defined(__SANITIZE_ADDRESS__)
constexpr long kKilledCampaignCases = 60;
#else
constexpr long kKilledCampaignCases = 400;
#endif

}  // namespace

TEST(CampaignSampling, IsotropicDirectionsAreUniformOnTheSphere) {
  // KS at 1 % for n = 20000: critical value 1.63/sqrt(n) = 0.0115.
  std::vector<double> cosTheta, azimuth;
  for (long k = 0; k < 20000; ++k) {
    CaseRng rng(3, k);
    const Vec3 d = rng.isotropic();
    ASSERT_NEAR(d.norm(), 1.0, 1e-15);
    cosTheta.push_back(d.z());
    azimuth.push_back(std::atan2(d.y(), d.x()));
  }
  EXPECT_LT(ksStatistic(cosTheta, [](double z) { return 0.5 * (z + 1.0); }), 0.0115);
  EXPECT_LT(ksStatistic(azimuth, [](double a) { return (a + kPi) / kTwoPi; }), 0.0115);
}

TEST(CampaignSampling, MomentsAndDeterminism) {
  double sum = 0.0, sum2 = 0.0, usum = 0.0, usum2 = 0.0;
  const long n = 200000;
  Distribution normal{Distribution::Kind::kNormal, 2.0, 0.5, 0.0, 0.0};
  Distribution uniform{Distribution::Kind::kUniform, 0.0, 0.0, 4.0, 12.0};
  for (long k = 0; k < n; ++k) {
    CaseRng rng(11, k);
    const double x = normal.draw(rng), u = uniform.draw(rng);
    sum += x;
    sum2 += x * x;
    usum += u;
    usum2 += u * u;
  }
  const double nn = static_cast<double>(n);
  // Standard errors: sigma/sqrt(n) = 1.1e-3 for the mean; the bounds are 4 of them.
  EXPECT_NEAR(sum / nn, 2.0, 4.5e-3);
  EXPECT_NEAR(sum2 / nn - (sum / nn) * (sum / nn), 0.25, 4.0e-3);
  EXPECT_NEAR(usum / nn, 8.0, 0.03);
  EXPECT_NEAR(usum2 / nn - (usum / nn) * (usum / nn), 64.0 / 12.0, 0.06);
  CaseRng a(5, 42), b(5, 42), c(5, 43);
  EXPECT_EQ(a.next(), b.next());
  EXPECT_NE(CaseRng(5, 42).next(), c.next());
}

TEST(CampaignSampling, WilsonIntervalClosedForm) {
  double lo = 0.0, hi = 0.0;
  wilsonInterval(0, 20, lo, hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 0.16112515805281938, 1e-15);  // z^2/(n + z^2) for k = 0
  wilsonInterval(35, 40, lo, hi);               // by hand: centre 0.84215, half-width 0.10326
  EXPECT_NEAR(lo, 0.73889, 2e-5);
  EXPECT_NEAR(hi, 0.94541, 2e-5);
}

TEST(Campaign, ExportedCaseReproducesTheCaseBitForBit) {
  const fs::path dir = makeCampaign("export", 4,
                                    "  navigation: {position_sigma_m: 1.0, velocity_sigma_mps: 1.0e-4}\n"
                                    "  pointing: {sigma_deg: 0.5, bias_sigma_deg: 0.1}\n"
                                    "  truth: {sigma_scale: {distribution: normal, sigma: 0.02}}\n");
  const CampaignSpec spec = loadCampaign((dir / "campaign.yaml").string());
  ScenarioFiles files;
  const auto text = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  for (long k : {0L, 3L}) {
    const fs::path fromCampaign = dir / ("campaign_" + std::to_string(k) + ".csv");
    const CaseResult r = runCase(spec, k, files, fromCampaign.string());
    const std::string path = (dir / ("case_" + std::to_string(k) + ".yaml")).string();
    std::ofstream(path) << caseScenarioText(spec, k);
    const Scenario sc = loadScenario(path);
    const fs::path fromRun = dir / ("run_" + std::to_string(k) + ".csv");
    TrajectoryCsvWriter writer(fromRun.string());
    const sim::SimResult res = sim::simulate(sc.config, writer);
    writer.close();
    EXPECT_EQ(res.rMin, r.rMin) << k;
    EXPECT_EQ(res.rMax, r.rMax) << k;
    const std::string a = text(fromCampaign), b = text(fromRun);
    EXPECT_GT(a.size(), 10000u);
    EXPECT_TRUE(a == b) << "case " << k << ": the trajectories differ";  // every digit of every sample
  }
}

TEST(Campaign, JobsAndResumeGiveTheSameFiles) {
  const fs::path dir = makeCampaign("jobs", 20);
  const std::string cli = std::string(SRPGNC_CLI) + " campaign " + (dir / "campaign.yaml").string() + " --quiet";
  ASSERT_EQ(sh(cli + " --jobs 1 --out " + (dir / "one").string()), 0);
  ASSERT_EQ(sh(cli + " --jobs 2 --out " + (dir / "two").string()), 0);
  const auto one = test::casesWithoutWall(dir / "one/cases.csv");
  EXPECT_EQ(one.size(), 21u);
  EXPECT_EQ(one, test::casesWithoutWall(dir / "two/cases.csv"));
  fs::remove_all(dir);
}

TEST(Campaign, MpiRanksGiveTheSameFilesAsThreads) {
#ifndef SRPGNC_MPIRUN
  GTEST_SKIP() << "srpgnc was built without MPI (libopenmpi-dev, openmpi-bin)";
#else
  const fs::path dir = makeCampaign("mpi", 20);
  const std::string args = " campaign " + (dir / "campaign.yaml").string() + " --quiet";
  ASSERT_EQ(sh(std::string(SRPGNC_CLI) + args + " --jobs 1 --out " + (dir / "threads").string()), 0);
  const auto reference = test::casesWithoutWall(dir / "threads/cases.csv");
  for (const int n : {1, 2}) {
    const fs::path out = dir / ("ranks" + std::to_string(n));
    // OpenMPI keeps some memory to the end: no leak report from its ranks in the sanitizer leg.
    const std::string mpirun = "ASAN_OPTIONS=detect_leaks=0 " + std::string(SRPGNC_MPIRUN) +
                               " --allow-run-as-root --oversubscribe -n " + std::to_string(n) + " ";
    const std::string console = (dir / ("console" + std::to_string(n) + ".txt")).string();
    ASSERT_EQ(sh(mpirun + SRPGNC_CLI + " campaign " + (dir / "campaign.yaml").string() + " --out " + out.string() +
                 " > " + console + " 2>&1"),
              0)
        << n << " ranks";
    EXPECT_EQ(reference, test::casesWithoutWall(out / "cases.csv")) << n << " ranks";
    // The console's worker count is campaign.json's: every worker rank and rank 0's thread
    // (it said "1 workers" under mpirun -n 2 while campaign.json said 2).
    std::ifstream summary(out / "campaign.json"), text(console);
    const std::string json((std::istreambuf_iterator<char>(summary)), {}),
        banner((std::istreambuf_iterator<char>(text)), {});
    const std::size_t at = json.find("\"workers\": ");
    ASSERT_NE(at, std::string::npos) << json;
    const long workers = std::stol(json.substr(at + 11));
    EXPECT_NE(banner.find(", " + std::to_string(workers) + " workers)"), std::string::npos) << banner;
  }
  fs::remove_all(dir);
#endif
}

TEST(Campaign, ResumeAfterAKillGivesTheUninterruptedResult) {
  const fs::path dir = makeCampaign("resume", kKilledCampaignCases, "", 1);
  const std::string cli =
      std::string(SRPGNC_CLI) + " campaign " + (dir / "campaign.yaml").string() + " --quiet --jobs 2";
  ASSERT_EQ(sh(cli + " --out " + (dir / "whole").string()), 0);
  const auto whole = test::casesWithoutWall(dir / "whole/cases.csv");
  // SIGKILL part-way (no chance to clean up): the journal holds the finished cases.
  const std::string out = (dir / "killed").string();
  const std::string journal = (fs::path(out) / "cases.partial.csv").string();
  sh("bash -c '" + cli + " --out " + out + " & pid=$!; for i in $(seq 1000); do n=$(wc -l < " + journal +
     " 2>/dev/null || echo 0); [ \"$n\" -ge 11 ] && break; sleep 0.005; done; kill -9 $pid; wait $pid' > /dev/null "
     "2>&1");
  ASSERT_FALSE(fs::exists(fs::path(out) / "cases.csv")) << "the campaign finished before the kill: lengthen it";
  ASSERT_TRUE(fs::exists(fs::path(out) / "cases.partial.csv"));
  const auto partial = test::casesWithoutWall(fs::path(out) / "cases.partial.csv");
  EXPECT_LT(partial.size(), whole.size());
  ASSERT_EQ(sh(cli + " --resume --out " + out), 0);
  EXPECT_EQ(whole, test::casesWithoutWall(fs::path(out) / "cases.csv"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "cases.partial.csv"));
  fs::remove_all(dir);
}

TEST(Campaign, BadCampaignFilesNameTheKey) {
  const fs::path dir = makeCampaign("bad", 4);
  const auto errorOf = [&](const std::string& text) -> std::string {
    std::ofstream(dir / "c.yaml") << text;
    try {
      (void)loadCampaign((dir / "c.yaml").string());
    } catch (const InputError& ex) {
      return ex.what();
    }
    return "(no error)";
  };
  EXPECT_NE(errorOf("name: x\nbase: base.yaml\ncases: 0\nseed: 1\n").find("key 'cases'"), std::string::npos);
  EXPECT_NE(errorOf("name: x\nbase: nothere.yaml\ncases: 3\nseed: 1\n").find("names a file that does not exist"),
            std::string::npos);
  EXPECT_NE(
      errorOf("name: x\nbase: base.yaml\ncases: 3\nseed: 1\ndispersions:\n  insertion:\n    direction: isotropic\n")
          .find("isotropic needs dv_magnitude_mmps"),
      std::string::npos);
  EXPECT_NE(errorOf("name: x\nbase: base.yaml\ncases: 3\nseed: 1\ndispersion: {}\n").find("unknown key 'dispersion'"),
            std::string::npos);
  fs::remove_all(dir);
}

// A killed MPI rank. Oracle: the process table and an uninterrupted run. kill -9 of rank 2 under
// `mpirun -n 3` ends the whole job (mpirun notices the lost rank; `timeout` turns a hang into
// exit 124, which fails the test), and `--resume` without MPI completes the journal to the
// uninterrupted cases.csv.
TEST(Campaign, AKilledMpiRankEndsTheJobAndTheJournalResumesIt) {
#ifndef SRPGNC_MPIRUN
  GTEST_SKIP() << "srpgnc was built without MPI (libopenmpi-dev, openmpi-bin)";
#else
  const fs::path dir = makeCampaign("mpikill", kKilledCampaignCases, "", 1);
  const std::string campaign = std::string(SRPGNC_CLI) + " campaign " + (dir / "campaign.yaml").string() + " --quiet";
  ASSERT_EQ(sh(campaign + " --jobs 2 --out " + (dir / "whole").string()), 0);
  const auto whole = test::casesWithoutWall(dir / "whole/cases.csv");
  const std::string out = (dir / "killed").string(), journal = out + "/cases.partial.csv";
  // Rank 2 is the process whose environment says OMPI_COMM_WORLD_RANK=2. `timeout` (SIGTERM,
  // exit 124) bounds a hang; mpirun itself reports the killed rank's signal (137).
  std::ofstream(dir / "kill.sh")
      << "ASAN_OPTIONS=detect_leaks=0 timeout 120 " << SRPGNC_MPIRUN << " --allow-run-as-root --oversubscribe -n 3 "
      << campaign << " --out " << out
      << " > /dev/null 2>&1 &\nm=$!\n"
         "for i in $(seq 4000); do n=$(wc -l < "
      << journal
      << " 2>/dev/null || echo 0); [ \"$n\" -ge 12 ] && break; sleep 0.005; done\n"
         "for p in $(pgrep -f 'campaign "
      << (dir / "campaign.yaml").string()
      << "'); do grep -qz '^OMPI_COMM_WORLD_RANK=2$' /proc/$p/environ 2>/dev/null && kill -9 $p; done\n"
         "wait $m\necho $? > "
      << (dir / "mpirun_exit.txt").string() << "\n";
  sh("bash " + (dir / "kill.sh").string());
  std::ifstream codeFile(dir / "mpirun_exit.txt");
  int code = -1;
  codeFile >> code;
  EXPECT_NE(code, 0) << "mpirun finished as if nothing happened";
  EXPECT_NE(code, 124) << "mpirun hung after the rank was killed";
  ASSERT_FALSE(fs::exists(fs::path(out) / "cases.csv")) << "the campaign finished before the kill: lengthen it";
  ASSERT_EQ(sh(campaign + " --jobs 2 --resume --out " + out), 0);
  EXPECT_EQ(whole, test::casesWithoutWall(fs::path(out) / "cases.csv"));
  fs::remove_all(dir);
#endif
}

// Oracles: the campaign file's own bounds and the scenario each case exports (what `srpgnc run`
// of it would fly).
TEST(Campaign, NavigationCasesHaveTheirOwnSeedAndTheirDispersedKeys) {
  const fs::path dir = fs::temp_directory_path() / "srpgnc_campaign_navigation";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string base = (test::sourceDir() / "scenarios/examples/s2_navigation.yaml").string();
  std::ofstream(dir / "campaign.yaml") << "name: nav\nbase: " << base
                                       << "\ncases: 6\nseed: 3\ndispersions:\n  navigation_filter:\n"
                                          "    bearing_sigma_rad: {distribution: uniform, lo: 0.5e-4, hi: 2.0e-4}\n"
                                          "    landmark_count: {distribution: uniform, lo: 40, hi: 60}\n";
  const CampaignSpec spec = loadCampaign((dir / "campaign.yaml").string());
  std::set<std::string> seeds;
  for (long k = 0; k < spec.cases; ++k) {
    const CaseDraws d = drawCase(spec, k);
    seeds.insert(d.scenario["navigation"]["seed"].as<std::string>());
    std::ofstream(dir / "case.yaml") << caseScenarioText(spec, k);
    const Scenario sc = loadScenario((dir / "case.yaml").string());
    ASSERT_TRUE(sc.config.navigation.enabled);
    const double sigma = sc.config.navigation.camera.bearingSigma;
    EXPECT_GE(sigma, 0.5e-4);
    EXPECT_LE(sigma, 2.0e-4);
    EXPECT_GE(sc.config.navigation.landmarkCount, 40);
    EXPECT_LE(sc.config.navigation.landmarkCount, 60);
    ASSERT_EQ(d.values.size(), 2u);
    EXPECT_EQ(d.values[0].first, "navigation_bearing_sigma_rad");
    EXPECT_EQ(d.values[0].second, sigma);
    EXPECT_EQ(d.values[1].second, static_cast<double>(sc.config.navigation.landmarkCount));
  }
  EXPECT_EQ(seeds.size(), 6u) << "every case draws its own navigation seed";
  const auto errorOf = [&](const std::string& text) -> std::string {
    std::ofstream(dir / "bad.yaml") << text;
    try {
      (void)loadCampaign((dir / "bad.yaml").string());
    } catch (const InputError& ex) {
      return ex.what();
    }
    return "(no error)";
  };
  EXPECT_NE(errorOf("name: x\nbase: " + base +
                    "\ncases: 2\nseed: 1\ndispersions:\n  navigation_filter:\n"
                    "    shape_file: {distribution: fixed, value: 1}\n")
                .find("is not a number key of `navigation`"),
            std::string::npos);
  const std::string plain = (test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml").string();
  EXPECT_NE(errorOf("name: x\nbase: " + plain +
                    "\ncases: 2\nseed: 1\ndispersions:\n  navigation_filter:\n"
                    "    gate_sigma: {distribution: fixed, value: 4}\n")
                .find("needs a `navigation` block"),
            std::string::npos);
  fs::remove_all(dir);
}
