//! `srpgnc run [SCENARIO] [--out DIR] [--quiet]`
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "data_dir.hpp"
#include "srpgnc/core/units.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/output_file.hpp"
#include "srpgnc/io/run_outputs.hpp"
#include "srpgnc/io/run_writer.hpp"

namespace srpgnc::app {

namespace {
#include "embedded_default_scenario.inc"  // kDefaultScenarioText, kDefaultScenarioDir

//! The signal that asked the run to stop (SIGINT, SIGTERM), 0 when none: checked after each
//! control tick, so the run ends at the next tick with what it has.
volatile std::sig_atomic_t gStopSignal = 0;
extern "C" void onStopSignal(int signal) { gStopSignal = signal; }

//! The run's files (written on their own thread) and a progress bar on a TTY.
class RunObserver final : public sim::SimObserver {
 public:
  RunObserver(const io::Scenario& sc, const std::string& outDir, bool bar) : files_(sc, outDir), bar_(bar) {}
  void onSample(const sim::Sample& s) override { files_.onSample(s); }
  void onAttitude(const sim::AttitudeKnot& knot) override { files_.onAttitude(knot); }
  void onProgress(double t, double duration) override {
    if (!bar_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - lastDraw_ < std::chrono::milliseconds(200)) return;
    lastDraw_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double days = secondsToDays(t), total = secondsToDays(duration);
    const int filled = static_cast<int>(30.0 * days / total);
    std::fprintf(stderr, "\r[%-30.*s] %6.2f/%.2f d  elapsed %5.1f s  %6.1f d/s", filled,
                 "##############################", days, total, elapsed, days / std::max(elapsed, 1e-9));
  }
  bool stopRequested() override { return gStopSignal != 0; }
  void close() { files_.close(); }

 private:
  io::RunWriter files_;
  bool bar_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point lastDraw_ = start_;
};
}  // namespace

int commandRun(const RunOptions& o) {
  const bool quiet = o.quiet;
  // The embedded S2 resolves its files (body, field) in the data folder of this installation.
  io::Scenario sc = !o.scenario ? io::parseScenario(kDefaultScenarioText,
                                                    "(embedded default: scenarios/paper/s2_stationkeeping_qlaw.yaml)",
                                                    dataDir() + "/scenarios/paper")
                                : io::loadScenario(*o.scenario);
  sc.config.keepSamples = false;  // streamed to trajectory.csv
  const std::string outDir = o.outDir.empty() ? "runs/" + sc.name : o.outDir;
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec || !fs::is_directory(outDir)) {
    throw OutputError(outDir + ": cannot create the output folder" +
                      (ec ? " (" + ec.message() + ")" : " (not a folder)"));
  }
  const io::OutputFolderLock lock(outDir);  // a second run into this folder is refused (exit 5)
  // An older run's files must never pass for this run's: remove them first (each is written
  // under a temporary name and renamed when complete).
  for (const char* stale : {"trajectory.csv", "summary.json", "trajectory.oem", "attitude.aem"}) {
    fs::remove(fs::path(outDir) / stale, ec);
    if (ec)
      throw OutputError((fs::path(outDir) / stale).string() + ": cannot remove the previous run's file (" +
                        ec.message() + ")");
  }
  gStopSignal = 0;
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);

  const bool bar = !quiet && isatty(STDERR_FILENO) != 0;
  if (!quiet) std::printf("srpgnc run: %s (%s)\n", sc.name.c_str(), sc.file.c_str());
  RunObserver observer(sc, outDir, bar);
  const sim::SimResult result = sim::simulate(sc.config, observer);
  if (bar) std::fprintf(stderr, "\n");
  observer.close();
  io::writeSummaryJson(outDir + "/summary.json", sc, result);
  if (!quiet) {
    const sim::Convergence& c = result.convergence;
    std::printf("  simulated %.3f d in %.3f s (%ld RHS evaluations, %ld steps, %ld control updates)\n",
                secondsToDays(result.tEnd), result.wallSeconds, result.solver.rhsEvals, result.solver.steps,
                result.control.updates);
    for (const sim::Event& e : result.events)
      std::printf("  event: %s at %.3f d\n", sim::toString(e.kind), secondsToDays(e.t));
    if (c.converged) {
      std::printf("  converged (orbit mean, about the reference origin) at %.2f d; strict: %s\n",
                  secondsToDays(c.tConverged),
                  c.strictConverged ? (std::to_string(secondsToDays(c.tStrictConverged)) + " d").c_str() : "no");
    } else {
      std::printf("  not converged (orbit-mean criterion)\n");
    }
    if (c.finalMeanAvailable) {
      std::printf("  final one-orbit mean errors: da = %.1f m, de = %.4f\n", c.finalMeanErrors(0),
                  c.finalMeanErrors(1));
    }
    std::printf("  wrote %s/trajectory.csv%s%s and %s/summary.json\n", outDir.c_str(),
                sc.writeOem ? ", trajectory.oem" : "", sc.writeAem ? ", attitude.aem" : "", outDir.c_str());
  }
  if (result.failed()) {
    std::fprintf(stderr, "srpgnc: %s\n", result.failureMessage().c_str());
    return 3;
  }
  if (!result.complete) {
    std::fprintf(stderr, "srpgnc: interrupted by signal %d at %.3f d; wrote the run so far (\"complete\": false)\n",
                 static_cast<int>(gStopSignal), secondsToDays(result.tEnd));
    return 128 + static_cast<int>(gStopSignal);  // the shell convention: 130 for SIGINT, 143 for SIGTERM
  }
  return 0;
}

}  // namespace srpgnc::app
