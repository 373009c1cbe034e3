#include "srpgnc/sim/events.hpp"

#include <cmath>

namespace srpgnc::sim {

EventFunctions::EventFunctions(const EventConfig& config, double mu) noexcept
    : config_(config), mu_(mu), count_(config.escapeOnPositiveEnergy ? 3 : 2) {}

void EventFunctions::evaluate(const State6& y, double* g) const noexcept {
  const double r = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  g[0] = r - config_.impactRadius;
  g[1] = config_.escapeRadius - r;
  if (count_ > 2) g[2] = -(0.5 * (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]) - mu_ / r);
}

}  // namespace srpgnc::sim
