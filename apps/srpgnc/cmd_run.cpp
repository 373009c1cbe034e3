//! `srpgnc run [SCENARIO.yaml] [--out DIR] [--quiet]`
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cli_args.hpp"
#include "commands.hpp"
#include "input_error.hpp"
#include "run_outputs.hpp"
#include "srpgnc/core/constants.hpp"

namespace srpgnc::app {

namespace {
#include "embedded_default_scenario.inc"  // kDefaultScenarioText, kDefaultScenarioDir
}

int commandRun(const std::vector<std::string>& args) {
  const CliArgs cli(args, {"--out"}, {"--quiet"});
  if (cli.positional().size() > 1) throw InputError("usage: srpgnc run [SCENARIO.yaml] [--out DIR] [--quiet]");
  const bool quiet = cli.flag("--quiet");
  const Scenario sc = cli.positional().empty()
                          ? parseScenario(kDefaultScenarioText, "(embedded default: scenarios/paper/s2_stationkeeping_qlaw.yaml)",
                                          kDefaultScenarioDir)
                          : loadScenario(cli.positional()[0]);
  const std::string outDir = cli.value("--out").value_or("runs/" + sc.name);
  std::filesystem::create_directories(outDir);

  const bool bar = !quiet && isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  auto lastDraw = start;
  const Progress progress = [&](double t) {
    if (!bar) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - lastDraw < std::chrono::milliseconds(200)) return;
    lastDraw = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const double days = t / kSecondsPerDay, total = sc.duration / kSecondsPerDay;
    const int filled = static_cast<int>(30.0 * days / total);
    std::fprintf(stderr, "\r[%-30.*s] %6.2f/%.2f d  elapsed %5.1f s  %6.1f d/s", filled,
                 "##############################", days, total, elapsed, days / std::max(elapsed, 1e-9));
  };
  if (!quiet) std::printf("srpgnc run: %s (%s)\n", sc.name.c_str(), sc.file.c_str());
  const SimulationResult result = simulate(sc, progress);
  if (bar) std::fprintf(stderr, "\n");
  writeTrajectoryCsv(outDir + "/trajectory.csv", result);
  writeSummaryJson(outDir + "/summary.json", sc, result);
  if (!quiet) {
    const Convergence c = convergenceOf(sc, result);
    std::printf("  simulated %.3f d in %.3f s (%ld RHS evaluations, %ld steps, %ld control updates)\n",
                result.samples.empty() ? 0.0 : result.samples.back().t / kSecondsPerDay, result.wallSeconds,
                result.stats.rhsEvals, result.stats.steps, result.controlUpdates);
    for (const Event& e : result.events) std::printf("  event: %s at %.3f d\n", e.type.c_str(), e.t / kSecondsPerDay);
    if (c.converged) {
      std::printf("  converged (orbit mean) at %.2f d; strict: %s\n", c.tConverged / kSecondsPerDay,
                  c.strictConverged ? (std::to_string(c.tStrictConverged / kSecondsPerDay) + " d").c_str() : "no");
    } else {
      std::printf("  not converged (orbit-mean criterion)\n");
    }
    if (c.finalMeanAvailable) std::printf("  final one-orbit mean errors: da = %.1f m, de = %.4f\n", c.finalMeanDa, c.finalMeanDe);
    std::printf("  wrote %s/trajectory.csv and %s/summary.json\n", outDir.c_str(), outDir.c_str());
  }
  if (!result.numericalError.empty()) {
    std::fprintf(stderr, "srpgnc: numerical failure: %s\n", result.numericalError.c_str());
    return 3;
  }
  return 0;
}

}  // namespace srpgnc::app
