// Reliability of the campaign, output and navigation surfaces (docs/reliability.md): each test
// reproduces a defect a hostile or careless user met, with its oracle named beside it.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "srpgnc/io/campaign.hpp"
#include "srpgnc/io/output_file.hpp"
#include "srpgnc/io/run_outputs.hpp"
#include "srpgnc/io/run_writer.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/io/scenario_keys.hpp"
#include "srpgnc/sim/number_text.hpp"
#include "io_test_support.hpp"
#include "test_meshes.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::io;
namespace fs = std::filesystem;
using test::fileText;
using test::runCli;

namespace {

std::string radarField() { return (test::sourceDir() / "data/bennu/bennu_radar_16x16.csv").string(); }

//! A truth block with every `truth.*` key of the table set away from its default.
std::string fullTruthBlock(const std::string& indent) {
  const std::string lines[] = {
      "truth:",
      "  gravity: {model: spherical_harmonics, file: " + radarField() + ", degree: 8}",
      "  sigma_m2_per_kg: 0.015",
      "  rho: 0.4",
      "  s: 0.5",
      "  eps_front: 0.4",
      "  eps_back: 0.6",
      "  mu_m3_per_s2: 4.1",
      "  c20_scale: 1.1",
      "  c22_scale: 0.9",
      "  mass_kg: 1000",
      "  facets:",
      "    - {area_m2: 13.5, normal: [0, 0, 1], rho: 0.5, s: 0.6, eps_front: 0.5, eps_back: 0.5}",
      "  shadow: sphere",
      "  shadow_radius_m: 250",
      "  body_light: point",
      "  bond_albedo: 0.016",
      "  phase_law: linear",
      "  phase_slope_mag_per_deg: 0.04",
      "  thermal: isothermal",
  };
  std::string out;
  for (const std::string& l : lines) out += indent + l + "\n";
  return out;
}

//! The truth of a configuration as text, field by field (the oracle of the campaign tests: the
//! scenario read directly from a file with the same truth block).
std::string truthText(const Scenario& sc) {
  const sim::TruthModel& t = sc.config.truth;
  std::ostringstream o;
  o.precision(17);
  o << "gravity " << static_cast<int>(t.gravity) << " degree " << t.field.degree << " c20 " << t.field.c(2, 0)
    << " c22 " << t.field.c(2, 2) << " s22 " << t.field.s(2, 2) << " mu " << t.field.mu << " sigma "
    << t.srpParams.sigma << " rho " << t.srpParams.rho << " s " << t.srpParams.s << " eps " << t.srpParams.epsFront
    << "/" << t.srpParams.epsBack << " facets " << t.facets.size() << " mass " << t.mass << " shadow "
    << static_cast<int>(t.shadow) << " " << t.shadowRadius << " light " << static_cast<int>(t.bodyLight) << " "
    << t.bodyLightParams.bondAlbedo << " " << static_cast<int>(t.bodyLightParams.phaseLaw) << " "
    << t.bodyLightParams.phaseSlope << " " << static_cast<int>(t.bodyLightParams.thermal);
  return o.str();
}

std::string campaignText(const std::string& name, const std::string& base, const std::string& overrides) {
  return "name: " + name + "\nbase: " + base + "\ncases: 3\nseed: 1\n" + overrides +
         "dispersions:\n  insertion:\n    dv_magnitude_mmps: {distribution: fixed, value: 5}\n";
}

}  // namespace

// A campaign's truth block reaches every case, from the base and from the overrides alike.
// Oracle: the scenario read directly from one file with the same truth block. Before: every case
// ran with `truth: {gravity: ~}` (the point-mass truth), validate accepting it.
TEST(Reliability, EveryTruthKeyOfACampaignReachesEveryCase) {
  const fs::path dir = test::scratchDir("reliability_campaign_truth");
  const std::string s2 = test::s2ScenarioText(1);
  std::ofstream(dir / "direct.yaml") << s2 << fullTruthBlock("");
  std::ofstream(dir / "base_truth.yaml") << s2 << fullTruthBlock("");
  std::ofstream(dir / "base_plain.yaml") << s2;
  const std::string expected = truthText(loadScenario((dir / "direct.yaml").string()));
  ASSERT_NE(expected.find("gravity 1 degree 8"), std::string::npos) << expected;
  std::ofstream(dir / "in_base.yaml") << campaignText("in_base", "base_truth.yaml", "");
  std::ofstream(dir / "in_overrides.yaml")
      << campaignText("in_overrides", "base_plain.yaml", "overrides:\n" + fullTruthBlock("  "));
  for (const char* name : {"in_base", "in_overrides"}) {
    const std::string file = (dir / (std::string(name) + ".yaml")).string();
    const CampaignSpec spec = loadCampaign(file);
    for (long k = 0; k < spec.cases; ++k) {
      const Scenario sc = buildScenario(YamlMap::fromNode(drawCase(spec, k).scenario, file), dir.string());
      EXPECT_EQ(truthText(sc), expected) << name << " case " << k;
    }
    // The exported case file is the case: read back, its truth is the same.
    const test::CliResult r =
        runCli("campaign " + file + " --export-case 2 --out " + (dir / (std::string(name) + "_export")).string());
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string exported = (dir / (std::string(name) + "_export") / "case_2.yaml").string();
    EXPECT_EQ(fileText(exported).find("gravity: ~"), std::string::npos) << fileText(exported);
    EXPECT_EQ(truthText(loadScenario(exported)), expected) << name << ": " << exported;
  }
  fs::remove_all(dir);
}

// --resume refuses a journal when any file a case reads changed. Oracle: the files themselves
// (each changed once). Before: only the body and one gravity file were digested (a truth field
// replaced the knowledge's), so a changed truth field or navigation shape resumed stale rows.
TEST(Reliability, TheJournalDigestsEveryFileACaseReads) {
  const fs::path dir = test::scratchDir("reliability_journal_digest");
  const fs::path truthField = dir / "truth_field.csv", shape = dir / "shape.tab";
  fs::copy_file(radarField(), truthField);
  fs::copy_file(test::sourceDir() / "data/bennu/101955bennu_nolan2013.tab", shape);
  std::string s2 = test::s2ScenarioText(1);
  s2 += "truth:\n  gravity: {model: spherical_harmonics, file: " + truthField.string() + ", degree: 4}\n";
  std::ofstream(dir / "base.yaml") << s2;
  std::ofstream(dir / "campaign.yaml") << campaignText("digest", "base.yaml", "");
  const CampaignSpec spec = loadCampaign((dir / "campaign.yaml").string());
  const std::string header = journalHeader(spec);
  for (const std::string& f : {radarField(), truthField.string()})
    EXPECT_NE(header.find("file:" + f + "="), std::string::npos) << f << " missing from " << header;
  // A changed truth field is seen, and named.
  std::ofstream(dir / "cases.partial.csv") << header << casesHeader(spec);
  std::ofstream(truthField, std::ios::app) << "# a comment changes the bytes\n";
  std::vector<std::string> damaged;
  const std::string err = test::inputErrorText([&] {
    (void)readJournal((dir / "cases.partial.csv").string(), loadCampaign((dir / "campaign.yaml").string()), damaged);
  });
  EXPECT_NE(err.find("changed: file:" + truthField.string()), std::string::npos) << err;
  // An empty journal: said so, not "everything changed".
  std::ofstream(dir / "empty.csv").close();
  const std::string empty =
      test::inputErrorText([&] { (void)readJournal((dir / "empty.csv").string(), spec, damaged); });
  EXPECT_NE(empty.find("the journal has no header"), std::string::npos) << empty;
  fs::remove_all(dir);
}

// Two writers into one output folder: the second is refused, exit 5, naming the folder; the
// first's files are whole. Oracle: flock(2) held by this test on the folder's lock file (the
// protocol a second srpgnc follows), and the kernel's O_EXCL. Before: both wrote
// DIR/trajectory.csv.partial and the survivor left interleaved rows.
TEST(Reliability, ASecondWriterIntoAnOutputFolderIsRefused) {
  const fs::path dir = test::scratchDir("reliability_folder_lock");
  ASSERT_EQ(runCli("run --out " + (dir / "plotme").string() + " --quiet").code, 0);
  for (const test::WritingCommand& c : test::writingCommands(dir)) {
    fs::create_directories(c.folder);
    const std::string lockFile = (c.folder / std::string(kOutputLockName)).string();
    const int fd = ::open(lockFile.c_str(), O_RDWR | O_CREAT, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    const test::CliResult r = runCli(c.args);
    EXPECT_EQ(r.code, 5) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.folder.string() + ": another srpgnc process is writing into this folder"),
              std::string::npos)
        << c.name << ": " << r.output;
    ::close(fd);
    fs::remove(lockFile);
    // Free again: it runs, and leaves no lock file behind.
    const test::CliResult again = runCli(c.args);
    EXPECT_EQ(again.code, 0) << c.name << ": " << again.output;
    EXPECT_FALSE(fs::exists(lockFile)) << c.name;
  }
  fs::remove_all(dir);
}

// Two real runs started together into one folder: exactly one writes, the other is refused; the
// files left are one run's, whole. Oracle: a run of its own into another folder (the same bytes).
TEST(Reliability, TwoConcurrentRunsNeverMixTheirFiles) {
  const fs::path dir = test::scratchDir("reliability_concurrent");
  ASSERT_EQ(runCli("run --out " + (dir / "alone").string() + " --quiet").code, 0);
  const std::string out = (dir / "shared").string();
  const std::string cmd = std::string("(") + SRPGNC_CLI + " run --out " + out + " --quiet > " +
                          (dir / "a.log").string() + " 2>&1; echo $? > " + (dir / "a.rc").string() + ") & (" +
                          SRPGNC_CLI + " run --out " + out + " --quiet > " + (dir / "b.log").string() +
                          " 2>&1; echo $? > " + (dir / "b.rc").string() + "); wait";
  ASSERT_EQ(std::system(("bash -c '" + cmd + "'").c_str()), 0);
  const std::string a = fileText(dir / "a.rc"), b = fileText(dir / "b.rc");
  // Either both ran one after the other (exit 0 twice) or one was refused (exit 5).
  EXPECT_TRUE((a == "0\n" && b == "0\n") || (a == "0\n" && b == "5\n") || (a == "5\n" && b == "0\n"))
      << a << b << fileText(dir / "a.log") << fileText(dir / "b.log");
  // The CCSDS files differ in their CREATION_DATE (the wall clock) only.
  for (const char* f : {"trajectory.csv", "trajectory.oem", "attitude.aem"})
    EXPECT_EQ(test::textWithoutCreationDate(dir / "shared" / f), test::textWithoutCreationDate(dir / "alone" / f)) << f;
  for (const auto& e : fs::directory_iterator(dir / "shared"))
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
  fs::remove_all(dir);
}

// Planted symbolic links in an output folder are replaced, never followed: the files they point
// to keep their bytes. Oracle: the victims' bytes before and after. Before: every output went to
// PATH.partial through std::ofstream, which follows a link and truncates its target.
TEST(Reliability, OutputsNeverFollowAPlantedLink) {
  const fs::path dir = test::scratchDir("reliability_symlinks");
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "precious\n";
  const std::string campaign = (test::sourceDir() / "scenarios/campaigns/capture_8mmps.yaml").string();
  const std::string shape = (test::sourceDir() / "data/bennu/101955bennu_nolan2013.tab").string();
  const auto plant = [&](const fs::path& folder, const std::vector<std::string>& names) {
    fs::create_directories(folder);
    for (const std::string& n : names) {
      fs::remove(folder / n);
      fs::create_symlink(victim, folder / n);
    }
  };
  plant(dir / "run",
        {"trajectory.csv.partial", "summary.json", "summary.json.partial", "trajectory.oem", "attitude.aem.partial"});
  EXPECT_EQ(runCli("run --out " + (dir / "run").string() + " --quiet").code, 0);
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "run" / "summary.json")));
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "run" / "trajectory.oem")));
  plant(dir / "camp", {"cases.partial.csv", "cases.csv.partial", "campaign.json", "case_1.yaml"});
  EXPECT_EQ(runCli("campaign " + campaign + " --cases 2 --out " + (dir / "camp").string() + " --quiet").code, 0);
  EXPECT_EQ(runCli("campaign " + campaign + " --export-case 1 --out " + (dir / "camp").string()).code, 0);
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "camp" / "case_1.yaml")));
  plant(dir / "g", {"f.csv", "f.csv.partial"});
  EXPECT_EQ(runCli("gravity-from-shape " + shape + " --degree 2 --mu 4 --ref-radius-m auto --out " +
                   (dir / "g" / "f.csv").string())
                .code,
            0);
  plant(dir / "run", {"trajectory_ach.png", "elements.png.partial.png"});
  const test::CliResult plot = runCli("plot " + (dir / "run").string());
  EXPECT_EQ(plot.code, 0) << plot.output;
  EXPECT_EQ(fileText(victim), "precious\n") << "a write went through a planted link";
  fs::remove_all(dir);
}

// The one writer's contract. Oracles: the kernel (O_EXCL, lstat) and the file's bytes.
TEST(Reliability, AnOutputFileIsWholeOrAbsent) {
  const fs::path dir = test::scratchDir("reliability_output_file");
  const std::string path = (dir / "f.txt").string();
  {
    OutputFile f(path);
    f.write("abc");
    EXPECT_FALSE(fs::exists(path)) << "visible before commit";
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "the temporary of an uncommitted file stays";
  {
    OutputFile f(path);
    f.write("abc");
    f.write("def");
    f.commit();
  }
  EXPECT_EQ(fileText(path), "abcdef");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask) << "mode 0666 less the umask";
  EXPECT_THROW(OutputFile{dir.string()}, OutputError);
  fs::remove_all(dir);
}

namespace {
//! S2 (1 day) with its controller block replaced by `block` (lines indented by two spaces).
std::string s2WithController(const std::string& block) {
  std::string s = test::s2ScenarioText(1);
  const std::size_t from = s.find("controller:"), to = s.find("control_period_s:");
  return s.substr(0, from) + "controller:\n" + block + s.substr(to);
}
std::string parseError(const std::string& text) {
  return test::inputErrorText([&] { (void)parseScenario(text, "s.yaml", test::paperDir()); });
}
}  // namespace

// Keys that would do nothing are errors naming the key. Oracle: the rule as documented in
// scenarios/README.md. Before: both were accepted silently.
TEST(Reliability, AStarkRescueThatCannotActIsRefused) {
  EXPECT_NE(parseError(s2WithController("  type: none\n  stark_rescue: true\n"))
                .find("s.yaml:38:17: key 'controller.stark_rescue': value 'true' steers the spacecraft: it needs a "
                      "controller (type is none)"),
            std::string::npos)
      << parseError(s2WithController("  type: none\n  stark_rescue: true\n"));
  const std::string margin =
      parseError(s2WithController("  type: qlaw\n  stark_rescue: false\n  stark_rescue_margin_m2ps2: 1e-6\n"));
  EXPECT_NE(margin.find("key 'controller.stark_rescue_margin_m2ps2': value '1e-6' applies with the Stark rescue on"),
            std::string::npos)
      << margin;
  // Still valid: type none alone (the rescue off), and the margin with the rescue on.
  EXPECT_EQ(parseError(s2WithController("  type: none\n")), "(no error)");
  EXPECT_EQ(parseError(s2WithController("  type: qlaw\n  stark_rescue_margin_m2ps2: 1e-6\n")), "(no error)");
}

// A settle time at or after the end of the run is refused; a run that ends before it reports
// no statistics (null), not zeros. Oracle: the schema's rule, and a run stopped at 0.5 d.
TEST(Reliability, NavigationStatisticsNeedASettledSample) {
  std::string s = test::s2ScenarioText(1);
  s += "navigation:\n  shape_file: " + (test::sourceDir() / "data/bennu/101955bennu_nolan2013.tab").string() +
       "\n  settle_day: 1\n";
  EXPECT_NE(parseError(s).find("key 'navigation.settle_day': value '1' is not before the end of the run"),
            std::string::npos)
      << parseError(s);
  s.replace(s.find("settle_day: 1"), 13, "settle_day: 0.9");
  const Scenario sc = parseScenario(s, "s.yaml", test::paperDir());
  sim::SimConfig cfg = sc.config;
  cfg.duration = 0.5 * 86400.0;  // ends before the settle time
  const sim::SimResult r = sim::simulate(cfg);
  const std::string json = summaryJson(sc, r);
  EXPECT_NE(json.find("\"rms_position_error_m\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"position_3sigma_coverage\": null"), std::string::npos) << json;
}

// Usage errors name what was wrong. Oracle: the words typed.
TEST(Reliability, UsageErrorsNameTheWordAndThePath) {
  const test::CliResult unknown = runCli("frobnicate");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.output.find("unknown subcommand 'frobnicate' (one of: run, campaign"), std::string::npos)
      << unknown.output;
  const std::string shape = (test::sourceDir() / "data/bennu/101955bennu_nolan2013.tab").string();
  const std::string campaign = (test::sourceDir() / "scenarios/campaigns/capture_8mmps.yaml").string();
  for (const std::string& args : {std::string("run --out ''"), "campaign " + campaign + " --out ''",
                                  "gravity-from-shape " + shape + " --degree 2 --mu 4 --ref-radius-m auto --out ''",
                                  std::string("plot ''"), std::string("validate ''")}) {
    const test::CliResult r = runCli(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find("the path is empty"), std::string::npos) << args << ": " << r.output;
  }
}

// Numbers in messages read back to the value given; echoed values are cut. Oracle: the text
// written in the file. Before: mu 1e-300 was "0.000000" and a 900 kB name was echoed whole.
TEST(Reliability, MessagesQuoteNumbersExactlyAndCutLongValues) {
  std::string s = test::s2ScenarioText(1);
  s.replace(s.find("name: s2_stationkeeping_qlaw"), 28, "name: " + std::string(5000, 'x') + "!");
  const std::string name = parseError(s);
  EXPECT_NE(name.find("... (5001 characters)"), std::string::npos) << name.substr(0, 400);
  EXPECT_LT(name.size(), 600u);
  EXPECT_EQ(sim::numberText(1e-300), "1e-300");
  EXPECT_EQ(sim::numberText(1e308), "1e+308");
  EXPECT_EQ(sim::numberText(0.1), "0.1");
}

namespace {
//! A mesh written as an OBJ file in km (the unit of shape files), its vertices scaled by `scale`.
void writeObj(const fs::path& file, const test::TestMesh& mesh, double scale) {
  std::ofstream out(file);
  out.precision(17);
  for (const Vec3& v : mesh.vertices)
    out << "v " << scale * v.x() / 1e3 << " " << scale * v.y() / 1e3 << " " << scale * v.z() / 1e3 << "\n";
  for (const auto& f : mesh.faces) out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
}
std::string navigationScenario(const fs::path& shape, long landmarks) {
  return test::s2ScenarioText(1) + "navigation:\n  shape_file: " + shape.string() +
         "\n  landmark_count: " + std::to_string(landmarks) + "\n  settle_day: 0.5\n";
}
}  // namespace

// A navigation shape of another size than the body is refused, naming the key. Oracle: the body
// file's circumscribing radius (290 m). Before: the radar shape written in metres (a 290 km body,
// the spacecraft inside it) was accepted.
TEST(Reliability, ANavigationShapeMustBeTheBodysSize) {
  const fs::path dir = test::scratchDir("reliability_nav_shape");
  const test::TestMesh sphere = test::ellipsoid(285.0, 285.0, 285.0, 2);
  for (const double scale : {1.0, 1000.0, 535.0 / 285.0}) {  // Bennu's size, metres as km, Itokawa's size
    writeObj(dir / "shape.obj", sphere, scale);
    const std::string err = parseError(navigationScenario(dir / "shape.obj", 50));
    if (scale == 1.0) {
      EXPECT_EQ(err, "(no error)");
    } else {
      EXPECT_NE(err.find("key 'navigation.shape_file'"), std::string::npos) << err;
      EXPECT_NE(err.find("not within 20 % of the body's circumscribing radius 290 m"), std::string::npos) << err;
    }
  }
  fs::remove_all(dir);
}

// Many landmarks on a fine mesh: validate answers at once. Oracle: a bound of 60 s on a process
// whose work is O(faces) (an icosphere of 81920 faces, 40962 landmarks: every vertex). Before:
// each landmark kept every face sorted by distance, 273 s and then std::bad_alloc (exit 4).
TEST(Reliability, ManyLandmarksOnAFineMeshValidateQuickly) {
  const fs::path dir = test::scratchDir("reliability_nav_big");
  const test::TestMesh fine = test::ellipsoid(285.0, 280.0, 270.0, 6);
  ASSERT_EQ(fine.faces.size(), 81920u);
  writeObj(dir / "fine.obj", fine, 1.0);
  std::ofstream(dir / "s.yaml") << navigationScenario(dir / "fine.obj", static_cast<long>(fine.vertices.size()));
  const test::CliResult r = runCli("validate " + (dir / "s.yaml").string(), 60);
  EXPECT_EQ(r.code, 0) << r.output;
  fs::remove_all(dir);
}

namespace {
std::string withNavigation(const std::string& extra) {
  return test::s2ScenarioText(1) +
         "navigation:\n  shape_file: " + (test::sourceDir() / "data/bennu/101955bennu_nolan2013.tab").string() +
         "\n  settle_day: 0.5\n" + extra;
}
std::string withFacet(const std::string& facet, const std::string& mass) {
  return test::s2ScenarioText(1) + "truth:\n  mass_kg: " + mass + "\n  facets:\n    - {" + facet +
         ", normal: [0, 0, 1], rho: 0.5, s: 0.6, eps_front: 0.5, eps_back: 0.5}\n";
}
}  // namespace

// Values the documented ranges used to admit and the arithmetic cannot survive: now refused up
// front, naming the key and the range. Oracle: the overflow or underflow each would cause (S_a of
// m = 5e-324 is infinite at any error in a; sigma^2 of 1e-300 is 0, a singular innovation).
TEST(Reliability, ValuesTheArithmeticCannotSurviveAreRefusedUpFront) {
  const std::string qlaw = "  type: qlaw\n  stark_rescue: false\n";
  const std::pair<std::string, std::string> cases[] = {
      {s2WithController(qlaw + "  m: 5e-324\n"), "'controller.m': value '5e-324' must be in [0.01, 1000]"},
      {s2WithController(qlaw + "  r: 1e-300\n"), "'controller.r': value '1e-300' must be in [1, 1000]"},
      {s2WithController(qlaw + "  n: 100\n"), "'controller.n': value '100' must be in [2, 64]"},
      {s2WithController(qlaw + "  penalty_k: 1000\n"), "'controller.penalty_k': value '1000' must be in [0, 300]"},
      {withNavigation("  bearing_sigma_rad: 1e-300\n"),
       "'navigation.bearing_sigma_rad': value '1e-300' must be in [1e-09, 0.1)"},
      {withNavigation("  gauss_markov_sigma_mps2: 1e-9\n  gauss_markov_tau_s: 1e-300\n"),
       "'navigation.gauss_markov_tau_s': value '1e-300' must be in [1, 100000000]"},
      {withNavigation("  half_field_of_view_deg: 90\n"),
       "'navigation.half_field_of_view_deg': value '90' must be in [0.01, 89.9]"},
      {withNavigation("  gate_sigma: 0\n"), "'navigation.gate_sigma': value '0' must be in [1, 1000)"},
      {withNavigation("  altimeter_sigma_m: 0\n"),
       "'navigation.altimeter_sigma_m': value '0' must be in [1e-06, 1000)"},
      {withNavigation("  landmark_count: 5000\n"),
       "'navigation.landmark_count': value '5000' exceeds the 1348 vertices of"},
      {withFacet("area_m2: 1e308", "1000"), "'truth.facets[0].area_m2': value '1e308' must be in [1e-06, 1000000]"},
      {withFacet("area_m2: 13", "1e-300"), "'truth.mass_kg': value '1e-300' must be in [0.001, 10000000]"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string err = parseError(text);
    EXPECT_NE(err.find(expected), std::string::npos) << "expected: " << expected << "\n got: " << err;
  }
  // The corner of the Q-law's ranges flies: m, n, r at their ends, 1 day of S2 without a
  // numerical failure.
  const Scenario corner =
      parseScenario(s2WithController(qlaw + "  m: 0.01\n  n: 64\n  r: 1\n  penalty_k: 300\n  wp: 1\n"), "corner.yaml",
                    test::paperDir());
  const sim::SimResult flown = sim::simulate(corner.config);
  EXPECT_FALSE(flown.failed()) << flown.failureMessage();
  std::string many = test::s2ScenarioText(1) + "truth:\n  mass_kg: 1000\n  facets:\n";
  for (int k = 0; k < 33; ++k)
    many += "    - {area_m2: 1, normal: [0, 0, 1], rho: 0.5, s: 0.6, eps_front: 0.5, eps_back: 0.5}\n";
  EXPECT_NE(parseError(many).find("'truth.facets': value (a list) holds 33 facets, more than the 32"),
            std::string::npos)
      << parseError(many);
}

// Every end of the navigation ranges is a value the simulation layer accepts (one range per key,
// the table's). Oracle: the table itself, each end (or the nearest double inside an open end)
// parsed through every check a run makes. Before: [0, 90] documented, (0, 90) enforced.
TEST(Reliability, TheEndsOfEveryNavigationRangeAreRunnable) {
  long checked = 0;
  for (const KeySpec& k : scenarioKeys()) {
    if (k.path.rfind("navigation.", 0) != 0 || !k.range || k.unit == "list") continue;
    const std::string key(k.path.substr(11));
    if (key == "landmark_count" || key == "settle_day" || key.find("initial_") == 0)
      continue;  // bound by the shape, the run
    const Range& r = *k.range;
    for (double v : {r.loOpen ? std::nextafter(r.lo, r.hi) : r.lo, r.hiOpen ? std::nextafter(r.hi, r.lo) : r.hi}) {
      if (!std::isfinite(v)) continue;
      char text[40];
      std::snprintf(text, sizeof text, "%.17g", v);
      std::string extra = "  " + key + ": " + text + "\n";
      if (key == "gauss_markov_tau_s") extra += "  gauss_markov_sigma_mps2: 1e-9\n";
      if (key == "gauss_markov_sigma_mps2" && v > 0.0) extra += "  gauss_markov_tau_s: 3600\n";
      EXPECT_EQ(parseError(withNavigation(extra)), "(no error)") << key << " = " << text;
      ++checked;
    }
  }
  EXPECT_GE(checked, 28);
}

// A run that fails before its first sample, with the CCSDS outputs on, still ends with its
// trajectory.csv (the header) and no CCSDS file: the failure is exit 3 with its summary, not an
// output error. Oracle: the CCSDS rule that a data block holds at least one line. Before:
// close() threw "no sample to write" (exit 5) and summary.json was never written.
TEST(Reliability, ARunWithoutSamplesStillClosesItsFiles) {
  const fs::path dir = test::scratchDir("reliability_no_sample");
  Scenario sc = loadScenario((test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml").string());
  ASSERT_TRUE(sc.writeOem && sc.writeAem);
  {
    RunWriter writer(sc, dir.string());
    EXPECT_NO_THROW(writer.close());
  }
  EXPECT_EQ(fileText(dir / "trajectory.csv").find('\n'), fileText(dir / "trajectory.csv").size() - 1) << "header only";
  EXPECT_FALSE(fs::exists(dir / "trajectory.oem"));
  EXPECT_FALSE(fs::exists(dir / "attitude.aem"));
  fs::remove_all(dir);
}

// Nesting deeper than the guard is refused by srpgnc's own check, however it is written. Oracle:
// the nesting depth of the documents as built here (40 levels, the guard 32). Before: a text
// scan took an apostrophe in a plain scalar for a quote and a '#' inside a flow list for a
// comment, and did not count block nesting: yaml-cpp's guard answered "bad file".
TEST(Reliability, TheYamlDepthGuardCountsEveryKindOfNesting) {
  const std::string deepFlow = std::string(40, '[') + "1" + std::string(40, ']');
  std::string block;
  for (int k = 0; k < 40; ++k) block += std::string(static_cast<std::size_t>(2 * k), ' ') + "-\n";
  block += std::string(80, ' ') + "- x\n";
  const std::string documents[] = {
      "description: it's deep\nx: " + deepFlow + "\n",
      "x: [1, # a comment inside a flow list\n  " + deepFlow + "]\n",
      "x:\n" + block,
  };
  for (const std::string& d : documents) {
    const std::string err = test::inputErrorText([&] { (void)YamlMap::loadString(d, "deep.yaml"); });
    EXPECT_NE(err.find("deep.yaml:"), std::string::npos) << err;
    EXPECT_NE(err.find("lists or maps nested deeper than 32 levels"), std::string::npos) << err;
  }
  // The same marks in a shallow document are no nesting at all.
  EXPECT_EQ(test::inputErrorText([] { (void)YamlMap::loadString("a: it's [fine\nb: [1, 2] # '[[[\n", "ok.yaml"); }),
            "(no error)");
}

// The plot tools refuse files srpgnc itself can leave (a run stopped at t = 0, a one-row run, a
// truncated copy, a NaN cell) with one line and exit 2, and `srpgnc plot` says bad input.
// Oracle: the files as cut here from a whole run. Before: a Python traceback, reported by
// `srpgnc plot` as an output error blamed on a missing python3-matplotlib (exit 5).
TEST(Reliability, ThePlotToolsRefuseDamagedRunsWithOneLine) {
  const fs::path dir = test::scratchDir("reliability_plot");
  ASSERT_EQ(runCli("run --out " + (dir / "good").string() + " --quiet").code, 0);
  const std::string text = fileText(dir / "good" / "trajectory.csv");
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t nl = text.find('\n', at);
    lines.push_back(text.substr(at, nl - at + 1));
    at = nl + 1;
  }
  std::string nanRow = lines[5];
  nanRow.replace(nanRow.find(',') + 1, nanRow.find(',', nanRow.find(',') + 1) - nanRow.find(',') - 1, "nan");
  const std::pair<std::string, std::string> damaged[] = {
      {lines[0], "0 rows; a plot needs at least 2"},
      {lines[0] + lines[1], "1 rows; a plot needs at least 2"},
      {text.substr(0, 30000), "(a truncated or damaged file)"},
      {lines[0] + lines[1] + lines[2] + lines[3] + lines[4] + nanRow, "holds a cell that is not a finite number"},
  };
  int k = 0;
  for (const auto& [csv, expected] : damaged) {
    const fs::path run = dir / ("bad" + std::to_string(k++));
    fs::create_directories(run);
    fs::copy_file(dir / "good" / "summary.json", run / "summary.json");
    std::ofstream(run / "trajectory.csv") << csv;
    const test::CliResult r = runCli("plot " + run.string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("plot_run.py: " + (run / "trajectory.csv").string() + ": "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("cannot plot these files"), std::string::npos) << r.output;
  }
  fs::remove_all(dir);
}

#ifdef SRPGNC_ESCAPE_PREDICTOR
// The escape predictor checks every argument and row: exit 2 naming it. Oracle: the arguments
// and rows as written here. Before: --threshold abc terminated the program, a FIFO blocked, a
// missing file said "no outcome column", case indices outside the campaign were predicted.
TEST(Reliability, TheEscapePredictorChecksEveryArgumentAndRow) {
  const fs::path dir = test::scratchDir("reliability_predictor");
  const std::string campaign = (test::sourceDir() / "scenarios/campaigns/capture_8mmps.yaml").string();
  const std::string header = "case,dv_x_mmps,outcome,message\n";
  std::ofstream(dir / "good.csv") << header << "0,1.5,escape,\n1,2.5,converged,\n";
  std::ofstream(dir / "outside.csv") << header << "0,1.5,escape,\n1000,2.5,converged,\n";
  std::ofstream(dir / "truncated.csv") << header << "0,1.5\n";
  std::ofstream(dir / "unknown.csv") << header << "0,1.5,flew_away,\n";
  ASSERT_EQ(::mkfifo((dir / "fifo.csv").c_str(), 0600), 0);
  const auto predict = [](const std::string& args) { return test::runProgram(SRPGNC_ESCAPE_PREDICTOR, args); };
  const std::string good = (dir / "good.csv").string();
  const std::pair<std::string, std::string> cases[] = {
      {campaign + " " + good + " --threshold abc", "option --threshold: value 'abc' must be a number in (0, 1000]"},
      {campaign + " " + good + " --threshold 1e999", "option --threshold: value '1e999'"},
      {campaign + " " + good + " --threshold nan", "option --threshold: value 'nan'"},
      {campaign + " " + good + " --frobnicate", "unknown option '--frobnicate'"},
      {campaign + " " + (dir / "fifo.csv").string(), "is a FIFO, not a regular file"},
      {campaign + " " + (dir / "missing.csv").string(), "missing.csv: cannot open file"},
      {campaign + " " + (dir / "outside.csv").string(),
       "outside.csv:3: case '1000' is not a case of the campaign (0 to 999)"},
      {campaign + " " + (dir / "truncated.csv").string(), "truncated.csv:2: a truncated row"},
      {campaign + " " + (dir / "unknown.csv").string(), "unknown.csv:2: outcome 'flew_away' is not one of"},
  };
  for (const auto& [args, expected] : cases) {
    const test::CliResult r = predict(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << ": " << r.output;
  }
  const test::CliResult ok = predict(campaign + " " + good + " --threshold 0.5");
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("2 cases of capture_8mmps"), std::string::npos) << ok.output;
  fs::remove_all(dir);
}
#endif
