#pragma once
//! The files `srpgnc run` streams as the loop goes: trajectory.csv and, when the scenario asks
//! for them, trajectory.oem and attitude.aem, formatted on a thread of their own so that the
//! text of a run (about as much work as the simulation; docs/runner.md) overlaps the loop.
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "srpgnc/io/ccsds.hpp"
#include "srpgnc/io/run_outputs.hpp"

namespace srpgnc::io {

//! An observer that copies each sample and attitude knot into a batch and hands full batches
//! to a writing thread, which passes them, in their order, to a TrajectoryCsvWriter and a
//! CcsdsWriter. The files are those the two writers make when called directly, byte for byte.
class RunWriter final : public sim::SimObserver {
 public:
  //! Opens the files (OutputError naming the one that cannot be written) and starts the thread.
  RunWriter(const Scenario& scenario, const std::string& outDir);
  //! Stops the thread. Without close() the files stay under their .partial names.
  ~RunWriter() override;
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  //! Queued for the thread; rethrows on this thread what the writing thread threw.
  void onSample(const sim::Sample& sample) override;
  void onAttitude(const sim::AttitudeKnot& knot) override;
  //! Writes what is queued, joins the thread, then closes and renames the files (OutputError
  //! on any failed write, or what the writing thread threw).
  void close();

 private:
  struct Batch {
    std::vector<sim::Sample> samples;
    std::vector<sim::AttitudeKnot> knots;
    [[nodiscard]] std::size_t size() const noexcept { return samples.size() + knots.size(); }
  };
  //! Items a batch holds before it is handed over: a hand-over every few days of a run, and
  //! about 0.5 MB for the three batches (this thread's, the one handed over, the one written).
  static constexpr std::size_t kBatchItems = 256;

  TrajectoryCsvWriter csv_;
  std::unique_ptr<CcsdsWriter> ccsds_;
  Batch filling_;  //!< this thread's
  Batch pending_;  //!< handed over, not yet taken (guarded by mutex_)
  bool pendingFull_ = false;
  bool done_ = false;
  std::exception_ptr error_;  //!< the first exception of the writing thread (guarded by mutex_)
  bool errorRethrown_ = false;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread thread_;  //!< last: started once everything above exists

  void handOver();
  void rethrowError();
  void stopThread() noexcept;
  void writeBatches();  //!< the writing thread
};

}  // namespace srpgnc::io
