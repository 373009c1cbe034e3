#pragma once
//! Events that end a run: the root functions CVODE watches (impact, escape radius, positive
//! energy) and the conditions the loop detects (numerical failure, non-finite state, stop).
#include <array>
#include <string>

#include "srpgnc/core/enum_table.hpp"
#include "srpgnc/sim/sim_config.hpp"

namespace srpgnc::sim {

enum class EventKind { kImpact, kEscapeRadius, kEscapeEnergy, kNumericalFailure, kNonFiniteState, kStopped };
inline constexpr std::array<EnumName<EventKind>, 6> kEventKindNames{
    {{EventKind::kImpact, "impact"},
     {EventKind::kEscapeRadius, "escape_radius"},
     {EventKind::kEscapeEnergy, "escape_energy"},
     {EventKind::kNumericalFailure, "numerical_failure"},
     {EventKind::kNonFiniteState, "non_finite_state"},
     {EventKind::kStopped, "stopped"}}};
[[nodiscard]] inline const char* toString(EventKind kind) noexcept { return nameOf(kEventKindNames, kind); }

struct Event {
  EventKind kind = EventKind::kImpact;
  double t = 0.0;      //!< [s] since the epoch
  std::string detail;  //!< the solver's message, the offending value, ...
};

//! The root functions g_k(t, y) whose sign changes are events: r - r_impact, r_escape - r and,
//! when enabled, -(v^2/2 - mu/r).
class EventFunctions {
 public:
  EventFunctions(const EventConfig& config, double mu) noexcept;
  [[nodiscard]] int count() const noexcept { return count_; }
  void evaluate(const State6& y, double* g) const noexcept;
  [[nodiscard]] EventKind kind(int root) const noexcept { return kKinds[static_cast<std::size_t>(root)]; }

 private:
  static constexpr std::array<EventKind, 3> kKinds{EventKind::kImpact, EventKind::kEscapeRadius,
                                                   EventKind::kEscapeEnergy};
  EventConfig config_;
  double mu_;
  int count_;
};

}  // namespace srpgnc::sim
