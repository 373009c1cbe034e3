#pragma once
// The paper's stationkeeping setup (docs/design.md §7) as controller parameters and input, shared by
// the controller tests and benchmarks.
#include <cmath>

#include "bennu_fixture.hpp"
#include "srpgnc/control/frozen_terminator_orbit.hpp"
#include "srpgnc/control/orbit_controller.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/frames/ach_frame.hpp"

namespace srpgnc::test {

inline control::ControllerParams stationkeepingParams() {
  control::ControllerParams p;
  p.mu = 4.0;
  p.srp = {1.0 / 74.0, 0.5, 2.0 / 3.0, 0.8, 0.8, kLambertianCoefficient};
  p.alphaMax = 15.0 * kDegToRad;
  p.reference = control::FrozenTerminatorOrbit::terminatorElements(2000.0, 0.0707);
  p.xOffset = 167.77;
  p.origin = control::ElementOrigin::kShifted;  // the tests compare with elements about this origin
  p.qlaw.angleDerivative = control::AngleDistanceDerivative::kPaper;
  p.starkRescue = false;  // the paper's law
  return p;
}

//! Reference periapsis plus 5 mm/s along +y_ACH at 2025-01-01 TDB, in N axes.
inline control::ControllerInput stationkeepingInput(double dvY = 0.005) {
  control::ControllerInput in;
  bennuHeliocentricOrbit().evaluate(time::Epoch::fromJulianDate(2460676.5), in.sun);
  const frames::AchFrame ach = frames::AchFrame::fromHeliocentricState(in.sun);
  const double a = 2000.0, e = 0.0707;
  const double vp = std::sqrt(4.0 * (1.0 + e) / (a * (1.0 - e)));
  in.r_SA_N = ach.dcm_ACH_N.transpose() * Vec3(167.77, 0.0, -a * (1.0 - e));
  in.v_SA_N = ach.dcm_ACH_N.transpose() * Vec3(0.0, vp + dvY, 0.0);
  return in;
}

}  // namespace srpgnc::test
