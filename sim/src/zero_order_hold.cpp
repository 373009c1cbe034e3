#include "srpgnc/sim/zero_order_hold.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace srpgnc::sim {

ZeroOrderHold::ZeroOrderHold(const SimConfig& config, TruthDynamics& dynamics)
    : config_(config), dynamics_(dynamics), rng_(config.errors.seed) {
  if (const ParamStatus st = controller_.configure(config.controller); !st.ok()) {
    throw ConfigError(std::string("controller.") + st.field, st.rule);
  }
  const control::ControllerParams& p = config.controller;
  const double period = orbit::orbitalPeriod(p.reference.a, p.mu);
  const auto perOrbit = static_cast<std::size_t>(std::max(1.0, std::round(period / config.controlPeriod)));
  if (const ParamStatus st = deadband_.configure(p.deadband, perOrbit); !st.ok()) {
    throw ConfigError(std::string("controller.") + st.field, st.rule);
  }
  if (config.navigation.enabled) nav_.emplace(config, dynamics);
}

void ZeroOrderHold::navigate(double t, const State6& y) {
  if (nav_) nav_->step(t, y, held_.alpha, held_.beta);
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

double ZeroOrderHold::gauss(double sigma) noexcept { return sigma > 0.0 ? sigma * standardNormal(rng_) : 0.0; }

Status ZeroOrderHold::update(double t, const State6& y) noexcept {
  Status st = Status::kOk;
  const ErrorModel& err = config_.errors;
  if (nav_) {
    held_ = evaluate(t, nav_->estimateState(), st);
  } else if (err.navPositionSigma > 0.0 || err.navVelocitySigma > 0.0 || !err.navPositionBias_ACH.isZero() ||
             !err.navVelocityBias_ACH.isZero()) {
    // The controller sees the state with the navigation error (in ACH, rotated to N).
    const Mat3 dcm_N_ACH = dynamics_.at(t).dcm_ACH_N.transpose();
    const Vec3 dr = err.navPositionBias_ACH +
                    Vec3(gauss(err.navPositionSigma), gauss(err.navPositionSigma), gauss(err.navPositionSigma));
    const Vec3 dv = err.navVelocityBias_ACH +
                    Vec3(gauss(err.navVelocitySigma), gauss(err.navVelocitySigma), gauss(err.navVelocitySigma));
    const Vec3 r = Vec3(y[0], y[1], y[2]) + dcm_N_ACH * dr, v = Vec3(y[3], y[4], y[5]) + dcm_N_ACH * dv;
    held_ = evaluate(t, State6{r.x(), r.y(), r.z(), v.x(), v.y(), v.z()}, st);
  } else {
    held_ = evaluate(t, y, st);
  }
  const control::ControllerParams& p = controller_.params();
  if (deadband_.enabled()) {
    // The one-orbit mean errors about the reference origin of what the controller sees: inside
    // the band, the Lyapunov command gives way to the Sun-facing attitude.
    orbit::OrbitalElements el;
    const bool known = orbit::elementsFromCartesian(held_.r_SA_ACH - control::referenceOrigin_ACH(p), held_.v_SA_ACH,
                                                    p.mu, el) == Status::kOk;
    const bool inside = known && deadband_.update(el.a - p.reference.a, el.e - p.reference.e);
    if (inside && held_.mode == control::ControlMode::kLyapunov) {
      control::OrbitController::attitudeFrames(0.0, 0.0, held_);
      held_.alpha = held_.beta = 0.0;
      held_.a_srp_ACH = controller_.srp().accelerationACH(0.0, 0.0, dynamics_.at(t).sun.d);
      held_.mode = control::ControlMode::kDeadband;
    }
  }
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
  // [-] alpha within this fraction of alpha_max counts as at the limit (the law returns it exactly).
  constexpr double kAtLimitFraction = 1.0 - 1e-12;
  if (p.controlEnabled && held_.alpha >= p.alphaMax * kAtLimitFraction) ++stats_.alphaAtLimit;
  if (held_.mode == control::ControlMode::kEscapeGuard) ++stats_.escapeGuardUpdates;
  if (held_.mode == control::ControlMode::kDeadband) ++stats_.deadbandUpdates;
  if (held_.mode == control::ControlMode::kStarkRescue) ++stats_.starkRescueUpdates;
  if (anyHeld_) stats_.slewAngle += std::atan2(lastNormal_.cross(held_.n_ACH).norm(), lastNormal_.dot(held_.n_ACH));
  anyHeld_ = true;
  lastNormal_ = held_.n_ACH;
  executedAlpha_ = held_.alpha;
  executedBeta_ = held_.beta;
  if (err.pointingSigma > 0.0 || !err.pointingBias_ACH.isZero()) {
    // The executed normal: the commanded one turned by a small rotation (bias + noise), the part
    // of the rotation along the normal having no effect on it.
    const Vec3 n = held_.n_ACH;
    const Vec3 rot =
        err.pointingBias_ACH + Vec3(gauss(err.pointingSigma), gauss(err.pointingSigma), gauss(err.pointingSigma));
    const double angle = rot.norm();
    Vec3 m = n;
    if (angle > 0.0) m = Eigen::AngleAxisd(angle, rot / angle) * n;
    // Back to (alpha, beta) of Eq. 3: alpha = angle from -x_ACH, clamped edge-on (the model has no back-side force).
    executedAlpha_ = std::acos(std::clamp(-m.x(), -1.0, 1.0));
    if (executedAlpha_ > 0.5 * kPi) executedAlpha_ = 0.5 * kPi;
    executedBeta_ = std::atan2(m.y(), m.z());
  }
  dynamics_.hold(t, executedAlpha_, executedBeta_);
  return st;
}

}  // namespace srpgnc::sim
