#pragma once
//! The control update of the loop: at each tick the controller's step() on the true state (plus
//! the Sun state of the epoch), and the command it returns held until the next tick.
#include <array>

#include "srpgnc/control/orbit_controller.hpp"
#include "srpgnc/sim/truth_dynamics.hpp"

namespace srpgnc::sim {

inline constexpr std::size_t kStatusCount = static_cast<std::size_t>(Status::kNotConfigured) + 1;

struct ControlStats {
  long updates = 0;
  long alphaAtLimit = 0;                     //!< updates with alpha = alpha_max (control on)
  std::array<long, kStatusCount> statusCounts{};  //!< updates per controller Status (cause kept)
  [[nodiscard]] long count(Status s) const noexcept { return statusCounts[static_cast<std::size_t>(s)]; }
};

class ZeroOrderHold {
 public:
  //! Configures the controller from config.controller; throws ConfigError naming the field.
  ZeroOrderHold(const SimConfig& config, TruthDynamics& dynamics);

  //! Step the controller at (t, y) and hold its command in the dynamics. Returns the status.
  Status update(double t, const State6& y) noexcept;

  //! The controller's input for the state y at t (also used by the samples).
  [[nodiscard]] control::ControllerInput input(double t, const State6& y) const noexcept;

  [[nodiscard]] const control::ControllerOutput& held() const noexcept { return held_; }
  [[nodiscard]] const control::OrbitController& controller() const noexcept { return controller_; }
  [[nodiscard]] const ControlStats& stats() const noexcept { return stats_; }

 private:
  TruthDynamics& dynamics_;
  control::OrbitController controller_;
  control::ControllerOutput held_{};
  ControlStats stats_{};
};

}  // namespace srpgnc::sim
