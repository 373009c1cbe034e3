#include "srpgnc/sim/zero_order_hold.hpp"

namespace srpgnc::sim {

ZeroOrderHold::ZeroOrderHold(const SimConfig& config, TruthDynamics& dynamics) : config_(config), dynamics_(dynamics) {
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

const control::ControllerOutput& ZeroOrderHold::evaluate(double t, const State6& y, Status& status) noexcept {
  if (!cached_ || t != cachedT_ || y != cachedY_) {
    cachedStatus_ = controller_.step(input(t, y), cachedOut_);
    cached_ = true;
    cachedT_ = t;
    cachedY_ = y;
  }
  status = cachedStatus_;
  return cachedOut_;
}

Status ZeroOrderHold::update(double t, const State6& y) noexcept {
  Status st = Status::kOk;
  held_ = evaluate(t, y, st);
  if (config_.commandSchedule != nullptr && !config_.commandSchedule->empty()) {
    // Open-loop replay: the k-th scheduled command (the last one beyond the schedule's end).
    const std::size_t k = std::min(static_cast<std::size_t>(stats_.updates), config_.commandSchedule->size() - 1);
    const std::array<double, 2>& cmd = (*config_.commandSchedule)[k];
    held_.alpha = cmd[0];
    held_.beta = cmd[1];
    control::OrbitController::attitudeFrames(cmd[0], cmd[1], held_);
  }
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
