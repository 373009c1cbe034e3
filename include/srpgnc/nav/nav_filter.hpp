#pragma once
//! The onboard navigation filter (docs/navigation.md): a continuous-discrete extended Kalman
//! filter of the spacecraft's position and velocity about the body centre (N axes), a scale
//! factor of the knowledge SRP force and, optionally, a first-order Gauss-Markov unmodelled
//! acceleration. Between measurement times the state, its state-transition matrix (variational
//! equations, the gravity gradient of the knowledge field) and the process-noise integral are
//! carried by fixed-step RK4 with the knowledge model: point mass or spherical harmonics to a
//! chosen degree, the solar tide, the optical SRP of the attitude held. Each measurement is an
//! update (iterated: relinearised at its own result) in Joseph form behind an innovation gate.
//!
//! configure() then step(): fixed-size storage, no allocation, no exceptions.
#include <array>
#include <cstdint>
#include <span>

#include "srpgnc/core/capacity.hpp"
#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"
#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/frames/body_fixed_frame.hpp"
#include "srpgnc/gravity/polyhedron_gravity.hpp"
#include "srpgnc/gravity/sh_gravity.hpp"
#include "srpgnc/srp/optical_srp.hpp"
#include "srpgnc/time/epoch.hpp"

namespace srpgnc::nav {

inline constexpr int kNavStates = 10;
using NavVector = Eigen::Matrix<double, kNavStates, 1>;
using NavMatrix = Eigen::Matrix<double, kNavStates, kNavStates>;
//! Where each part of the state starts: r_N [m], v_N [m/s], the SRP scale [-], w_N [m/s^2].
inline constexpr int kPositionIndex = 0, kVelocityIndex = 3, kSrpScaleIndex = 6, kAccelerationIndex = 7;

//! The knowledge dynamics the filter propagates with.
struct NavModelParams {
  time::Epoch epoch{};                      //!< the t = 0 of step()'s times
  ephemeris::HeliocentricElements orbit{};  //!< the body's heliocentric orbit
  frames::BodyRotationParams rotation{};    //!< pole and spin (the field's and the landmarks' frame)
  double mu = 0.0;                          //!< [m^3/s^2] >= 0 (0: no body gravity)
  //! 0: the point mass mu; 1..kMaxGravityDegree: `field` to that degree (field.mu must be mu).
  int gravityDegree = 0;
  gravity::ShCoefficients<kMaxGravityDegree> field{};
  bool solarTide = true;
  //! The knowledge optics of the flat panel; the force of the attitude held is scaled by the SRP
  //! scale state (sigma = 0: no SRP, and the scale is not observable).
  srp::OpticalSrpParams srp{};
  double maxStep = 60.0;  //!< [s] > 0: the RK4 step between measurement times is at most this
};

//! Process noise, each a power spectral density of white noise per axis.
struct NavNoiseParams {
  double accelerationPsd = 0.0;  //!< [m^2/s^3] white acceleration on the velocity, >= 0
  double srpScalePsd = 0.0;      //!< [1/s] random walk of the SRP scale, >= 0
  //! The Gauss-Markov acceleration w' = -w/tau + noise, stationary sigma per axis: off when
  //! gaussMarkovSigma = 0 (w and its covariance stay zero).
  double gaussMarkovSigma = 0.0;  //!< [m/s^2] >= 0
  double gaussMarkovTau = 0.0;    //!< [s] > 0 when the sigma is
};

struct NavFilterParams {
  NavModelParams model{};
  NavNoiseParams noise{};
  //! [sigma] a measurement is rejected (not applied, counted) when its normalised innovation,
  //! sqrt(y^T S^-1 y), exceeds this; > 0 (infinity: no gate).
  double gate = 5.0;
  //! [m] the filter has diverged when sqrt(trace of the position covariance) exceeds this, or
  //! after `maxConsecutiveRejections` rejected measurements in a row (0: no such limit).
  double divergencePositionSigma = 1.0e4;
  int maxConsecutiveRejections = 0;
  //! Relinearisations of each measurement's update, in [1, 20] (1: the plain EKF; more: the
  //! iterated EKF, which a large prior error needs: a 100 m error seen at 2 km is 0.05 rad).
  int updateIterations = 4;
  //! Landmarks [m] in body-fixed (ACAF) axes about the centre: what a bearing's index names.
  std::span<const Vec3> landmarks_B{};
  //! The surface the altimeter's range is predicted on: a closed triangle mesh, body-fixed axes
  //! (empty: range measurements are rejected as singular).
  std::span<const Vec3> shapeVertices_B{};
  std::span<const gravity::Face> shapeFaces{};
};

enum class MeasurementKind : std::uint8_t {
  kBearing,   //!< unit vector to landmark `landmark`, N axes; sigma [rad] per axis
  kRange,     //!< altimeter range [m] along -r/|r| to the surface; sigma [m]
  kPosition,  //!< position fix r_N [m]; sigma [m] per axis
};

struct Measurement {
  MeasurementKind kind = MeasurementKind::kBearing;
  int landmark = -1;          //!< bearing: index into NavFilterParams::landmarks_B
  Vec3 value = Vec3::Zero();  //!< bearing: the measured unit vector; position: r_N [m]
  double range = 0.0;         //!< [m] range
  double sigma = 0.0;         //!< [rad] or [m], > 0
};

//! What step() reads: the measurements taken at t, and the attitude held since the last step.
struct NavInput {
  double t = 0.0;                  //!< [s] since the epoch, >= the last step's
  double alpha = 0.0, beta = 0.0;  //!< [rad] panel attitude held over (t_last, t]
  std::span<const Measurement> measurements{};
};

struct Estimate {
  double t = 0.0;                          //!< [s] of the estimate
  NavVector x = NavVector::Zero();         //!< the state (kPositionIndex ...)
  NavMatrix P = NavMatrix::Zero();         //!< its covariance
  Status status = Status::kNotConfigured;  //!< the most severe of this step's conditions
  int accepted = 0;                        //!< measurements applied this step
  int rejected = 0;                        //!< measurements the gate turned away this step
  int singular = 0;                        //!< measurements whose innovation covariance was singular
  double nis = 0.0;                        //!< [-] sum of the accepted measurements' y^T S^-1 y
  int nisDof = 0;                          //!< its degrees of freedom
  [[nodiscard]] Vec3 position() const noexcept { return x.segment<3>(kPositionIndex); }
  [[nodiscard]] Vec3 velocity() const noexcept { return x.segment<3>(kVelocityIndex); }
  [[nodiscard]] double srpScale() const noexcept { return x[kSrpScaleIndex]; }
};

class NavFilter {
 public:
  //! Check the parameters and start from (x0, P0) at t0. P0 must be symmetric positive
  //! semi-definite (checked: finite, symmetric, non-negative diagonal).
  [[nodiscard]] ParamStatus configure(const NavFilterParams& params, double t0, const NavVector& x0,
                                      const NavMatrix& P0) noexcept;

  //! Propagate to in.t with the attitude held, then apply each measurement in order. The status
  //! is the most severe of: kNonFinite (state or covariance not finite: the filter stops),
  //! kFilterDiverged, kSingularInnovation, kMeasurementRejected, kOk.
  Status step(const NavInput& in, Estimate& out) noexcept;

  //! The knowledge dynamics at (t, x) for the attitude (alpha, beta): x' and, if asked, A = dx'/dx.
  void derivatives(double t, const NavVector& x, double alpha, double beta, NavVector& xDot,
                   NavMatrix* a) const noexcept;

  //! The measurement predicted at (t, x) and its Jacobian H; for a bearing the residual's two
  //! components along the predicted line of sight's axes. False when it cannot be predicted
  //! (landmark index out of range, no mesh, the altimeter ray misses).
  struct Predicted {
    int dim = 0;                                                   //!< 1, 2 or 3
    Vec3 residual = Vec3::Zero();                                  //!< measured - predicted (first dim)
    Eigen::Matrix<double, 3, kNavStates> h = decltype(h)::Zero();  //!< first dim rows
  };
  [[nodiscard]] bool predict(double t, const NavVector& x, const Measurement& m, Predicted& out) const noexcept;

  [[nodiscard]] const Estimate& estimate() const noexcept { return est_; }
  [[nodiscard]] const NavFilterParams& params() const noexcept { return params_; }
  [[nodiscard]] bool gaussMarkov() const noexcept { return params_.noise.gaussMarkovSigma > 0.0; }

 private:
  struct TimeTerms {
    double t = -1.0e300;
    ephemeris::HeliocentricState sun{};
    Mat3 dcm_ACH_N = Mat3::Identity();
    Mat3 dcm_ACAF_N = Mat3::Identity();
  };
  [[nodiscard]] const TimeTerms& at(double t) const noexcept;
  void propagate(double t1, double alpha, double beta) noexcept;
  void update(double t, const Measurement& m) noexcept;

  NavFilterParams params_{};
  ephemeris::HeliocentricOrbit helio_;
  frames::BodyFixedFrame spin_;
  srp::OpticalSrp srp_;
  gravity::ShGravity<kMaxGravityDegree> sh_;
  NavMatrix qc_ = NavMatrix::Zero();  //!< continuous process noise
  Estimate est_{};
  int consecutiveRejections_ = 0;
  bool configured_ = false;
  mutable TimeTerms cache_{};
};

}  // namespace srpgnc::nav
