//! srpgnc command-line tool: one executable, one subcommand per job, parsed with CLI11.
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "commands.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/core/capacity.hpp"
#include "srpgnc/sim/sim_config.hpp"

namespace {

//! An error message on one line whatever it quotes: control characters are shown escaped.
std::string oneLine(const std::string& message) {
  std::string out;
  for (const char ch : message) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    } else {
      out += ch;
    }
  }
  return out;
}

constexpr const char* kExitCodes =
    "exit codes: 0 done, 2 bad input or usage, 3 numerical failure, 4 internal error,\n"
    "            5 an output could not be written, 130/143 interrupted (SIGINT/SIGTERM)";

//! An optional<int> option with a range, whose absence stays visible.
CLI::Option* addOptionalInt(CLI::App* app, const std::string& name, std::optional<int>& value, int lo, int hi,
                            const std::string& what) {
  return app
      ->add_option_function<int>(
          name, [&value](const int& v) { value = v; }, what)
      ->check(CLI::Range(lo, hi))
      ->type_name("N");
}

//! A path option or argument may not be empty (an empty --out would write into the current
//! folder or a default one).
const CLI::Validator kNonEmptyPath(
    [](std::string& path) { return path.empty() ? std::string("the path is empty") : std::string(); }, "", "non-empty");

}  // namespace

int main(int argc, char** argv) {
  using namespace srpgnc::app;
  // A file-size limit (ulimit -f) makes write() fail with EFBIG, reported as an output error
  // (exit 5, partial files removed), instead of killing the process (SIGXFSZ); inherited by the
  // plot tools srpgnc starts.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"srpgnc: SRP-based orbit control at small bodies (run, campaign, validate, plot, tools)", "srpgnc"};
  app.require_subcommand(1);
  app.footer(kExitCodes);
  bool showVersion = false;
  app.add_flag("--version", showVersion, "print the version and the dependency versions, then exit");

  RunOptions run;
  CLI::App* runCmd =
      app.add_subcommand("run", "run a scenario (no file: the embedded paper S2, its files from the data folder)");
  runCmd->add_option("SCENARIO", run.scenario, "scenario YAML (scenarios/README.md)")
      ->type_name("FILE")
      ->check(kNonEmptyPath);
  runCmd->add_option("--out", run.outDir, "output folder for trajectory.csv and summary.json (default runs/<name>)")
      ->type_name("DIR")
      ->check(kNonEmptyPath);
  runCmd->add_flag("--quiet", run.quiet, "no progress bar, no report");

  CampaignOptions camp;
  CLI::App* campCmd = app.add_subcommand(
      "campaign", "a Monte Carlo campaign (docs/campaigns.md); under mpirun, one case at a time per rank");
  campCmd->add_option("CAMPAIGN", camp.campaign, "campaign YAML")->required()->type_name("FILE")->check(kNonEmptyPath);
  campCmd->add_option("--out", camp.outDir, "output folder for cases.csv and campaign.json (default runs/<name>)")
      ->type_name("DIR")
      ->check(kNonEmptyPath);
  addOptionalInt(campCmd, "--jobs", camp.jobs, 1, 1024,
                 "worker threads (default: one per core; 1 per rank under mpirun)");
  addOptionalInt(campCmd, "--cases", camp.cases, 1, 10000000, "run the first N cases only (the draws are unchanged)");
  campCmd->add_flag("--resume", camp.resume, "keep the finished cases of an interrupted campaign in the folder");
  campCmd->add_flag("--quiet", camp.quiet, "no progress bar, no report");
  addOptionalInt(campCmd, "--export-case", camp.exportCase, 0, 2147483647, "write case K as a scenario YAML and exit");

  std::string validateFile;
  CLI::App* validateCmd =
      app.add_subcommand("validate", "every check of a run or campaign, nothing simulated; exit 0 or 2");
  validateCmd->add_option("FILE", validateFile, "scenario or campaign YAML")
      ->required()
      ->type_name("FILE")
      ->check(kNonEmptyPath);

  std::string plotDir;
  CLI::App* plotCmd =
      app.add_subcommand("plot", "the plots of a run or campaign folder (the installed plot tools, /usr/bin/python3)");
  plotCmd->add_option("DIR", plotDir, "a run folder (trajectory.csv) or a campaign folder (cases.csv)")
      ->required()
      ->type_name("DIR")
      ->check(kNonEmptyPath);

  EphemerisOptions eph;
  CLI::App* ephCmd = app.add_subcommand("ephemeris", "Sun distance, P(d), g0 and the ACH axes of a body at an epoch");
  ephCmd->add_option("--body", eph.body, "body YAML (scenarios/bodies/)")
      ->required()
      ->type_name("FILE")
      ->check(kNonEmptyPath);
  ephCmd->add_option("--epoch", eph.epoch, "epoch, e.g. '2025-01-01T00:00:00 TDB'")->required()->type_name("EPOCH");
  ephCmd->add_option("--sigma-m2-per-kg", eph.sigma_m2PerKg, "area-to-mass ratio for g0 (default 1/74, paper Table 2)")
      ->check(CLI::PositiveNumber)
      ->type_name("M2_PER_KG");

  GravityFromShapeOptions grav;
  CLI::App* gravCmd = app.add_subcommand("gravity-from-shape", "constant-density spherical harmonics of a shape model");
  gravCmd->add_option("SHAPE", grav.shape, "shape model (.obj or ICQ .tab)")
      ->required()
      ->type_name("FILE")
      ->check(kNonEmptyPath);
  gravCmd->add_option("--degree", grav.degree, "degree and order of the field")
      ->required()
      ->type_name("N")
      ->check(CLI::Range(0, srpgnc::kMaxGravityDegree));
  gravCmd->add_option("--mu", grav.mu_m3PerS2, "gravitational parameter (m^3/s^2)")
      ->required()
      ->type_name("MU")
      ->check(CLI::PositiveNumber);
  gravCmd
      ->add_option("--ref-radius-m", grav.refRadius,
                   "reference radius (m), or 'auto' (the largest vertex radius rounded up)")
      ->required()
      ->type_name("R|auto");
  gravCmd->add_option("--out", grav.out, "coefficient file to write (docs/gravity_file_format.md)")
      ->required()
      ->type_name("FILE")
      ->check(kNonEmptyPath);

  CLI::App* versionCmd = app.add_subcommand("version", "the version and the dependency versions (also --version)");

  // `srpgnc --version` alone needs no subcommand.
  if (argc == 2 && std::string(argv[1]) == "--version") return commandVersion();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line and a hint, exit 2 (CLI11's own codes differ per error).
    std::string where = "srpgnc";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    if (app.get_subcommands().empty() && argc >= 2 && argv[1][0] != '-') {
      std::string names;
      for (const CLI::App* sub : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + sub->get_name();
      std::fprintf(stderr, "srpgnc: unknown subcommand '%s' (one of: %s; srpgnc --help for usage)\n",
                   oneLine(argv[1]).c_str(), names.c_str());
      return 2;
    }
    std::fprintf(stderr, "%s: %s (%s --help for usage)\n", where.c_str(), oneLine(e.what()).c_str(), where.c_str());
    return 2;
  }

  try {
    if (showVersion || versionCmd->parsed()) return commandVersion();
    if (runCmd->parsed()) return commandRun(run);
    if (campCmd->parsed()) return commandCampaign(camp);
    if (validateCmd->parsed()) return commandValidate(validateFile);
    if (plotCmd->parsed()) return commandPlot(plotDir);
    if (ephCmd->parsed()) return commandEphemeris(eph);
    if (gravCmd->parsed()) return commandGravityFromShape(grav);
    return 4;  // require_subcommand(1) makes this unreachable
  } catch (const srpgnc::io::InputError& ex) {
    std::fprintf(stderr, "srpgnc: error: %s\n", oneLine(ex.what()).c_str());
    return 2;
  } catch (const srpgnc::io::OutputError& ex) {
    std::fprintf(stderr, "srpgnc: output error: %s\n", oneLine(ex.what()).c_str());
    return 5;
  } catch (const std::filesystem::filesystem_error& ex) {
    std::fprintf(stderr, "srpgnc: output error: %s\n", oneLine(ex.what()).c_str());
    return 5;
  } catch (const srpgnc::sim::ConfigError& ex) {
    std::fprintf(stderr, "srpgnc: error: %s\n", oneLine(ex.what()).c_str());
    return 2;
  } catch (const srpgnc::sim::NumericalError& ex) {
    std::fprintf(stderr, "srpgnc: numerical failure: %s\n", oneLine(ex.what()).c_str());
    return 3;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "srpgnc: internal error: %s\n", oneLine(ex.what()).c_str());
    return 4;
  }
}
