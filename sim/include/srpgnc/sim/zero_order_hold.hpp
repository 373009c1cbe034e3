#pragma once
//! The control update of the loop: at each tick the controller's step() on the state it is
//! given (the true state, or the true state with the navigation errors of `errors:` when a
//! campaign sets them) and the Sun state of the epoch, and the command it returns held until the
//! next tick (or, for an open-loop replay, the scheduled command).
#include <array>
#include <optional>
#include <random>

#include "srpgnc/control/orbit_controller.hpp"
#include "srpgnc/sim/navigation.hpp"
#include "srpgnc/sim/truth_dynamics.hpp"

namespace srpgnc::sim {

struct ControlStats {
  long updates = 0;
  long alphaAtLimit = 0;                          //!< updates with alpha = alpha_max (control on)
  long escapeGuardUpdates = 0;                    //!< updates commanded by the escape guard
  long deadbandUpdates = 0;                       //!< updates flown Sun-facing by the deadband
  long starkRescueUpdates = 0;                    //!< updates commanded by the Stark rescue
  double slewAngle = 0.0;                         //!< [rad] sum of the angles between successive commanded normals
  std::array<long, kStatusCount> statusCounts{};  //!< updates per controller Status (cause kept)
  [[nodiscard]] long count(Status s) const noexcept { return statusCounts[static_cast<std::size_t>(s)]; }
  //! [-] n of the updates as a fraction of them (0 before any update).
  [[nodiscard]] double fraction(long n) const noexcept {
    return updates > 0 ? static_cast<double>(n) / static_cast<double>(updates) : 0.0;
  }
};

class ZeroOrderHold {
 public:
  //! Configures the controller from config.controller (and the navigation of
  //! config.navigation); throws ConfigError naming the field.
  ZeroOrderHold(const SimConfig& config, TruthDynamics& dynamics);

  //! The controller's output at the state y at t. The last evaluation is kept, so that the
  //! sample and the update of one tick step the controller once.
  const control::ControllerOutput& evaluate(double t, const State6& y, Status& status) noexcept;

  //! Evaluate at (t, y) and hold the command in the dynamics. Returns the controller's status.
  //! With navigation the controller sees the filter's estimate of the last navigate().
  Status update(double t, const State6& y) noexcept;

  //! The navigation filter's step at the tick t on the measurements of the truth state y, with
  //! the command held since the last tick (nothing without config.navigation).
  void navigate(double t, const State6& y);
  //! The navigation in the loop, nullptr without it.
  [[nodiscard]] const Navigation* navigation() const noexcept { return nav_ ? &*nav_ : nullptr; }

  //! The controller's input for the state y at t.
  [[nodiscard]] control::ControllerInput input(double t, const State6& y) const noexcept;

  [[nodiscard]] const control::ControllerOutput& held() const noexcept { return held_; }
  //! [rad] the attitude executed (the held command with the pointing error), what SRP follows.
  [[nodiscard]] double executedAlpha() const noexcept { return executedAlpha_; }
  [[nodiscard]] double executedBeta() const noexcept { return executedBeta_; }
  [[nodiscard]] const control::OrbitController& controller() const noexcept { return controller_; }
  [[nodiscard]] const ControlStats& stats() const noexcept { return stats_; }

 private:
  const SimConfig& config_;
  TruthDynamics& dynamics_;
  control::OrbitController controller_;
  control::DeadbandMonitor deadband_;
  control::ControllerOutput held_{};
  ControlStats stats_{};
  std::mt19937_64 rng_;
  std::optional<Navigation> nav_;
  double executedAlpha_ = 0.0, executedBeta_ = 0.0;
  bool anyHeld_ = false;
  Vec3 lastNormal_ = Vec3::Zero();  //!< the previous update's commanded normal (attitude activity)
  [[nodiscard]] double gauss(double sigma) noexcept;
  // The last evaluation.
  bool cached_ = false;
  double cachedT_ = 0.0;
  State6 cachedY_{};
  control::ControllerOutput cachedOut_{};
  Status cachedStatus_ = Status::kOk;
};

}  // namespace srpgnc::sim
