#pragma once
//! Monte Carlo campaigns (docs/campaigns.md documents every key): a base scenario, a number of
//! cases and a seed, and dispersions. Case K is the base scenario's YAML tree with the values
//! drawn for K written into its keys (insertion error, truth that differs from the controller's
//! knowledge, navigation and pointing errors, epoch, control period), so that a case exported as
//! a scenario file reproduces the campaign's result bit for bit. Draws depend only on (seed, K).
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"

namespace srpgnc::io {

//! The draws of one case: splitmix64 from (seed, K), uniforms from 53 bits, normals by
//! Box-Muller, so the numbers are the same on every platform and compiler.
class CaseRng {
 public:
  CaseRng(std::uint64_t seed, long index) noexcept;
  [[nodiscard]] std::uint64_t next() noexcept;
  [[nodiscard]] double uniform() noexcept;  //!< [0, 1)
  [[nodiscard]] double normal() noexcept;   //!< N(0, 1)
  [[nodiscard]] Vec3 isotropic() noexcept;  //!< unit vector, uniform on the sphere

 private:
  std::uint64_t state_;
};

//! A scalar distribution: fixed, normal (mean, sigma) or uniform [lo, hi].
struct Distribution {
  enum class Kind { kFixed, kNormal, kUniform } kind = Kind::kFixed;
  double value = 0.0;  //!< fixed value, or the normal's mean
  double sigma = 0.0;
  double lo = 0.0, hi = 0.0;
  [[nodiscard]] double draw(CaseRng& rng) const noexcept;
};

enum class KeepTrajectories { kNone, kFailures, kAll };
inline constexpr std::array<EnumName<KeepTrajectories>, 3> kKeepTrajectoriesNames{
    {{KeepTrajectories::kNone, "none"}, {KeepTrajectories::kFailures, "failures"}, {KeepTrajectories::kAll, "all"}}};

//! What became of a case. kInvalidDraw: the draws made a scenario the reader refuses (its
//! message names the key and value), counted apart from numerical failures.
enum class CaseOutcome { kConverged, kBoundNotConverged, kEscape, kImpact, kNumericalFailure, kInvalidDraw };
inline constexpr std::array<EnumName<CaseOutcome>, 6> kCaseOutcomeNames{
    {{CaseOutcome::kConverged, "converged"},
     {CaseOutcome::kBoundNotConverged, "bound_not_converged"},
     {CaseOutcome::kEscape, "escape"},
     {CaseOutcome::kImpact, "impact"},
     {CaseOutcome::kNumericalFailure, "numerical_failure"},
     {CaseOutcome::kInvalidDraw, "invalid_draw"}}};

struct CampaignSpec {
  std::string name;
  std::string file;      //!< the campaign file
  std::string yamlText;  //!< the campaign file's bytes as they were read (campaign.json echoes them)
  //! What defines the cases, as (name, SHA-256) pairs: the program version, the campaign file as
  //! read, the base scenario and every file it reads. The journal's first line records them.
  std::vector<std::pair<std::string, std::string>> inputDigests;
  std::string baseFile;  //!< the base scenario file
  YAML::Node baseTree;   //!< its document, file paths made absolute
  Scenario nominal;      //!< the base scenario as loaded (nominal values)
  long cases = 0;
  std::uint64_t seed = 0;
  KeepTrajectories keep = KeepTrajectories::kNone;
  // Dispersions (absent: the base scenario's value).
  std::optional<Distribution> dvMagnitude_mmps;  //!< insertion error magnitude [mm/s]
  enum class Direction { kIsotropic, kPerAxis } dvDirection = Direction::kIsotropic;
  Vec3 dvAxisSigma_mmps = Vec3::Zero();  //!< per-axis normal insertion error [mm/s] (kPerAxis)
  double positionSigma_m = 0.0;          //!< [m] per-axis normal insertion position error
  std::optional<Distribution> sigmaScale, rho, s, epsFront, epsBack, muScale, c20Scale, c22Scale;
  YAML::Node truthGravity;  //!< a different truth gravity block (or null)
  double navPositionSigma_m = 0.0, navVelocitySigma_mps = 0.0;
  double navPositionBiasSigma_m = 0.0, navVelocityBiasSigma_mps = 0.0;
  double pointingSigma_deg = 0.0, pointingBiasSigma_deg = 0.0;
  std::optional<Distribution> epochOffset_day;  //!< drawn in whole seconds
  std::optional<Distribution> controlPeriod_s;
  //! Keys of the base's `navigation` block and their distributions (file units; integer keys
  //! rounded): dispersions.navigation_filter. With a `navigation` block every case also gets
  //! its own navigation seed (its initial error and measurement noise).
  std::vector<std::pair<std::string, Distribution>> navigationFilter;
};

//! Read and validate a campaign file (InputError naming file, key and value).
[[nodiscard]] CampaignSpec loadCampaign(const std::string& file);

//! The named values drawn for case K (the cases.csv columns between K and the outcome).
struct CaseDraws {
  std::vector<std::pair<std::string, double>> values;
  YAML::Node scenario;  //!< the case as a scenario document
};
[[nodiscard]] CaseDraws drawCase(const CampaignSpec& spec, long k);

//! Column names of the drawn values, in order (the same for every case).
[[nodiscard]] std::vector<std::string> drawColumns(const CampaignSpec& spec);

//! The case as scenario text (what `srpgnc campaign --export-case K` writes).
[[nodiscard]] std::string caseScenarioText(const CampaignSpec& spec, long k);

struct CaseResult {
  long k = 0;
  std::vector<double> draws;
  CaseOutcome outcome = CaseOutcome::kNumericalFailure;
  double tConverged_day = -1.0;  //!< < 0: not converged
  Vec5 finalMeanErrors = Vec5::Constant(std::nan(""));
  double rMin = 0.0, rMax = 0.0, alphaAtLimit = 0.0, wall = 0.0;
  double timeInShadow_day = 0.0;  //!< part of the solar disc hidden (truth.shadow)
  double starkMargin = 0.0;       //!< [m^2/s^2] the Stark model's margin at the insertion state
  std::string message;            //!< the failure, for numerical failures and exceptions
};

//! Run case K (no file written unless `trajectoryPath` is set: the case's trajectory.csv). Any
//! failure of the case is its outcome (a row with the message), except an OutputError writing
//! the trajectory, which is thrown: an output error never changes a case's outcome.
[[nodiscard]] CaseResult runCase(const CampaignSpec& spec, long k, ScenarioFiles& files,
                                 const std::string& trajectoryPath = "");

//! A number column of cases.csv after `outcome`, described once: caseRow, casesHeader, the
//! Python arrays (srpgnc.campaign) and docs/campaigns.md take them from caseNumberColumns().
//! Before them: `case`, the drawn values, `outcome`; after them: `message`.
struct CaseColumn {
  std::string_view name;                         //!< header
  std::string_view unit;                         //!< "day", "m", "-", ...
  std::string_view meaning;                      //!< one line
  double (*value)(const CaseResult&) = nullptr;  //!< NaN: an empty cell
  int decimals = -1;                             //!< -1: shortest round-trip form; else fixed decimals (wall_s)
};
[[nodiscard]] std::span<const CaseColumn> caseNumberColumns() noexcept;
//! The cases.csv column table of docs/campaigns.md, generated from caseNumberColumns().
[[nodiscard]] std::string caseColumnsMarkdown();

//! cases.csv: the header, and one row of a result (the row ends with a newline).
[[nodiscard]] std::string casesHeader(const CampaignSpec& spec);
[[nodiscard]] std::string caseRow(const CaseResult& r);
//! Parse a row back (resume): false when the line is not a complete row.
[[nodiscard]] bool parseCaseRow(const std::string& line, std::size_t draws, long& k);

//! The journal (cases.partial.csv): its first line, "# srpgnc campaign journal" and the
//! spec's inputDigests; then casesHeader(); then one journalLine per finished case.
[[nodiscard]] std::string journalHeader(const CampaignSpec& spec);
//! A row (without its newline) with its checksum: "ROW|<16 hex digits of SHA-256(ROW)>\n".
[[nodiscard]] std::string journalLine(const std::string& row);
//! The rows of a journal by case number, for --resume. A line whose checksum does not match
//! (a flipped byte, a cut line) or that is not a row of this spec is left out, its case run
//! again, and described in `damaged` with its line number. Throws InputError when the journal
//! was written for other inputs, naming each that changed (docs/campaigns.md).
[[nodiscard]] std::map<long, std::string> readJournal(const std::string& path, const CampaignSpec& spec,
                                                      std::vector<std::string>& damaged);

//! campaign.json from the results (sorted by K), wall time and worker count.
[[nodiscard]] std::string campaignJson(const CampaignSpec& spec, const std::vector<CaseResult>& results,
                                       double wallSeconds, int workers);

//! Wilson score interval (95 %) of k successes in n trials.
void wilsonInterval(long k, long n, double& lo, double& hi) noexcept;

}  // namespace srpgnc::io
