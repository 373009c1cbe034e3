#pragma once
//! Files a run writes: trajectory.csv, streamed sample by sample as an observer of the loop
//! (columns documented in scenarios/README.md), and summary.json.
#include <fstream>
#include <string>
#include <vector>

#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"

namespace srpgnc::io {

//! Column names of trajectory.csv, in order.
[[nodiscard]] const std::vector<std::string>& trajectoryColumns();

//! The numbers of one row, in the order of trajectoryColumns() (the last column, the elements
//! status, is text and not among them).
[[nodiscard]] std::vector<double> trajectoryRow(const sim::Sample& s);

//! Streams samples to trajectory.csv; only finite numbers ever reach it (the loop stops at a
//! non-finite sample with an event).
class TrajectoryCsvWriter final : public sim::SimObserver {
 public:
  //! Opens the file and writes the header; InputError when it cannot be written.
  explicit TrajectoryCsvWriter(const std::string& path);
  void onSample(const sim::Sample& sample) override;
  //! Flush and close; InputError when any write failed.
  void close();

 private:
  std::string path_;
  std::ofstream out_;
  std::string line_;
};

void writeSummaryJson(const std::string& path, const Scenario& scenario, const sim::SimResult& result);

}  // namespace srpgnc::io
