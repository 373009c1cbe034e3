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
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: escape_predictor CAMPAIGN.yaml CASES.csv [--threshold X]\n");
    return 2;
  }
  double threshold = 0.5;
  for (int k = 3; k + 1 < argc; ++k) {
    if (std::string(argv[k]) == "--threshold") threshold = std::stod(argv[k + 1]);
  }
  try {
    const io::CampaignSpec spec = io::loadCampaign(argv[1]);
    std::ifstream cases(argv[2]);
    std::string line;
    std::getline(cases, line);
    const std::vector<std::string> header = splitCsv(line);
    std::size_t outcomeCol = header.size();
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == "outcome") outcomeCol = c;
    }
    if (outcomeCol == header.size()) throw std::runtime_error(std::string(argv[2]) + ": no outcome column");
    const char* classes[] = {"confined", "savable", "lost"};
    std::map<std::string, std::array<long, 3>> table;
    std::vector<double> ratioEscaped, ratioSaved, lossEscaped;
    io::ScenarioFiles files;
    long n = 0;
    while (std::getline(cases, line)) {
      const std::vector<std::string> cells = splitCsv(line);
      if (cells.size() <= outcomeCol) continue;
      const long k = std::stol(cells[0]);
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
      const std::string& outcome = cells[outcomeCol];
      ++table[outcome][static_cast<std::size_t>(cls)];
      if (!c.confined && std::isfinite(ratio)) (outcome == "escape" ? ratioEscaped : ratioSaved).push_back(ratio);
      if (outcome == "escape" && std::isfinite(c.margin)) lossEscaped.push_back(-c.margin);
      ++n;
    }
    std::printf("%ld cases of %s (%s); savable: -margin/|W| <= %.2f orbit\n\n", n, spec.name.c_str(), argv[2],
                threshold);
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "escape_predictor: %s\n", e.what());
    return 2;
  }
  return 0;
}
