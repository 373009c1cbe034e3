//! `srpgnc campaign CAMPAIGN.yaml [--out DIR] [--jobs N] [--resume] [--quiet] [--export-case K]`
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <thread>

#ifdef SRPGNC_HAVE_MPI
#include <mpi.h>
#endif

#include "commands.hpp"
#include "srpgnc/io/campaign.hpp"
#include "srpgnc/io/campaign_runner.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/output_file.hpp"
#include "srpgnc/io/run_outputs.hpp"

namespace srpgnc::app {

namespace {

volatile std::sig_atomic_t gCampaignStop = 0;
extern "C" void onCampaignSignal(int signal) { gCampaignStop = signal; }

//! Under mpirun (OpenMPI sets OMPI_COMM_WORLD_SIZE; PMI launchers set PMI_SIZE).
bool launchedByMpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

#ifdef SRPGNC_HAVE_MPI
constexpr int kTagRequest = 1;  //!< worker -> rank 0: "give me a case" (payload: the last row, or empty)
constexpr int kTagCase = 2;     //!< rank 0 -> worker: a case index, -1 to stop

//! A worker rank: ask rank 0 for cases until told to stop, sending each finished row back.
int mpiWorker(const CampaignSpec& spec, const std::string& outDir) {
  ScenarioFiles files;
  std::string row;
  for (;;) {
    MPI_Send(row.data(), static_cast<int>(row.size()), MPI_CHAR, 0, kTagRequest, MPI_COMM_WORLD);
    long k = -1;
    MPI_Recv(&k, 1, MPI_LONG, 0, kTagCase, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (k < 0) break;
    try {
      row = caseRow(runCaseKept(spec, k, files, outDir));
    } catch (const OutputError& ex) {  // the first output error ends the whole job with exit 5
      std::fprintf(stderr, "srpgnc: output error: %s\n", ex.what());
      MPI_Abort(MPI_COMM_WORLD, 5);
    }
  }
  MPI_Finalize();
  return 0;
}
#endif

}  // namespace

int commandCampaign(const CampaignOptions& o) {
  CampaignSpec loaded = loadCampaign(o.campaign);
  // --cases N: the first N cases only (a quick look at a large campaign; the draws are unchanged).
  if (o.cases) loaded.cases = std::min<long>(loaded.cases, *o.cases);
  const CampaignSpec& spec = loaded;
  namespace fs = std::filesystem;
  const std::string outDir = o.outDir.empty() ? "runs/" + spec.name : o.outDir;
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec || !fs::is_directory(outDir)) throw OutputError(outDir + ": cannot create the output folder");

  std::optional<OutputFolderLock> lock;  // a second writer into this folder is refused (exit 5)
  if (o.exportCase) {
    lock.emplace(outDir);
    const long k = *o.exportCase;
    if (k >= spec.cases) {
      throw InputError("option --export-case: value " + std::to_string(k) + " must be below the campaign's " +
                       std::to_string(spec.cases) + " cases");
    }
    const std::string path = (fs::path(outDir) / ("case_" + std::to_string(k) + ".yaml")).string();
    writeFileAtomically(path, caseScenarioText(spec, k));
    std::printf("wrote %s (srpgnc run %s reproduces case %ld)\n", path.c_str(), path.c_str(), k);
    return 0;
  }

  int ranks = 1;
#ifdef SRPGNC_HAVE_MPI
  const bool mpi = launchedByMpi();
  if (mpi) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);  // only the main thread calls MPI
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    if (rank != 0) return mpiWorker(spec, outDir);
  }
#else
  if (launchedByMpi()) {
    throw InputError(
        "this srpgnc was built without MPI (libopenmpi-dev): run campaigns with --jobs N instead of mpirun");
  }
#endif
  lock.emplace(outDir);  // rank 0 (or the one process) owns the folder; worker ranks write into it
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  // Under MPI each rank is one process on one core: rank 0 runs one worker thread beside
  // handing out cases, unless --jobs says otherwise.
  const int jobs = o.jobs ? *o.jobs : (ranks > 1 ? 1 : static_cast<int>(hw));
  const int workers = ranks > 1 ? ranks - 1 + jobs : jobs;  // every worker rank and rank 0's threads
  const bool quiet = o.quiet;
  const bool bar = !quiet && isatty(STDERR_FILENO) != 0;

  CampaignRunOptions run;
  run.jobs = jobs;
  run.outDir = outDir;
  run.resume = o.resume;
  gCampaignStop = 0;
  std::signal(SIGINT, onCampaignSignal);
  std::signal(SIGTERM, onCampaignSignal);
  run.stopRequested = [] { return gCampaignStop != 0; };
  if (bar) {
    run.onCase = [](const CaseResult&, const CampaignProgress& p) {
      const auto count = [&](CaseOutcome c) {
        const auto it = p.outcomes.find(c);
        return it == p.outcomes.end() ? 0L : it->second;
      };
      const double eta = p.elapsed / static_cast<double>(p.done) * static_cast<double>(p.pending - p.done);
      std::fprintf(
          stderr, "\r%zu/%zu cases  converged %ld  bound %ld  escape %ld  impact %ld  failed %ld  ETA %.0f s   ",
          p.done, p.pending, count(CaseOutcome::kConverged), count(CaseOutcome::kBoundNotConverged),
          count(CaseOutcome::kEscape), count(CaseOutcome::kImpact), count(CaseOutcome::kNumericalFailure), eta);
    };
  }
#ifdef SRPGNC_HAVE_MPI
  if (ranks > 1) {
    // Hand out cases on request (dynamic: cases differ in cost by 10x) from the runner's queue;
    // poll so that an idle rank 0 does not spin a core in MPI_Recv.
    run.remote = [ranks](const std::function<long()>& nextCase, const std::function<void(const std::string&)>& record) {
      int stopped = 0;
      while (stopped < ranks - 1) {
        int flag = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &status);
        if (flag == 0) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          continue;
        }
        int size = 0;
        MPI_Get_count(&status, MPI_CHAR, &size);
        std::string row(static_cast<std::size_t>(size), '\0');
        MPI_Recv(row.data(), size, MPI_CHAR, status.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (!row.empty()) record(row);
        long k = nextCase();
        MPI_Send(&k, 1, MPI_LONG, status.MPI_SOURCE, kTagCase, MPI_COMM_WORLD);
        if (k < 0) ++stopped;
      }
    };
  }
#endif
  run.onStart = [&](const CampaignProgress& p) {
    for (const std::string& d : p.damaged) std::fprintf(stderr, "srpgnc: warning: %s\n", d.c_str());
    if (quiet) return;
    std::printf("srpgnc campaign: %s (%ld cases, %zu to run, %d workers) -> %s\n", spec.name.c_str(), spec.cases,
                p.pending, workers, outDir.c_str());
    std::fflush(stdout);
  };
  CampaignRun result = runCampaign(spec, run);
  if (bar) std::fprintf(stderr, "\n");
  if (result.stopped) {
    std::fprintf(stderr, "srpgnc: campaign interrupted by signal %d after %zu cases; `--resume` finishes it\n",
                 static_cast<int>(gCampaignStop), result.ran);
    return 128 + static_cast<int>(gCampaignStop);
  }
  writeCampaignOutputs(spec, result, outDir, workers);
#ifdef SRPGNC_HAVE_MPI
  if (ranks > 1 || launchedByMpi()) MPI_Finalize();
#endif
  const std::vector<CaseResult>& results = result.results;
  if (!quiet) {
    std::printf("  %zu cases in %.1f s (%.2f cases/s)", result.ran, result.wall,
                static_cast<double>(result.ran) / std::max(result.wall, 1e-9));
    std::map<CaseOutcome, long> all;
    for (const CaseResult& r : results) ++all[r.outcome];
    for (const auto& entry : kCaseOutcomeNames) std::printf(", %s %ld", entry.name, all[entry.value]);
    std::printf("\n  wrote %s and %s\n", (fs::path(outDir) / "cases.csv").string().c_str(),
                (fs::path(outDir) / "campaign.json").string().c_str());
  }
  return 0;
}

}  // namespace srpgnc::app
