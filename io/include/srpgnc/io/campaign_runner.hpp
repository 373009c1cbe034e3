#pragma once
//! The one campaign runner: a queue of cases worked by threads (and, through `remote`, by the
//! ranks of an MPI job), with the journal, resume, kept trajectories, progress and stop of
//! docs/campaigns.md. The `srpgnc campaign` command and `srpgnc.campaign` in Python both run
//! campaigns through runCampaign().
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "srpgnc/io/campaign.hpp"

namespace srpgnc::io {

//! What has happened so far, for a progress display.
struct CampaignProgress {
  std::size_t done = 0;                  //!< cases finished in this run
  std::size_t pending = 0;               //!< cases this run has to do
  std::map<CaseOutcome, long> outcomes;  //!< of the finished ones
  double elapsed = 0.0;                  //!< [s] since the first case started
  std::vector<std::string> damaged;      //!< journal lines left out on resume, described (known at onStart)
};

struct CampaignRunOptions {
  int jobs = 1;  //!< local worker threads
  //! Output folder: the journal DIR/cases.partial.csv (each finished case appended and flushed)
  //! and the kept trajectories. Empty: nothing is written (the results are returned only).
  std::string outDir;
  bool resume = false;  //!< keep the intact rows of the folder's journal (needs outDir)
  //! Called once the journal is read, before the first case (progress.pending is known).
  std::function<void(const CampaignProgress&)> onStart;
  //! Called after each case, under the runner's lock.
  std::function<void(const CaseResult&, const CampaignProgress&)> onCase;
  //! Polled before each case is handed out: true stops the campaign (the cases in flight finish).
  std::function<bool()> stopRequested;
  //! Extra workers fed from the same queue (the ranks of an MPI job). Called once on the calling
  //! thread while the local threads run: `next()` hands out the next case (-1: none left or
  //! stopped); `record(row)` takes a finished case as its cases.csv row (caseRow()).
  std::function<void(const std::function<long()>& next, const std::function<void(const std::string&)>& record)> remote;
};

struct CampaignRun {
  //! Every case known in case order: the journal's kept rows and the ones run now. Cases run
  //! here (or by `remote`) have every field; resumed ones the outcome and convergence time.
  std::vector<CaseResult> results;
  std::vector<std::string> rows;  //!< their cases.csv rows (without the newline)
  std::size_t ran = 0;            //!< cases run in this call
  double wall = 0.0;              //!< [s] of this call's cases
  bool stopped = false;           //!< stopRequested() ended it early
};

//! Case K (runCase) with its trajectory kept as the spec's keep_trajectories says, in
//! DIR/trajectories/case_K.csv (nothing kept when outDir is empty).
[[nodiscard]] CaseResult runCaseKept(const CampaignSpec& spec, long k, ScenarioFiles& files, const std::string& outDir);

//! Run the campaign's cases. A case's failure is its outcome; an OutputError (the journal, a
//! kept trajectory) stops handing out cases and is thrown once the cases in flight finish.
[[nodiscard]] CampaignRun runCampaign(const CampaignSpec& spec, const CampaignRunOptions& options);

//! DIR/cases.csv and DIR/campaign.json of a finished run, written atomically; the journal removed.
void writeCampaignOutputs(const CampaignSpec& spec, const CampaignRun& run, const std::string& outDir, int workers);

}  // namespace srpgnc::io
