#include "srpgnc/sim/sample.hpp"

#include <cmath>

namespace srpgnc::sim {

Sample makeSample(double t, const State6& y, ZeroOrderHold& hold, const TruthDynamics& dynamics) noexcept {
  Sample s;
  const control::ControllerOutput& now = hold.evaluate(t, y, s.controllerStatus);
  const control::ControllerOutput& held = hold.held();
  const control::ControllerParams& p = hold.controller().params();
  s.t = t;
  s.r_SA_ACH = now.r_SA_ACH;
  s.v_SA_ACH = now.v_SA_ACH;
  s.dcm_ACH_N = dynamics.at(t).dcm_ACH_N;
  s.elements = now.elements;
  s.elementsStatus = now.elementsStatus;
  s.elementsRefStatus =
      orbit::elementsFromCartesian(s.r_SA_ACH - control::referenceOrigin_ACH(p), s.v_SA_ACH, p.mu, s.elementsRef);
  s.alpha = held.alpha;
  s.beta = held.beta;
  s.mode = held.mode;
  if (const Navigation* nav = hold.navigation()) s.nav = nav->error();
  dynamics.attitudeAt(t, s.alphaActual, s.betaActual);
  s.chi_ACH = held.chi_ACH;
  s.V = now.V;
  // Control part of dV/dt at this state under the command in force (truth SRP of the held attitude).
  const double d = dynamics.at(t).sun.d;
  s.sunlit = dynamics.sunlitFraction(t, Vec3(y[0], y[1], y[2]));
  const bool steersV =
      held.mode != control::ControlMode::kEscapeGuard && held.mode != control::ControlMode::kStarkRescue;
  s.vDotControl = !steersV ? 0.0  // V is not steered there (their chi is not a gradient of V)
                           : -s.sunlit * now.chi_ACH.dot(dynamics.srpAccelerationACH(held.alpha, held.beta, d));
  s.dSun = d;
  s.g0 = now.g0;
  s.energy = orbit::twoBodyEnergy(s.r_SA_ACH, s.v_SA_ACH, dynamics.mu());
  s.starkMargin = std::isfinite(now.stark.margin) ? now.stark.margin : kNoStarkBarrier;
  s.starkConfined = now.stark.confined;
  return s;
}

bool allFinite(const Sample& s) noexcept {
  const orbit::OrbitalElements* els[] = {&s.elements, &s.elementsRef};
  for (const orbit::OrbitalElements* e : els) {
    const double v[] = {e->a, e->e, e->i, e->omega, e->raan, e->f};
    for (double x : v) {
      if (!std::isfinite(x)) return false;
    }
  }
  const double scalars[] = {s.t, s.alpha, s.beta, s.V, s.vDotControl, s.dSun, s.g0, s.sunlit, s.energy, s.starkMargin};
  for (double x : scalars) {
    if (!std::isfinite(x)) return false;
  }
  return s.r_SA_ACH.allFinite() && s.v_SA_ACH.allFinite() && s.chi_ACH.allFinite() &&
         s.controllerStatus != Status::kNonFinite &&
         (!s.nav.active || (s.nav.dr_ACH.allFinite() && s.nav.dv_ACH.allFinite() && s.nav.sigmaR_ACH.allFinite()));
}

}  // namespace srpgnc::sim
