#include "srpgnc/sim/zero_order_hold.hpp"

namespace srpgnc::sim {

ZeroOrderHold::ZeroOrderHold(const SimConfig& config, TruthDynamics& dynamics) : dynamics_(dynamics) {
  if (const ParamStatus st = controller_.configure(config.controller); !st.ok()) {
    throw ConfigError(std::string("controller.") + st.field + " " + st.rule);
  }
}

control::ControllerInput ZeroOrderHold::input(double t, const State6& y) const noexcept {
  control::ControllerInput in;
  in.sun = dynamics_.at(t).sun;
  in.r_SA_N = Vec3(y[0], y[1], y[2]);
  in.v_SA_N = Vec3(y[3], y[4], y[5]);
  return in;
}

Status ZeroOrderHold::update(double t, const State6& y) noexcept {
  const Status st = controller_.step(input(t, y), held_);
  ++stats_.updates;
  ++stats_.statusCounts[static_cast<std::size_t>(st)];
  const control::ControllerParams& p = controller_.params();
  // [-] alpha within this fraction of alpha_max counts as at the limit (the law returns it exactly).
  constexpr double kAtLimitFraction = 1.0 - 1e-12;
  if (p.controlEnabled && held_.alpha >= p.alphaMax * kAtLimitFraction) ++stats_.alphaAtLimit;
  dynamics_.hold(held_.alpha, held_.beta);
  return st;
}

}  // namespace srpgnc::sim
