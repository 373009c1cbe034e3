#pragma once
//! Deadband (docs/control.md): fly the Sun-facing attitude, the frozen orbit's natural one, while
//! the one-orbit mean errors of a and e about the reference origin are inside a band. A ring of
//! the last orbit's errors at the control updates, fixed capacity: no allocation, no exceptions.
#include <array>
#include <cmath>
#include <cstddef>

#include "srpgnc/core/status.hpp"

namespace srpgnc::control {

struct DeadbandParams {
  double bandA = 0.0;  //!< [m] |mean(a - a_r)| below it (with e) is inside; 0: no deadband
  double bandE = 0.0;  //!< [-] |mean(e - e_r)| below it (with a) is inside
};

class DeadbandMonitor {
 public:
  static constexpr std::size_t kCapacity = 4096;  //!< updates per orbit at most (3 d at 64 s)

  //! bands > 0 (or both 0: off); updatesPerOrbit in [1, kCapacity].
  [[nodiscard]] ParamStatus configure(const DeadbandParams& p, std::size_t updatesPerOrbit) noexcept {
    if (!(std::isfinite(p.bandA) && std::isfinite(p.bandE)) || p.bandA < 0.0 || p.bandE < 0.0 ||
        ((p.bandA > 0.0) != (p.bandE > 0.0))) {
      return {Status::kInvalidParameter, "deadband", "bands must both be > 0 (or both 0: off)"};
    }
    if (updatesPerOrbit < 1 || updatesPerOrbit > kCapacity) {
      return {Status::kInvalidParameter, "deadband", "needs 1 to 4096 control updates per orbit"};
    }
    params_ = p;
    window_ = updatesPerOrbit;
    next_ = filled_ = 0;
    sumA_ = sumE_ = 0.0;
    return {};
  }

  [[nodiscard]] bool enabled() const noexcept { return params_.bandA > 0.0; }

  //! Add the errors (da [m], de) of an update; true when the last orbit's means are both inside.
  [[nodiscard]] bool update(double da, double de) noexcept {
    if (!enabled() || !std::isfinite(da) || !std::isfinite(de)) return false;
    if (filled_ == window_) {
      sumA_ -= ringA_[next_];
      sumE_ -= ringE_[next_];
    } else {
      ++filled_;
    }
    ringA_[next_] = da;
    ringE_[next_] = de;
    sumA_ += da;
    sumE_ += de;
    next_ = (next_ + 1) % window_;
    if (filled_ < window_) return false;
    const double n = static_cast<double>(window_);
    return std::abs(sumA_ / n) < params_.bandA && std::abs(sumE_ / n) < params_.bandE;
  }

 private:
  DeadbandParams params_{};
  std::size_t window_ = 1, next_ = 0, filled_ = 0;
  double sumA_ = 0.0, sumE_ = 0.0;
  std::array<double, kCapacity> ringA_{}, ringE_{};
};

}  // namespace srpgnc::control
