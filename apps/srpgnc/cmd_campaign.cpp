//! `srpgnc campaign CAMPAIGN.yaml [--out DIR] [--jobs N] [--resume] [--quiet] [--export-case K]`
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#ifdef SRPGNC_HAVE_MPI
#include <mpi.h>
#endif

#include "commands.hpp"
#include "srpgnc/io/campaign.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/run_outputs.hpp"

namespace srpgnc::app {

namespace {

volatile std::sig_atomic_t gCampaignStop = 0;
extern "C" void onCampaignSignal(int signal) { gCampaignStop = signal; }

//! The outcome and convergence time of a cases.csv row (for campaign.json after a resume).
CaseResult resultOfRow(const std::string& line, std::size_t nDraws) {
  CaseResult r;
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  r.k = std::stol(cells.at(0));
  (void)valueOf(kCaseOutcomeNames, cells.at(1 + nDraws), r.outcome);
  const std::string& t = cells.at(2 + nDraws);
  r.tConverged_day = t.empty() ? -1.0 : std::stod(t);
  return r;
}

//! Run case K, keeping its trajectory as keep_trajectories says (DIR/trajectories/case_K.csv).
CaseResult runKept(const CampaignSpec& spec, long k, ScenarioFiles& files, const std::string& outDir) {
  const bool keepAll = spec.keep == KeepTrajectories::kAll, keepFailures = spec.keep == KeepTrajectories::kFailures;
  const std::string traj = keepAll || keepFailures
                               ? (std::filesystem::path(outDir) / "trajectories" / ("case_" + std::to_string(k) + ".csv")).string()
                               : std::string();
  CaseResult r = runCase(spec, k, files, traj);
  if (keepFailures && r.outcome == CaseOutcome::kConverged) std::filesystem::remove(traj);
  return r;
}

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
      row = caseRow(runKept(spec, k, files, outDir));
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

  if (o.exportCase) {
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
    throw InputError("this srpgnc was built without MPI (libopenmpi-dev): run campaigns with --jobs N instead of mpirun");
  }
#endif
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  // Under MPI each rank is one process on one core: rank 0 runs one worker thread beside
  // handing out cases, unless --jobs says otherwise.
  const int jobs = o.jobs ? *o.jobs : (ranks > 1 ? 1 : static_cast<int>(hw));
  const int workers = ranks > 1 ? ranks - 1 + jobs : jobs;  // every worker rank and rank 0's threads
  const bool quiet = o.quiet;
  const bool bar = !quiet && isatty(STDERR_FILENO) != 0;
  const std::size_t nDraws = drawColumns(spec).size();
  const fs::path journal = fs::path(outDir) / "cases.partial.csv";
  const fs::path casesCsv = fs::path(outDir) / "cases.csv", summary = fs::path(outDir) / "campaign.json";

  // Resume: the intact rows of the journal, written for the same inputs, are done; a damaged
  // line's case runs again (readJournal).
  std::map<long, std::string> rows;
  if (o.resume) {
    std::vector<std::string> damaged;
    rows = readJournal(journal.string(), spec, damaged);
    for (const std::string& d : damaged) std::fprintf(stderr, "srpgnc: warning: %s\n", d.c_str());
  }
  for (const fs::path& p : {casesCsv, summary}) fs::remove(p, ec);
  {
    // The journal rewritten with the rows kept, atomically: a failed write leaves the old one.
    std::string text = journalHeader(spec) + casesHeader(spec);
    for (const auto& [k, line] : rows) text += journalLine(line);
    writeFileAtomically(journal.string(), text);
  }
  std::vector<long> pending;
  for (long k = 0; k < spec.cases; ++k) {
    if (rows.count(k) == 0) pending.push_back(k);
  }
  if (spec.keep != KeepTrajectories::kNone) fs::create_directories(fs::path(outDir) / "trajectories", ec);
  if (!quiet) {
    std::printf("srpgnc campaign: %s (%ld cases, %zu to run, %d workers) -> %s\n", spec.name.c_str(), spec.cases,
                pending.size(), workers, outDir.c_str());
  }

  gCampaignStop = 0;
  std::signal(SIGINT, onCampaignSignal);
  std::signal(SIGTERM, onCampaignSignal);
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  std::ofstream out(journal, std::ios::app);
  std::map<CaseOutcome, long> seen;
  long done = 0;
  // The first output error (the journal, a kept trajectory) stops handing out cases; the
  // campaign then exits 5 naming it (nothing after it would be saved).
  std::atomic<bool> outputFailed{false};
  std::string outputError;
  ScenarioFiles files;
  // Every finished case, from a local thread or another rank: appended to the journal and
  // flushed (a killed campaign loses at most the cases in flight), counted, shown.
  const auto record = [&](const std::string& row) {
    const std::string line = row.substr(0, row.size() - 1);
    long k = 0;
    if (!parseCaseRow(line, nDraws, k)) return;
    const CaseResult r = resultOfRow(line, nDraws);
    const std::lock_guard<std::mutex> g(lock);
    out << journalLine(line);
    out.flush();
    if (!out && !outputFailed.exchange(true)) outputError = journal.string() + ": write failed (" + std::strerror(errno) + ")";
    rows[k] = line;
    ++seen[r.outcome];
    ++done;
    if (bar) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double eta = elapsed / static_cast<double>(done) * static_cast<double>(pending.size() - static_cast<std::size_t>(done));
      std::fprintf(stderr, "\r%ld/%zu cases  converged %ld  bound %ld  escape %ld  impact %ld  failed %ld  ETA %.0f s   ", done,
                   pending.size(), seen[CaseOutcome::kConverged], seen[CaseOutcome::kBoundNotConverged],
                   seen[CaseOutcome::kEscape], seen[CaseOutcome::kImpact], seen[CaseOutcome::kNumericalFailure], eta);
    }
  };
  const auto worker = [&] {
    for (std::size_t i; gCampaignStop == 0 && !outputFailed && (i = next++) < pending.size();) {
      try {
        record(caseRow(runKept(spec, pending[i], files, outDir)));
      } catch (const OutputError& ex) {
        const std::lock_guard<std::mutex> g(lock);
        if (!outputFailed.exchange(true)) outputError = ex.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < jobs; ++t) pool.emplace_back(worker);
#ifdef SRPGNC_HAVE_MPI
  if (ranks > 1) {
    // Hand out cases on request (dynamic: cases differ in cost by 10x) from the same queue as the
    // local threads; poll so that an idle rank 0 does not spin a core in MPI_Recv.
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
      const std::size_t i = gCampaignStop == 0 && !outputFailed ? next++ : pending.size();
      long k = i < pending.size() ? pending[i] : -1;
      MPI_Send(&k, 1, MPI_LONG, status.MPI_SOURCE, kTagCase, MPI_COMM_WORLD);
      if (k < 0) ++stopped;
    }
  }
#endif
  for (std::thread& t : pool) t.join();
  out.close();
  if (bar) std::fprintf(stderr, "\n");
  if (outputFailed) throw OutputError(outputError);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (gCampaignStop != 0) {
    std::fprintf(stderr, "srpgnc: campaign interrupted by signal %d after %ld of %zu cases; `--resume` finishes it\n",
                 static_cast<int>(gCampaignStop), done, pending.size());
    return 128 + static_cast<int>(gCampaignStop);
  }
  // Final files: the rows in case order, and the statistics.
  std::string text = casesHeader(spec);
  std::vector<CaseResult> results;
  for (const auto& [k, line] : rows) {
    text += line + "\n";
    results.push_back(resultOfRow(line, nDraws));
  }
  writeFileAtomically(casesCsv.string(), text);
  writeFileAtomically(summary.string(), campaignJson(spec, results, wall, workers));
  fs::remove(journal, ec);
#ifdef SRPGNC_HAVE_MPI
  if (ranks > 1 || launchedByMpi()) MPI_Finalize();
#endif
  if (!quiet) {
    std::printf("  %zu cases in %.1f s (%.2f cases/s)", pending.size(), wall, static_cast<double>(pending.size()) / std::max(wall, 1e-9));
    std::map<CaseOutcome, long> all;
    for (const CaseResult& r : results) ++all[r.outcome];
    for (const auto& entry : kCaseOutcomeNames) std::printf(", %s %ld", entry.name, all[entry.value]);
    std::printf("\n  wrote %s and %s\n", casesCsv.string().c_str(), summary.string().c_str());
  }
  return 0;
}

}  // namespace srpgnc::app
