#include "srpgnc/control/constant_gain.hpp"

#include <cmath>

#include "srpgnc/core/math.hpp"
#include "srpgnc/orbit/gauss_equations.hpp"

namespace srpgnc::control {

ParamStatus ConstantGain::configure(const ConstantGainParams& p) noexcept {
  for (double k : p.k) {
    if (!std::isfinite(k)) return {Status::kNonFinite, "k", "must be finite"};
    if (k < 0.0) return {Status::kInvalidParameter, "k", "must be >= 0"};
  }
  if (!std::isfinite(p.aUnit) || !(p.aUnit > 0.0)) return {Status::kInvalidParameter, "a_unit", "must be > 0"};
  params_ = p;
  return {};
}

Status ConstantGain::evaluate(const GainInput& in, GainOutput& out) const noexcept {
  using namespace orbit;
  out = GainOutput{};
  if (!in.x.allFinite() || !in.xRef.allFinite() || !in.B_ACH.allFinite()) return Status::kNonFinite;
  const Vec5 d = wrappedElementErrors(in.x, in.xRef);
  out.error = d;
  Vec5 dx = d;
  dx(kA) /= params_.aUnit;
  Vec5 kdx;
  for (int j = 0; j < 5; ++j) kdx(j) = params_.k[static_cast<std::size_t>(j)] * dx(j);
  out.V = 0.5 * dx.dot(kdx);
  out.gradV = kdx;
  out.gradV(kA) /= params_.aUnit;  // dV/da [1/m] = K_aa dx_a / aUnit
  out.chi_ACH = -(out.gradV.transpose() * in.B_ACH).transpose();
  return Status::kOk;
}

}  // namespace srpgnc::control
