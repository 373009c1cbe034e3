#pragma once
//! Everything a closed-loop run needs, fully loaded: no file names, no YAML. The I/O layer
//! (`srpgnc::io::loadScenario`) fills one from a scenario file; a C++ program can fill one by
//! hand (examples/closed_loop.cpp). Truth and knowledge are separate: the truth dynamics use
//! `truth`, the controller its own `controller.srp` and `controller.mu`.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "srpgnc/control/orbit_controller.hpp"
#include "srpgnc/core/capacity.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/enum_table.hpp"
#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/frames/body_fixed_frame.hpp"
#include "srpgnc/gravity/sh_gravity.hpp"
#include "srpgnc/ground/polyhedron_model.hpp"
#include "srpgnc/nav/nav_filter.hpp"
#include "srpgnc/sim/integrator.hpp"
#include "srpgnc/srp/body_light.hpp"
#include "srpgnc/srp/facet_srp.hpp"

namespace srpgnc::sim {

//! A configuration that cannot run, naming the field (for example "truth.gravity.field").
class ConfigError : public std::invalid_argument {
 public:
  //! `field` names the SimConfig member ("events.escapeRadius"), `rule` what it broke.
  ConfigError(std::string field, std::string rule)
      : std::invalid_argument(field + " " + rule), field_(std::move(field)), rule_(std::move(rule)) {}
  [[nodiscard]] const std::string& field() const noexcept { return field_; }
  [[nodiscard]] const std::string& rule() const noexcept { return rule_; }

 private:
  std::string field_, rule_;
};

enum class GravityModel { kPointMass, kSphericalHarmonics, kPolyhedron };
inline constexpr std::array<EnumName<GravityModel>, 3> kGravityModelNames{
    {{GravityModel::kPointMass, "point_mass"},
     {GravityModel::kSphericalHarmonics, "spherical_harmonics"},
     {GravityModel::kPolyhedron, "polyhedron"}}};

//! The body's shadow on the SRP (docs/dynamics.md): none (the paper: full sunlight everywhere),
//! a sphere with the Sun's finite disc (umbra and penumbra, srp/shadow.hpp), or the polyhedron
//! of a polyhedral truth gravity, its disc sampled by rays (ground/shape_shadow.hpp).
enum class ShadowModel { kNone, kSphere, kShape };
inline constexpr std::array<EnumName<ShadowModel>, 3> kShadowModelNames{
    {{ShadowModel::kNone, "none"}, {ShadowModel::kSphere, "sphere"}, {ShadowModel::kShape, "shape"}}};

//! Light from the body on the spacecraft (docs/dynamics.md): none (the paper), a point source at
//! the body centre with the closed forms of a sphere (srp/body_light.hpp), or the sum over the
//! faces of the polyhedron of a polyhedral truth gravity (ground/shape_light.hpp).
enum class BodyLightModel { kNone, kPoint, kShape };
inline constexpr std::array<EnumName<BodyLightModel>, 3> kBodyLightModelNames{
    {{BodyLightModel::kNone, "none"}, {BodyLightModel::kPoint, "point"}, {BodyLightModel::kShape, "shape"}}};
inline constexpr std::array<EnumName<srp::PhaseLaw>, 2> kPhaseLawNames{
    {{srp::PhaseLaw::kLambert, "lambert"}, {srp::PhaseLaw::kLinear, "linear"}}};
inline constexpr std::array<EnumName<srp::ThermalModel>, 3> kThermalModelNames{
    {{srp::ThermalModel::kNone, "none"},
     {srp::ThermalModel::kEquilibrium, "equilibrium"},
     {srp::ThermalModel::kIsothermal, "isothermal"}}};

//! The body as the truth dynamics see it.
struct BodyModel {
  double mu = 0.0;                          //!< [m^3/s^2] truth gravitational parameter
  ephemeris::HeliocentricElements orbit{};  //!< heliocentric orbit (N = ecliptic J2000)
  frames::BodyRotationParams rotation{};    //!< pole and spin
};

struct TruthModel {
  GravityModel gravity = GravityModel::kPointMass;
  //! Spherical harmonics about the centre of mass, body-fixed axes (degree <= kMaxGravityDegree).
  gravity::ShCoefficients<kMaxGravityDegree> field{};
  //! Polyhedron with its origin at the centre of mass (shared: campaigns reuse one model).
  std::shared_ptr<const ground::PolyhedronModel> polyhedron;
  bool solarTide = true;              //!< differential solar gravity
  bool srp = true;                    //!< optical SRP of the commanded attitude
  srp::OpticalSrpParams srpParams{};  //!< truth optical properties and sigma
  //! [rad/s] the panel normal turns from its attitude to a new command along the great circle
  //! at this rate (and the SRP force follows it); 0: at once (the paper's zero-order hold).
  double maxSlewRate = 0.0;
  //! The spacecraft as flat facets in the panel frame for the truth SRP force (srp/facet_srp.hpp);
  //! empty: the flat plate of srpParams (the controller plans with its own knowledge either way).
  std::vector<srp::Facet> facets;
  double mass = 0.0;  //!< [kg] of the faceted spacecraft
  ShadowModel shadow = ShadowModel::kNone;
  double shadowRadius = 0.0;  //!< [m] radius of the shadowing sphere (> 0 with the sphere model)
  //! Reflected sunlight and thermal emission of the body on the spacecraft's facets (or on the
  //! flat plate of srpParams, lit from behind too: srp::plateFacet).
  BodyLightModel bodyLight = BodyLightModel::kNone;
  srp::BodyLightParams bodyLightParams{};  //!< radius: of the point source's sphere
};

struct EventConfig {
  double impactRadius = 0.0;           //!< [m] r below it is an impact, >= the field's reference radius
  double escapeRadius = 10000.0;       //!< [m] r above it is an escape
  bool escapeOnPositiveEnergy = true;  //!< osculating two-body energy > 0 is an escape
};

//! Errors between the truth and what the controller sees or does (campaigns): Gaussian
//! navigation errors on the state each update sees, a constant navigation bias, and Gaussian
//! pointing errors of the executed panel normal with a constant bias. Deterministic in `seed`.
struct ErrorModel {
  std::uint64_t seed = 0;
  double navPositionSigma = 0.0;            //!< [m] per axis, white, each update
  double navVelocitySigma = 0.0;            //!< [m/s] per axis, white, each update
  Vec3 navPositionBias_ACH = Vec3::Zero();  //!< [m] constant, ACH axes
  Vec3 navVelocityBias_ACH = Vec3::Zero();  //!< [m/s] constant, ACH axes
  double pointingSigma = 0.0;               //!< [rad] per axis perpendicular to the normal, each update
  Vec3 pointingBias_ACH = Vec3::Zero();  //!< [rad] constant small rotation (its part perpendicular to the normal acts)
  [[nodiscard]] bool any() const noexcept {
    return navPositionSigma > 0.0 || navVelocitySigma > 0.0 || pointingSigma > 0.0 || !navPositionBias_ACH.isZero() ||
           !navVelocityBias_ACH.isZero() || !pointingBias_ACH.isZero();
  }
};

//! Navigation in the loop (docs/navigation.md; sim/navigation.hpp runs it).
struct CameraModel {
  double imagePeriod = 3600.0;                //!< [s] > 0: an image at the first tick at or after each multiple
  double halfFieldOfView = 15.0 * kDegToRad;  //!< [rad] in (0, pi/2): half-angle of the cone about the boresight
  int maxLandmarksPerImage = 20;              //!< >= 1: the first visible ones of the catalogue
  double bearingSigma = 1.0e-4;               //!< [rad] > 0 per axis of the line of sight
};

struct AltimeterModel {
  double period = 0.0;  //!< [s] >= 0 (0: no altimeter): a range at the first tick at or after each multiple
  double sigma = 1.0;   //!< [m] > 0
};

struct NavigationConfig {
  bool enabled = false;  //!< off: the controller sees the truth (or `errors`)
  //! The shape the landmarks lie on and the altimeter ranges to (truth and knowledge alike).
  std::shared_ptr<const ground::PolyhedronModel> shape;
  int landmarkCount = 50;      //!< in [1, vertices]: vertices spread evenly over the mesh's list
  double landmarkSigma = 0.0;  //!< [m] >= 0 per axis: the catalogue's error (knowledge)
  int gravityDegree = 0;       //!< the filter's field: `field` to this degree (0: point mass)
  //! The field the filter knows (the scenario's `gravity` block, whatever the truth's): its
  //! degree at least gravityDegree.
  gravity::ShCoefficients<kMaxGravityDegree> field{};
  nav::NavNoiseParams noise{};             //!< process noise of the filter
  double gate = 5.0;                       //!< [sigma] innovation gate
  double divergencePositionSigma = 1.0e4;  //!< [m]
  double maxStep = 60.0;                   //!< [s] RK4 step of the filter's propagation
  //! The initial estimate: truth + error; the error drawn from the initial covariance (diagonal,
  //! per axis, ACH axes) when drawInitialError, else the given vectors.
  double initialPositionSigma = 100.0;   //!< [m]
  double initialVelocitySigma = 1.0e-3;  //!< [m/s]
  double initialSrpScaleSigma = 0.2;     //!< [-]
  bool drawInitialError = true;
  Vec3 initialPositionError_ACH = Vec3::Zero();  //!< [m]
  Vec3 initialVelocityError_ACH = Vec3::Zero();  //!< [m/s]
  double initialSrpScale = 1.0;                  //!< [-] the estimate's SRP scale at the start
  double settleTime = 2.0 * 86400.0;             //!< [s] the statistics count from here on
  std::uint64_t seed = 1;                        //!< measurement noise, catalogue and initial errors
  CameraModel camera{};
  AltimeterModel altimeter{};
};

struct SimConfig {
  time::Epoch epoch;      //!< [s TDB] start of the run
  double duration = 0.0;  //!< [s] > 0
  BodyModel body{};
  TruthModel truth{};
  Vec3 r0_ACH = Vec3::Zero();  //!< [m] initial position about the centre, ACH axes at the epoch
  Vec3 v0_ACH = Vec3::Zero();  //!< [m/s] initial inertial velocity, ACH axes
  //! Controller (knowledge: its own mu and srp), with the reference and x_offset. The
  //! convergence verdict uses controller.reference about controller.xOffset (docs/design.md §7).
  control::ControllerParams controller{};
  double controlPeriod = 300.0;  //!< [s] zero-order-hold period
  double outputCadence = 600.0;  //!< [s] sample spacing
  IntegratorOptions integrator{};
  EventConfig events{};
  ErrorModel errors{};            //!< navigation and pointing errors (none by default)
  NavigationConfig navigation{};  //!< the onboard filter the controller flies on (off by default)
  bool keepSamples = true;        //!< SimResult::samples holds every sample (off: stream only)
  //! Open-loop replay: when set, update k holds (alpha, beta) = (*commandSchedule)[k] [rad]
  //! instead of the controller's command (the controller still runs for the diagnostics). The
  //! schedule must cover every update; used to compare integrators on one command sequence.
  std::shared_ptr<const std::vector<std::array<double, 2>>> commandSchedule;
};

//! Check a configuration without running it; throws ConfigError naming the first bad field.
void checkConfig(const SimConfig& config);

}  // namespace srpgnc::sim
