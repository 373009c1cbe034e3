#include "srpgnc/io/run_writer.hpp"

#include <utility>

namespace srpgnc::io {

namespace {
void reserve(std::vector<sim::Sample>& samples, std::vector<sim::AttitudeKnot>& knots, std::size_t n) {
  samples.reserve(n);
  knots.reserve(n);
}
}  // namespace

RunWriter::RunWriter(const Scenario& scenario, const std::string& outDir)
    : csv_(outDir + "/trajectory.csv", scenario.config.navigation.enabled) {
  if (scenario.writeOem || scenario.writeAem)
    ccsds_ = std::make_unique<CcsdsWriter>(scenario, outDir, scenario.writeOem, scenario.writeAem);
  reserve(filling_.samples, filling_.knots, kBatchItems);
  reserve(pending_.samples, pending_.knots, kBatchItems);
  thread_ = std::thread(&RunWriter::writeBatches, this);
}

RunWriter::~RunWriter() { stopThread(); }

void RunWriter::onSample(const sim::Sample& sample) {
  filling_.samples.push_back(sample);
  if (filling_.size() >= kBatchItems) handOver();
}

void RunWriter::onAttitude(const sim::AttitudeKnot& knot) {
  filling_.knots.push_back(knot);
  if (filling_.size() >= kBatchItems) handOver();
}

void RunWriter::close() {
  if (filling_.size() > 0) handOver();
  stopThread();
  rethrowError();
  csv_.close();
  if (ccsds_) ccsds_->close();
}

void RunWriter::handOver() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !pendingFull_; });
    std::swap(filling_, pending_);
    pendingFull_ = true;
  }
  changed_.notify_all();
  filling_.samples.clear();
  filling_.knots.clear();
  rethrowError();
}

void RunWriter::rethrowError() {
  std::exception_ptr error;
  {
    const std::lock_guard lock(mutex_);
    if (errorRethrown_) return;
    error = error_;
    errorRethrown_ = error != nullptr;
  }
  if (error) std::rethrow_exception(error);
}

void RunWriter::stopThread() noexcept {
  {
    const std::lock_guard lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RunWriter::writeBatches() {
  Batch working;
  reserve(working.samples, working.knots, kBatchItems);
  bool failed = false;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return pendingFull_ || done_; });
      if (!pendingFull_) return;  // stopped, and nothing left to write
      std::swap(working, pending_);
      pendingFull_ = false;
    }
    changed_.notify_all();
    // Samples feed trajectory.csv and the OEM, knots the AEM: separate files, so each kind's
    // own order is all that matters. After a failure the batches are only emptied, so that the
    // loop never waits on this thread.
    if (!failed) {
      try {
        for (const sim::Sample& s : working.samples) {
          csv_.onSample(s);
          if (ccsds_) ccsds_->onSample(s);
        }
        if (ccsds_)
          for (const sim::AttitudeKnot& k : working.knots) ccsds_->onAttitude(k);
      } catch (...) {
        failed = true;
        const std::lock_guard lock(mutex_);
        error_ = std::current_exception();
      }
    }
    working.samples.clear();
    working.knots.clear();
  }
}

}  // namespace srpgnc::io
