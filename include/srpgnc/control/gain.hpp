#pragma once
//! The feedback-gain interface of the Lyapunov controller: from the osculating elements, the
//! reference and the Gauss matrix to V and the steering vector chi (paper Eqs. 7, 16).
#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"
#include "srpgnc/orbit/elements.hpp"

namespace srpgnc::control {

struct GainInput {
  Vec5 x = Vec5::Zero();        //!< [m, -, rad, rad, rad] osculating (a, e, i, omega, raan) in ACH axes
  Vec5 xRef = Vec5::Zero();     //!< [m, -, rad, rad, rad] reference elements
  Mat53 B_ACH = Mat53::Zero();  //!< [s, s/m, s/m, s/m, s/m rows] Gauss matrix B^ACH (Eq. 5)
  double g0 = 0.0;              //!< [m/s^2] characteristic SRP acceleration sigma P(d)
  double mu = 0.0;              //!< [m^3/s^2] gravitational parameter of the body
  //! Cosines and sines of the angles of x when the caller has them (elementsFromCartesian's),
  //! nullptr: from std::cos and std::sin.
  const orbit::ElementTrig* trig = nullptr;
};

struct GainOutput {
  Vec5 error = Vec5::Zero();    //!< [m, -, rad, rad, rad] element distances d(x_i, x_ri) (angles wrapped)
  Vec5 gradV = Vec5::Zero();    //!< [V per SI element unit] row x^T K^ (Eq. 14): dV/dt = gradV . xdot
  Vec3 chi_ACH = Vec3::Zero();  //!< [V s^2/m] chi = -(gradV^T B^ACH)^T (Eqs. 7, 16)
  double V = 0.0;               //!< [gain-dependent] Lyapunov function value
};

//! A feedback gain: evaluate() is pure, noexcept and allocation-free.
class Gain {
 public:
  virtual ~Gain() = default;
  [[nodiscard]] virtual Status evaluate(const GainInput& in, GainOutput& out) const noexcept = 0;

 protected:
  Gain() = default;
  Gain(const Gain&) = default;
  Gain& operator=(const Gain&) = default;
};

}  // namespace srpgnc::control
