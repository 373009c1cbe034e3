#pragma once
//! Files a run writes: trajectory.csv, streamed sample by sample as an observer of the loop
//! (columns documented in scenarios/README.md), and summary.json.
#include <array>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "srpgnc/io/output_file.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"

namespace srpgnc::io {

//! One column of trajectory.csv, described once: the writer, the Python arrays, the golden test
//! and the column reference of scenarios/README.md all take it from trajectoryColumnTable().
struct TrajectoryColumn {
  std::string_view name;                              //!< CSV header
  std::string_view unit;                              //!< "m", "rad", "-", ...
  std::string_view meaning;                           //!< one line
  double (*value)(const sim::Sample&) = nullptr;      //!< a number column
  const char* (*text)(const sim::Sample&) = nullptr;  //!< or a text column (after the numbers)
  double goldenAbs = 0.0;                             //!< golden-file tolerance [unit], or
  double goldenRel = 0.0;   //!< relative to the column's largest magnitude (signals spanning decades)
  bool navigation = false;  //!< written only by a run with `navigation` (the filter's error columns)
};
//! Every column in file order: the numbers, then kTrajectoryTextColumns of text.
[[nodiscard]] std::span<const TrajectoryColumn> trajectoryColumnTable() noexcept;
inline constexpr std::size_t kTrajectoryTextColumns = 2;  //!< elements_status, control_mode
//! The "## trajectory.csv" table of scenarios/README.md, generated from the column table.
[[nodiscard]] std::string trajectoryReferenceMarkdown();

//! Column names of trajectory.csv, in order (the table's names; the navigation columns with
//! `navigation` only).
[[nodiscard]] const std::vector<std::string>& trajectoryColumns(bool navigation = false);
//! The numbers of one row, in the order of trajectoryColumns() (the text columns not among them).
[[nodiscard]] std::vector<double> trajectoryRow(const sim::Sample& s, bool navigation = false);
//! The text columns of one row.
[[nodiscard]] std::array<const char*, kTrajectoryTextColumns> trajectoryText(const sim::Sample& s);

//! Streams samples to trajectory.csv; only finite numbers ever reach it (the loop stops at a
//! non-finite sample with an event).
//! The file is written under a unique temporary name and renamed to PATH by close()
//! (srpgnc/io/output_file.hpp), so that a PATH present is always a complete file.
class TrajectoryCsvWriter final : public sim::SimObserver {
 public:
  //! Creates the temporary; OutputError when it cannot be written. With `navigation` the
  //! filter's error columns are written too.
  explicit TrajectoryCsvWriter(const std::string& path, bool navigation = false);
  //! Rows go to the file in blocks of about 1 MiB: OutputError (the partial file removed) when
  //! a block cannot be written.
  void onSample(const sim::Sample& sample) override;
  //! Flush, close and rename; OutputError when any write failed (the partial file is removed).
  void close();

 private:
  OutputFile out_;  //!< destroyed before close(): the temporary removed
  static constexpr std::size_t kRowBlockBytes = 1 << 20;
  std::string rows_;  //!< rows not yet written
  bool navigation_ = false;
};

//! summary.json, written to a temporary name and renamed; OutputError on any write failure.
void writeSummaryJson(const std::string& path, const Scenario& scenario, const sim::SimResult& result);
//! The text of summary.json (docs/schema/summary.schema.json).
[[nodiscard]] std::string summaryJson(const Scenario& scenario, const sim::SimResult& result);

//! Write `text` to `path` through an OutputFile (a unique temporary and a rename); OutputError
//! naming the path.
void writeFileAtomically(const std::string& path, const std::string& text);
//! The same for the concatenation of `pieces` (a header and a large body, without joining them).
void writeFileAtomically(const std::string& path, std::initializer_list<std::string_view> pieces);

}  // namespace srpgnc::io
