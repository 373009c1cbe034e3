#pragma once
//! Scenario files (scenarios/README.md documents every key): what to simulate, read and checked
//! in full before anything runs. Units are converted here, once.
#include <optional>
#include <string>

#include "body_file.hpp"
#include "cvode_integrator.hpp"
#include "sh_file.hpp"
#include "srpgnc/control/frozen_terminator_orbit.hpp"
#include "srpgnc/control/orbit_controller.hpp"

namespace srpgnc::app {

enum class GravityModel { kPointMass, kSphericalHarmonics, kPolyhedron };
enum class ImpactRadius { kCircumscribing, kMean };

//! An orbit given as a frozen terminator design (Eqs. 21-22) or as explicit elements.
struct OrbitSpec {
  bool frozen = true;                       //!< frozen terminator design (else explicit elements)
  double a = 0.0;                           //!< [m] about the orbit's origin
  std::optional<double> eccentricity;       //!< tabulated e (frozen); absent: Eq. 21
  control::FrozenEccentricityForm form = control::FrozenEccentricityForm::kPaperMatching;
  orbit::OrbitalElements elements{};        //!< explicit elements (ACH axes)
  double xOffset = 0.0;                     //!< [m] explicit origin offset (explicit elements only)
};

struct Scenario {
  std::string name;
  std::string file;                         //!< where it was read from ("(embedded)" for the default)
  std::string description;
  BodyDescription body;
  time::Epoch epoch;
  double duration = 0.0;                    //!< [s]
  srp::OpticalSrpParams srp{};
  double alphaMax = 0.0;                    //!< [rad]
  GravityModel gravity = GravityModel::kPointMass;
  std::string gravityFile;                  //!< coefficient file or shape model (resolved path)
  int gravityDegree = 0;
  std::optional<ShFile> shField;            //!< loaded coefficients (spherical harmonics)
  bool solarTide = true;
  bool srpEnabled = true;
  OrbitSpec reference;                      //!< the target orbit of the controller
  // Initial state.
  enum class InitialKind { kCartesian, kElements, kFrozenPeriapsisPlusDv } initialKind = InitialKind::kFrozenPeriapsisPlusDv;
  Vec3 r0_ACH = Vec3::Zero();               //!< [m] (cartesian) about the centre, ACH axes
  Vec3 v0_ACH = Vec3::Zero();               //!< [m/s] (cartesian) inertial velocity, ACH axes
  OrbitSpec initialOrbit;                   //!< (elements / frozen periapsis)
  Vec3 dv_ACH = Vec3::Zero();               //!< [m/s] impulse added at the initial point
  // Controller.
  enum class ControllerKind { kNone, kConstant, kQlaw } controller = ControllerKind::kQlaw;
  control::ControllerParams controllerParams{};  //!< gains and options (reference filled at run time)
  double controlPeriod = 300.0;             //!< [s]
  IntegratorOptions integrator{};
  double outputCadence = 600.0;             //!< [s]
  double escapeRadius = 10000.0;            //!< [m]
  bool escapeOnPositiveEnergy = true;
  ImpactRadius impactRadius = ImpactRadius::kCircumscribing;
};

//! Read and validate a scenario file (relative paths resolve against its folder).
[[nodiscard]] Scenario loadScenario(const std::string& file);
//! Parse scenario text; relative paths resolve against `baseDir`; `name` stands for the file.
[[nodiscard]] Scenario parseScenario(const std::string& text, const std::string& name, const std::string& baseDir);

}  // namespace srpgnc::app
