#pragma once
//! Constant diagonal gain V = 1/2 dx^T K dx (paper's K = I5 case). The semi-major-axis unit is
//! explicit because it changes the law (docs/design.md §4: the paper works in km).
#include <array>

#include "srpgnc/control/gain.hpp"

namespace srpgnc::control {

struct ConstantGainParams {
  std::array<double, 5> k = {1.0, 1.0, 1.0, 1.0, 1.0};  //!< [-] diagonal of K for (a, e, i, omega, raan), >= 0
  double aUnit = 1000.0;  //!< [m] unit in which da enters dx (1000: km as the paper; 1: m), > 0
};

class ConstantGain final : public Gain {
 public:
  [[nodiscard]] ParamStatus configure(const ConstantGainParams& params) noexcept;
  //! dx = (da/aUnit, de, di, wrap(domega), wrap(draan)); V = 1/2 dx^T K dx.
  [[nodiscard]] Status evaluate(const GainInput& in, GainOutput& out) const noexcept override;

 private:
  ConstantGainParams params_{};
};

}  // namespace srpgnc::control
