#pragma once
//! The right-hand side of the truth dynamics in N: body gravity (point mass, spherical harmonics
//! or polyhedron, evaluated in ACAF), the differential solar gravity and the optical SRP of the
//! attitude held, with a cache of the time-only terms (the Sun state and the ACH and ACAF frames).
#include <limits>
#include <optional>

#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/frames/body_fixed_frame.hpp"
#include "srpgnc/gravity/sh_gravity.hpp"
#include "srpgnc/ground/shape_light.hpp"
#include "srpgnc/ground/shape_shadow.hpp"
#include "srpgnc/sim/sim_config.hpp"
#include "srpgnc/srp/facet_srp.hpp"
#include "srpgnc/srp/optical_srp.hpp"

namespace srpgnc::sim {

//! The time-only terms at one t.
struct TimeTerms {
  double t = std::numeric_limits<double>::quiet_NaN();  //!< [s] since the epoch
  ephemeris::HeliocentricState sun{};                   //!< body relative to the Sun
  Mat3 dcm_ACH_N = Mat3::Identity();
  Mat3 dcm_ACAF_N = Mat3::Identity();
};

class TruthDynamics {
 public:
  //! Configure every model of `config.truth` and `config.body`; throws ConfigError naming the field.
  explicit TruthDynamics(const SimConfig& config);

  //! The attitude the SRP force follows from t on (zero-order hold of the command): reached at
  //! once, or with truth.maxSlewRate > 0 along the great circle from the attitude at t at that
  //! rate (the first hold sets it at once: the run starts in its first attitude).
  void hold(double t, double alpha, double beta) noexcept;

  //! [s] when the slew under way ends (<= the last hold's t when none is): the force has a kink
  //! there, where simulate() restarts the integrator.
  [[nodiscard]] double slewEnd() const noexcept { return slew_.t0 + slew_.duration; }
  //! [rad/s] the turn rate of the slew under way (0 when none was started)
  [[nodiscard]] double slewRate() const noexcept { return slew_.rate; }

  //! (alpha, beta) [rad] of the panel normal the SRP force follows at t (>= the last hold's t).
  void attitudeAt(double t, double& alpha, double& beta) const noexcept;

  //! dy/dt = (v, a) at (t, y) in N. Returns 0 (CVODE: success).
  int rhs(double t, const State6& y, State6& dy) const noexcept;

  //! [m/s^2] the truth SRP acceleration in ACH in full sunlight for the panel attitude (alpha,
  //! beta) at Sun distance d: the facets' sum (truth.facets) or the flat plate's Eq. 3.
  [[nodiscard]] Vec3 srpAccelerationACH(double alpha, double beta, double d) const noexcept;

  //! [m/s^2] in N: the acceleration of the body's light (truth.bodyLight) at (t, r_N) on the
  //! spacecraft's facets in the attitude (alpha, beta); zero without the model.
  [[nodiscard]] Vec3 bodyLightAccelerationN(double t, const Vec3& r_N, double alpha, double beta) const noexcept;

  //! [-] the visible fraction of the solar disc at (t, r_N): 1 without a shadow model.
  [[nodiscard]] double sunlitFraction(double t, const Vec3& r_N) const noexcept;
  //! Root functions of the shadow's boundaries (penumbra, umbra; srp::shadowBoundaries) of the
  //! shadowing sphere (for `shape`, the circumscribing one): the force has a kink at each, where
  //! simulate() restarts the integrator. None without a shadow.
  [[nodiscard]] int shadowRootCount() const noexcept { return config_->truth.shadow == ShadowModel::kNone ? 0 : 2; }
  void shadowRoots(double t, const Vec3& r_N, double* g) const noexcept;

  //! [m/s^2] total acceleration in N at t for r_N.
  [[nodiscard]] Vec3 acceleration(double t, const Vec3& r_N) const noexcept;

  //! Time-only terms, cached for the last t: CVODE evaluates the right-hand side several times
  //! at one t, and the Sun and the body spin depend on t only. Within the segment of
  //! beginSegment() the Sun state is the cubic Hermite interpolant of its exact ends (error
  //! ~h^4/384 |d^4 r/dt^4|, about 1e-8 m for a 300 s segment: far below the rounding of the
  //! 1.3e11 m heliocentric position); the spin angle is always exact.
  [[nodiscard]] const TimeTerms& at(double t) const noexcept;

  //! The control segment [t0, t1] about to be integrated: the Sun state is evaluated exactly at
  //! both ends, once.
  void beginSegment(double t0, double t1) noexcept;

  //! Right-hand-side evaluations inside the field's reference sphere (trial stages beyond the
  //! impact root, which the root finder then discards; the impact radius is checked >= R).
  [[nodiscard]] long insideReferenceSphereEvaluations() const noexcept { return insideSphere_; }

  [[nodiscard]] const srp::OpticalSrp& srp() const noexcept { return srp_; }
  [[nodiscard]] double mu() const noexcept { return mu_; }

 private:
  const SimConfig* config_;
  double mu_;
  ephemeris::HeliocentricOrbit helio_;
  frames::BodyFixedFrame spin_;
  srp::OpticalSrp srp_;
  srp::FacetSrp facets_;
  std::optional<ground::ShapeShadow> shape_;      //!< truth.shadow = shape
  srp::BodyLight bodyLight_;                      //!< truth.bodyLight = point
  std::optional<ground::ShapeLight> shapeLight_;  //!< truth.bodyLight = shape
  srp::FacetSrp lightResponse_;                   //!< the facets (or the plate) the body's light acts on
  double shadowSphere_ = 0.0;  //!< [m] the sphere of the shadow's cones (the shape's circumscribing one)
  gravity::ShGravity<kMaxGravityDegree> sh_;
  double alpha_ = 0.0, beta_ = 0.0;  //!< the command held (the end of a slew)
  struct Slew {
    bool started = false;        //!< a first attitude has been held
    double t0 = 0.0;             //!< [s] start of the slew
    double duration = 0.0;       //!< [s] angle / rate (0: no slew under way)
    Vec3 from = Vec3::Zero();    //!< panel normal at t0 (ACH)
    Vec3 across = Vec3::Zero();  //!< unit vector normal to `from` towards the target, in their plane
    double rate = 0.0;           //!< [rad/s]
  } slew_;
  mutable TimeTerms cache_;
  //! The panel frame of the last attitude asked (held between commands: its trigonometry once).
  mutable struct PanelFrame {
    double alpha = std::numeric_limits<double>::quiet_NaN(), beta = 0.0;
    Mat3 dcm_P_ACH = Mat3::Identity();
  } panel_;
  [[nodiscard]] const Mat3& panelFrame(double alpha, double beta) const noexcept;
  //! The plate's unit-g0 SRP acceleration of the last attitude asked.
  mutable struct {
    double alpha = std::numeric_limits<double>::quiet_NaN(), beta = 0.0;
    Vec3 unit_ACH = Vec3::Zero();
  } plate_;
  struct Segment {
    double t0 = 0.0, t1 = -1.0;  //!< [s] empty until beginSegment()
    ephemeris::HeliocentricState s0{}, s1{};
    double cosW0 = 1.0, sinW0 = 0.0;  //!< the body's spin angle at t0 (not for point-mass gravity)
  } segment_;
  [[nodiscard]] ephemeris::HeliocentricState sunAt(double t) const noexcept;
  //! [m/s^2] body gravity and solar tide in N (no attitude dependence) at the time terms c.
  [[nodiscard]] Vec3 attitudeFreeAcceleration(const TimeTerms& c, const Vec3& r_N) const noexcept;
  //! The last attitude-free acceleration, reused at the same (t, r).
  mutable struct {
    double t = std::numeric_limits<double>::quiet_NaN();
    Vec3 r_N = Vec3::Zero();
    Vec3 a_N = Vec3::Zero();
  } lastFree_;
  mutable long insideSphere_ = 0;
};

}  // namespace srpgnc::sim
