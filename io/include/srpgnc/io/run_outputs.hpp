#pragma once
//! Files a run writes: trajectory.csv, streamed sample by sample as an observer of the loop
//! (columns documented in scenarios/README.md), and summary.json.
#include <array>
#include <fstream>
#include <string>
#include <vector>

#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"

namespace srpgnc::io {

//! Column names of trajectory.csv, in order: the numbers, then kTrajectoryTextColumns of text.
[[nodiscard]] const std::vector<std::string>& trajectoryColumns();
inline constexpr std::size_t kTrajectoryTextColumns = 2;  //!< elements_status, control_mode

//! The numbers of one row, in the order of trajectoryColumns() (the text columns not among them).
[[nodiscard]] std::vector<double> trajectoryRow(const sim::Sample& s);
//! The text columns of one row.
[[nodiscard]] std::array<const char*, kTrajectoryTextColumns> trajectoryText(const sim::Sample& s);

//! Streams samples to trajectory.csv; only finite numbers ever reach it (the loop stops at a
//! non-finite sample with an event).
//! The file is written under PATH.partial and renamed to PATH by close(), so that a PATH
//! present is always a complete file.
class TrajectoryCsvWriter final : public sim::SimObserver {
 public:
  //! Opens PATH.partial and writes the header; OutputError when it cannot be written.
  explicit TrajectoryCsvWriter(const std::string& path);
  void onSample(const sim::Sample& sample) override;
  //! Flush, close and rename; OutputError when any write failed (the partial file is removed).
  void close();

 private:
  std::string path_;
  std::string partial_;
  std::ofstream out_;
  std::string line_;
};

//! summary.json, written to a temporary name and renamed; OutputError on any write failure.
void writeSummaryJson(const std::string& path, const Scenario& scenario, const sim::SimResult& result);
//! The text of summary.json (docs/schema/summary.schema.json).
[[nodiscard]] std::string summaryJson(const Scenario& scenario, const sim::SimResult& result);

//! Write `text` to `path` through PATH.partial and a rename; OutputError naming the path.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace srpgnc::io
