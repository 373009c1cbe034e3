#include "srpgnc/frames/body_fixed_frame.hpp"

#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/frames/rotations.hpp"

namespace srpgnc::frames {

ParamStatus BodyFixedFrame::configure(const BodyRotationParams& p) noexcept {
  if (!std::isfinite(p.poleRa) || !std::isfinite(p.poleDec) || !std::isfinite(p.primeMeridianAngle) ||
      !std::isfinite(p.spinRate) || !std::isfinite(p.referenceEpoch.tdbSecondsJ2000) ||
      !p.dcm_ACH_N_reference.allFinite()) {
    return {Status::kNonFinite, "rotation", "must be finite"};
  }
  switch (p.pole) {
    case PoleModel::kIauRaDec:
      if (std::abs(p.poleDec) > 0.5 * kPi) {
        return {Status::kInvalidParameter, "pole_dec", "must be in [-90, 90] deg"};
      }
      // IAU: dcm_BF_EQ = R3(W) R1(pi/2 - dec) R3(pi/2 + ra); ecliptic -> equatorial is R1(-eps).
      dcm_POLE_N_ = rot1(0.5 * kPi - p.poleDec) * rot3(0.5 * kPi + p.poleRa) * rot1(-kObliquityJ2000);
      break;
    case PoleModel::kAlongAchZ:
      dcm_POLE_N_ = p.dcm_ACH_N_reference;
      break;
    case PoleModel::kAlongMinusAchZ:
      dcm_POLE_N_ = rot1(kPi) * p.dcm_ACH_N_reference;
      break;
  }
  params_ = p;
  pole_N_ = dcm_POLE_N_.row(2).transpose();
  return {};
}

double BodyFixedFrame::spinAngle(time::Epoch t) const noexcept {
  const double w = params_.primeMeridianAngle + params_.spinRate * time::secondsBetween(params_.referenceEpoch, t);
  return std::remainder(w, kTwoPi);
}

Mat3 BodyFixedFrame::dcm_ACAF_N(time::Epoch t) const noexcept {
  const double w = spinAngle(t);
  return dcm_ACAF_N(std::cos(w), std::sin(w));
}

Mat3 BodyFixedFrame::dcm_ACAF_N(double cosW, double sinW) const noexcept {
  // R3(W) = [c s 0; -s c 0; 0 0 1] times the pole frame, row by row (rotations.hpp's rot3).
  Mat3 m;
  m.row(0) = cosW * dcm_POLE_N_.row(0) + sinW * dcm_POLE_N_.row(1);
  m.row(1) = cosW * dcm_POLE_N_.row(1) - sinW * dcm_POLE_N_.row(0);
  m.row(2) = dcm_POLE_N_.row(2);
  return m;
}

}  // namespace srpgnc::frames
