#pragma once
//! State-dependent Q-law gain (paper Eqs. 10-20 with the corrections of docs/design.md §4).
#include <array>

#include "srpgnc/control/attitude_law.hpp"
#include "srpgnc/control/gain.hpp"
#include "srpgnc/core/enum_table.hpp"

namespace srpgnc::control {

//! Derivative of the angle distance arccos(cos(x - x_r)) used in Eq. 15 (docs/design.md §4, §7).
//! No default: kUnset makes configure() fail with the field named (docs/control.md says why the
//! choice matters and which one the measurements support).
enum class AngleDistanceDerivative {
  kUnset,  //!< not chosen: configure() fails
  kExact,  //!< sign(sin(x - x_r)) (0 at the kinks 0 and pi)
  kPaper,  //!< 1, as Eq. 15 reads literally
};

//! Names used in YAML and JSON.
inline constexpr std::array<EnumName<AngleDistanceDerivative>, 2> kAngleDistanceDerivativeNames{
    {{AngleDistanceDerivative::kPaper, "paper"}, {AngleDistanceDerivative::kExact, "exact"}}};

//! The best-case rates xdot~_i that scale the element distances (docs/control.md).
enum class BestCaseRates {
  kPetropoulos,  //!< Eq. 19: any thrust direction of magnitude g0 (the paper)
  kSrpAware,     //!< max over f of the best rate the SRP cone gives towards the target (the paper's future work)
};
inline constexpr std::array<EnumName<BestCaseRates>, 2> kBestCaseRatesNames{
    {{BestCaseRates::kPetropoulos, "petropoulos"}, {BestCaseRates::kSrpAware, "srp_aware"}}};

struct QlawParams {
  double wp = 0.0;                                      //!< [-] penalty weight W_p (Table 3: 0)
  std::array<double, 5> w = {1.0, 1.0, 1.0, 1.0, 1.0};  //!< [-] W_1..W_5 (Table 3), >= 0
  double m = 3.0;                                       //!< [-] S_a scale (Table 3)
  double n = 4.0;                                       //!< [-] S_a exponent (Table 3), even, at most kMaxExponentN
  double r = 2.0;                                       //!< [-] S_a root (Table 3)
  double b = 0.01;                                      //!< [-] omega blending (Table 3)
  double rpMin = 283.0;                                 //!< [m] minimum periapsis radius r_p,min (Table 3)
  double k = 100.0;                                     //!< [-] penalty steepness (Petropoulos 2005; unused at W_p = 0)
  AngleDistanceDerivative angleDerivative = AngleDistanceDerivative::kUnset;  //!< must be chosen
  BestCaseRates bestRates = BestCaseRates::kPetropoulos;                      //!< the paper's Eq. 19 unless chosen
};

//! Samples of the true anomaly in the SRP-aware maximum (then refined around the best one).
inline constexpr int kSrpRateAnomalies = 24;
//! [-] floor of an SRP-aware rate, as a fraction of Eq. 19's: where SRP cannot move an element
//! towards its target anywhere on the orbit, its distance is scaled as if it moved that slowly.
inline constexpr double kSrpRateFloor = 0.05;

//! Best-case element rates (Eq. 19, Petropoulos 2005) and their partials (Eq. 20).
struct QlawRates {
  Vec5 xdotMax = Vec5::Zero();     //!< [m/s, 1/s, rad/s, rad/s, rad/s] xdot~_i
  Vec5 dXdotMaxDx = Vec5::Zero();  //!< [per element unit] d xdot~_i / d x_i (only a and e non-zero, Eq. 20)
};

//! [-] largest S_a exponent n accepted (Table 3 uses 4).
inline constexpr double kMaxExponentN = 64.0;

class QlawGain final : public Gain {
 public:
  [[nodiscard]] ParamStatus configure(const QlawParams& params) noexcept;
  //! The SRP cone the SRP-aware rates maximise over (OrbitController::configure calls it).
  [[nodiscard]] ParamStatus configureSrp(const srp::OpticalCoefficients& coefficients, double alphaMax) noexcept {
    return law_.configure(coefficients, alphaMax);
  }

  //! The SRP-aware best-case rate of element j towards its target (direction -sign(d_j)), per
  //! unit g0: max over f of chi_j(f) . ghat(alpha*, beta*) with chi_j = -sign(d_j) B_j(x, f)^T,
  //! the attitude law's maximum; 0 or less where no attitude moves it that way. `best` (when
  //! given) gets the maximiser (f, alpha, beta).
  [[nodiscard]] double srpRatePerG0(int j, const Vec5& x, double direction, double mu,
                                    Vec3* best = nullptr) const noexcept;
  //! xdot~ and the a, e partials of the SRP-aware rates (floor: kSrpRateFloor of Eq. 19); the
  //! partials by Danskin's theorem: central differences of the rate at the maximiser held fixed.
  [[nodiscard]] Status srpRates(const Vec5& x, const Vec5& d, double g0, double mu, QlawRates& out) const noexcept;
  [[nodiscard]] Status evaluate(const GainInput& in, GainOutput& out) const noexcept override;

  //! Eq. 19 and Eq. 20 for elements x with maximum acceleration g0. kSingularElements for
  //! e <= 0, e >= 1, a <= 0 or sin i = 0.
  [[nodiscard]] static Status rates(const Vec5& x, double g0, double mu, double b, QlawRates& out,
                                    const orbit::ElementTrig* trig = nullptr) noexcept;

  //! cos f* of the in-plane omega rate maximum (Petropoulos 2005), for e in (0, 1).
  [[nodiscard]] static double cosTrueAnomalyOmegaMax(double e) noexcept;

  [[nodiscard]] const QlawParams& params() const noexcept { return params_; }

 private:
  QlawParams params_{};
  SrpAttitudeLaw law_{};
};

}  // namespace srpgnc::control
