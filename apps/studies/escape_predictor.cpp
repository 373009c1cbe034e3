//! The escape predictor of docs/capture.md: for every case of a campaign, the insertion state's
//! confinement in the Stark model (orbit/stark.hpp: point mass + the Sun-facing SRP force of the
//! controller's knowledge) and the best energy removal per orbit inside the cone
//! (control/energy_removal.hpp), classified as
//!   confined  the Stark model confines it (margin > 0),
//!   savable   margin < 0 and -margin/|W| <= the threshold (default 0.5 orbit),
//!   lost      otherwise (or no energy confines it),
//! against the outcomes of the campaign's cases.csv: a Markdown confusion table.
//! usage: escape_predictor CAMPAIGN.yaml CASES.csv [--threshold X]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "srpgnc/control/energy_removal.hpp"
#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/io/campaign.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/input_file.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/io/yaml_reader.hpp"
#include "srpgnc/orbit/stark.hpp"

using namespace srpgnc;

namespace {
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

constexpr const char* kUsage = "usage: escape_predictor CAMPAIGN.yaml CASES.csv [--threshold X]";

struct Arguments {
  std::string campaign, cases;
  double threshold = 0.5;  //!< [orbits]
};

//! Every argument checked: two files, then at most one --threshold with a finite value in
//! (0, 1000]; io::InputError naming the argument otherwise.
Arguments parseArguments(int argc, char** argv) {
  Arguments a;
  std::vector<std::string> positional;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--threshold") {
      if (k + 1 >= argc) throw io::InputError("option --threshold: needs a value");
      const std::string text = argv[++k];
      std::size_t used = 0;
      double v = NAN;
      try {
        v = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != text.size() || !std::isfinite(v) || !(v > 0.0) || v > 1000.0)
        throw io::InputError("option --threshold: value '" + text + "' must be a number in (0, 1000] (orbits)");
      a.threshold = v;
    } else if (!arg.empty() && arg[0] == '-') {
      throw io::InputError("unknown option '" + arg + "'");
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.size() != 2) throw io::InputError("expected CAMPAIGN.yaml and CASES.csv");
  a.campaign = positional[0];
  a.cases = positional[1];
  return a;
}

//! One cases.csv row of the campaign: the case and its outcome.
struct CaseOutcomeRow {
  long k = 0;
  std::string outcome;
};

//! The rows of CASES.csv (the file checked as every input is: a regular file of bounded size),
//! each with the header's column count, a case of the campaign and a known outcome; io::InputError
//! naming the file and line otherwise.
std::vector<CaseOutcomeRow> readCases(const std::string& path, const io::CampaignSpec& spec) {
  std::istringstream in(io::readInputFile(path, io::kMaxJournalBytes));
  std::string line;
  if (!std::getline(in, line)) throw io::InputError(path + ":1: empty file (no cases.csv header)");
  const std::vector<std::string> header = splitCsv(line);
  const auto outcomeAt = std::find(header.begin(), header.end(), "outcome");
  if (header.empty() || header[0] != "case" || outcomeAt == header.end())
    throw io::InputError(path + ":1: not a cases.csv header (it needs the columns case and outcome)");
  const auto outcomeCol = static_cast<std::size_t>(outcomeAt - header.begin());
  std::vector<CaseOutcomeRow> rows;
  for (long lineNo = 2; std::getline(in, line); ++lineNo) {
    const std::string where = path + ":" + std::to_string(lineNo) + ": ";
    const std::vector<std::string> cells = splitCsv(line);
    // The message column is quoted and may hold commas: at least the header's count.
    if (cells.size() < header.size()) throw io::InputError(where + "a truncated row (fewer cells than the header)");
    CaseOutcomeRow r;
    std::size_t used = 0;
    try {
      r.k = std::stol(cells[0], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != cells[0].size() || r.k < 0 || r.k >= spec.cases)
      throw io::InputError(where + "case '" + cells[0] + "' is not a case of the campaign (0 to " +
                           std::to_string(spec.cases - 1) + ")");
    r.outcome = cells[outcomeCol];
    io::CaseOutcome known{};
    if (!valueOf(io::kCaseOutcomeNames, r.outcome, known))
      throw io::InputError(where + "outcome '" + r.outcome + "' is not one of cases.csv's outcomes");
    rows.push_back(r);
  }
  return rows;
}
}  // namespace

int main(int argc, char** argv) {
  try {
    const Arguments args = parseArguments(argc, argv);
    const double threshold = args.threshold;
    const io::CampaignSpec spec = io::loadCampaign(args.campaign);
    const std::vector<CaseOutcomeRow> rows = readCases(args.cases, spec);
    const char* classes[] = {"confined", "savable", "lost"};
    std::map<std::string, std::array<long, 3>> table;
    std::vector<double> ratioEscaped, ratioSaved, lossEscaped;
    io::ScenarioFiles files;
    long n = 0;
    for (const CaseOutcomeRow& row : rows) {
      const long k = row.k;
      const io::CaseDraws draws = io::drawCase(spec, k);
      const io::Scenario sc = io::buildScenario(io::YamlMap::fromNode(draws.scenario, spec.file),
                                                std::filesystem::path(spec.file).parent_path().string(), &files);
      const sim::SimConfig& cfg = sc.config;
      ephemeris::HeliocentricOrbit helio;
      (void)helio.configure(cfg.body.orbit);
      ephemeris::HeliocentricState sun;
      helio.evaluate(cfg.epoch, sun);
      srp::OpticalSrp srp;
      control::SrpAttitudeLaw law;
      if (!srp.configure(cfg.controller.srp).ok() || !law.configure(srp.coefficients(), cfg.controller.alphaMax).ok())
        throw std::runtime_error("case " + std::to_string(k) + ": the controller's optics do not configure");
      const double g0 = srp.g0(sun.d), mu = cfg.controller.mu;
      const orbit::StarkConfinement c =
          orbit::starkConfinement(cfg.r0_ACH, cfg.v0_ACH, mu, g0 * srp.coefficients().sum(), Vec3::UnitX());
      orbit::OrbitalElements el;
      (void)orbit::elementsFromCartesian(cfg.r0_ACH, cfg.v0_ACH, mu, el);
      control::EnergyRemoval w;
      const bool bound = control::energyRemovalPerOrbit(el, mu, law, srp.coefficients(), g0, 360, w) == Status::kOk;
      int cls = 2;
      double ratio = std::numeric_limits<double>::infinity();
      if (c.confined) {
        cls = 0;
      } else if (std::isfinite(c.margin) && bound && w.perOrbit < 0.0) {
        ratio = -c.margin / -w.perOrbit;
        if (c.margin < 0.0 && ratio <= threshold) cls = 1;
      }
      const std::string& outcome = row.outcome;
      ++table[outcome][static_cast<std::size_t>(cls)];
      if (!c.confined && std::isfinite(ratio)) (outcome == "escape" ? ratioEscaped : ratioSaved).push_back(ratio);
      if (outcome == "escape" && std::isfinite(c.margin)) lossEscaped.push_back(-c.margin);
      ++n;
    }
    std::printf("%ld cases of %s (%s); savable: -margin/|W| <= %.2f orbit\n\n", n, spec.name.c_str(),
                args.cases.c_str(), threshold);
    std::printf("| outcome | %s | %s | %s |\n| --- | --- | --- | --- |\n", classes[0], classes[1], classes[2]);
    for (const auto& [outcome, counts] : table) {
      std::printf("| %s | %ld | %ld | %ld |\n", outcome.c_str(), counts[0], counts[1], counts[2]);
    }
    const auto range = [](std::vector<double> v) {
      if (v.empty()) return std::string("none");
      std::sort(v.begin(), v.end());
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.3g-%.3g (median %.3g, %zu cases)", v.front(), v.back(), v[v.size() / 2],
                    v.size());
      return std::string(buf);
    };
    std::printf("\nenergy the escaped cases had to lose, -margin [m^2/s^2]: %s\n", range(lossEscaped).c_str());
    std::printf("\n-margin/|W| of the cases not confined: escaped %s; not escaped %s\n", range(ratioEscaped).c_str(),
                range(ratioSaved).c_str());
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "escape_predictor: %s\n%s\n", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "escape_predictor: internal error: %s\n", e.what());
    return 4;
  }
  return 0;
}
