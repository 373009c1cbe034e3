#include "srpgnc/io/campaign_runner.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/output_file.hpp"
#include "srpgnc/io/run_outputs.hpp"

namespace srpgnc::io {

namespace {

namespace fs = std::filesystem;

//! The outcome and convergence time of a cases.csv row (a resumed or remote case).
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

}  // namespace

CaseResult runCaseKept(const CampaignSpec& spec, long k, ScenarioFiles& files, const std::string& outDir) {
  const bool keepAll = spec.keep == KeepTrajectories::kAll, keepFailures = spec.keep == KeepTrajectories::kFailures;
  const std::string traj = !outDir.empty() && (keepAll || keepFailures)
                               ? (fs::path(outDir) / "trajectories" / ("case_" + std::to_string(k) + ".csv")).string()
                               : std::string();
  CaseResult r = runCase(spec, k, files, traj);
  if (!traj.empty() && keepFailures && r.outcome == CaseOutcome::kConverged) fs::remove(traj);
  return r;
}

CampaignRun runCampaign(const CampaignSpec& spec, const CampaignRunOptions& o) {
  CampaignRun run;
  const std::size_t nDraws = drawColumns(spec).size();
  const bool toFiles = !o.outDir.empty();
  std::map<long, std::pair<CaseResult, std::string>> known;  // by case: result and row
  CampaignProgress progress;                                 // its `damaged` is filled on resume, before the first case
  const fs::path journal = toFiles ? fs::path(o.outDir) / "cases.partial.csv" : fs::path();
  std::optional<AppendFile> out;  // the journal, appended to
  if (toFiles) {
    // Resume: the intact rows of the journal, written for the same inputs, are done; a damaged
    // line's case runs again (readJournal).
    if (o.resume) {
      for (const auto& [k, line] : readJournal(journal.string(), spec, progress.damaged))
        known[k] = {resultOfRow(line, nDraws), line};
    }
    std::error_code ec;
    for (const char* name : {"cases.csv", "campaign.json"}) fs::remove(fs::path(o.outDir) / name, ec);
    // The journal rewritten with the rows kept, atomically: a failed write leaves the old one.
    std::string text = journalHeader(spec) + casesHeader(spec);
    for (const auto& [k, entry] : known) text += journalLine(entry.second);
    writeFileAtomically(journal.string(), text);
    if (spec.keep != KeepTrajectories::kNone) fs::create_directories(fs::path(o.outDir) / "trajectories", ec);
    out.emplace(journal.string());
  }
  std::vector<long> pending;
  for (long k = 0; k < spec.cases; ++k) {
    if (known.count(k) == 0) pending.push_back(k);
  }

  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  progress.pending = pending.size();
  if (o.onStart) o.onStart(progress);
  // The first output error (the journal, a kept trajectory) stops handing out cases; it is
  // thrown after the cases in flight (nothing after it would be saved).
  std::atomic<bool> outputFailed{false};
  std::string outputError;
  const auto stopNow = [&] { return outputFailed.load() || (o.stopRequested && o.stopRequested()); };
  // Every finished case: appended to the journal and flushed (a killed campaign loses at most
  // the cases in flight), kept, reported.
  const auto record = [&](CaseResult r, std::string row) {
    const std::lock_guard<std::mutex> g(lock);
    if (toFiles) {
      if (!out->append(journalLine(row)) && !outputFailed.exchange(true))
        outputError = journal.string() + ": write failed (" + std::strerror(errno) + ")";
    }
    ++progress.done;
    ++progress.outcomes[r.outcome];
    progress.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o.onCase) o.onCase(r, progress);
    const long k = r.k;
    known[k] = {std::move(r), std::move(row)};
  };
  ScenarioFiles files;  // shared by the threads: each body, field and mesh read once
  const auto worker = [&] {
    for (std::size_t i; !stopNow() && (i = next++) < pending.size();) {
      try {
        CaseResult r = runCaseKept(spec, pending[i], files, o.outDir);
        std::string row = caseRow(r);
        row.pop_back();  // the newline
        record(std::move(r), std::move(row));
      } catch (const OutputError& ex) {
        const std::lock_guard<std::mutex> g(lock);
        if (!outputFailed.exchange(true)) outputError = ex.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < o.jobs; ++t) pool.emplace_back(worker);
  if (o.remote) {
    const std::function<long()> nextCase = [&]() -> long {
      if (stopNow()) return -1;
      const std::size_t i = next++;
      return i < pending.size() ? pending[i] : -1;
    };
    const std::function<void(const std::string&)> recordRow = [&](const std::string& row) {
      const std::string line = row.empty() || row.back() != '\n' ? row : row.substr(0, row.size() - 1);
      long k = 0;
      if (parseCaseRow(line, nDraws, k)) record(resultOfRow(line, nDraws), line);
    };
    o.remote(nextCase, recordRow);
  }
  for (std::thread& t : pool) t.join();
  out.reset();
  if (outputFailed) throw OutputError(outputError);
  run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.ran = progress.done;
  run.stopped = o.stopRequested && o.stopRequested();
  for (auto& [k, entry] : known) {
    run.results.push_back(std::move(entry.first));
    run.rows.push_back(std::move(entry.second));
  }
  return run;
}

void writeCampaignOutputs(const CampaignSpec& spec, const CampaignRun& run, const std::string& outDir, int workers) {
  std::string text = casesHeader(spec);
  for (const std::string& row : run.rows) text += row + "\n";
  writeFileAtomically((fs::path(outDir) / "cases.csv").string(), text);
  writeFileAtomically((fs::path(outDir) / "campaign.json").string(),
                      campaignJson(spec, run.results, run.wall, workers));
  std::error_code ec;
  fs::remove(fs::path(outDir) / "cases.partial.csv", ec);
}

}  // namespace srpgnc::io
