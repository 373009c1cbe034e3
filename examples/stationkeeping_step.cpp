// A flight program's view of srpgnc: configure an OrbitController for the paper's stationkeeping
// case (2 km frozen terminator orbit at Bennu), then call step() once with a navigation state and
// the Sun state, and print the attitude command. Nothing allocates or throws after configure().
#include <cmath>
#include <cstdio>

#include "bennu.hpp"

int main() {
  using namespace srpgnc;
  // 1. The reference: a frozen terminator orbit designed at the epoch (Eqs. 21-22).
  control::FrozenReferenceDesign design;
  design.a = 2000.0;  // [m]
  design.e = 0.0707;  // the paper's tabulated e_r
  design.epoch = example::paperEpoch();
  design.bodyOrbit = example::bennuOrbit();
  control::ControllerParams params;
  control::FrozenReference ref;
  if (!control::designFrozenReference(design, example::kBennuMu, example::osirisRex(), params, ref).ok()) return 1;
  // 2. The controller: Q-law gain of Table 3, the variant chosen in docs/control.md.
  params.alphaMax = degToRad(15.0);
  params.origin = control::ElementOrigin::kCentre;
  params.qlaw.angleDerivative = control::AngleDistanceDerivative::kExact;
  control::OrbitController controller;
  if (const ParamStatus st = controller.configure(params); !st.ok()) {
    std::printf("configure failed: %s %s\n", st.field, st.rule);
    return 1;
  }
  // 3. One update: the spacecraft at the reference periapsis with a 5 mm/s insertion error.
  control::ControllerInput in;
  ephemeris::HeliocentricOrbit sun;
  (void)sun.configure(design.bodyOrbit);
  sun.evaluate(design.epoch, in.sun);
  const frames::AchFrame ach = frames::AchFrame::fromHeliocentricState(in.sun);
  Vec3 r_ACH, v_ACH;
  if (orbit::cartesianFromElements(ref.elements, example::kBennuMu, r_ACH, v_ACH) != Status::kOk) return 1;
  in.r_SA_N = ach.dcm_ACH_N.transpose() * (r_ACH + Vec3(ref.xOffset, 0.0, 0.0));
  in.v_SA_N = ach.dcm_ACH_N.transpose() * (v_ACH + Vec3(0.0, 0.005, 0.0));
  control::ControllerOutput out;
  const Status st = controller.step(in, out);
  std::printf("x_offset = %.1f m, g0 = %.4e m/s^2\n", ref.xOffset, ref.g0);
  std::printf("status %s: alpha = %.2f deg, beta = %.2f deg, V = %.4e, dV/dt (control) = %.4e\n", toString(st),
              radToDeg(out.alpha), radToDeg(out.beta), out.V, out.vDotControl);
  // The law's promises: the cone constraint, and SRP never increasing V when it can help.
  const bool ok = (st == Status::kOk || st == Status::kNoControlAuthority) && out.alpha <= params.alphaMax + 1e-12 &&
                  out.vDotControl <= 0.0;
  std::printf("stationkeeping step: %s\n", ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
