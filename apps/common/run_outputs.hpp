#pragma once
//! Files a run writes: trajectory.csv (docs in scenarios/README.md) and summary.json.
#include <string>

#include "scenario.hpp"
#include "simulation.hpp"

namespace srpgnc::app {

//! Column names of trajectory.csv, in order.
[[nodiscard]] const std::vector<std::string>& trajectoryColumns();

void writeTrajectoryCsv(const std::string& path, const SimulationResult& result);

//! The convergence criteria of DESIGN.md §7 applied to a result (orbit period of the reference).
[[nodiscard]] Convergence convergenceOf(const Scenario& scenario, const SimulationResult& result);

void writeSummaryJson(const std::string& path, const Scenario& scenario, const SimulationResult& result);

}  // namespace srpgnc::app
