#pragma once
//! Scenario files (scenarios/README.md documents every key): what to simulate, read and checked
//! in full before anything runs, then turned into a fully loaded `sim::SimConfig` (fields and
//! meshes in memory, frozen orbits designed, units converted here, once).
#include <optional>
#include <string>

#include "srpgnc/control/frozen_terminator_orbit.hpp"
#include "srpgnc/control/orbit_controller.hpp"
#include "srpgnc/io/body_file.hpp"
#include "srpgnc/sim/sim_config.hpp"

namespace srpgnc::io {

enum class ImpactRadius { kCircumscribing, kMean };
inline constexpr std::array<EnumName<ImpactRadius>, 2> kImpactRadiusNames{{{ImpactRadius::kCircumscribing, "circumscribing"},
                                                                           {ImpactRadius::kMean, "mean"}}};
enum class ControllerKind { kNone, kConstant, kQlaw };
inline constexpr std::array<EnumName<ControllerKind>, 3> kControllerKindNames{{
    {ControllerKind::kNone, "none"}, {ControllerKind::kConstant, "constant"}, {ControllerKind::kQlaw, "qlaw"}}};

//! YAML defaults of the controller variant (the library has none): the variant the capture
//! study in docs/control.md supports best.
inline constexpr control::ElementOrigin kDefaultElementOrigin = control::ElementOrigin::kCentre;
inline constexpr control::AngleDistanceDerivative kDefaultAngleDerivative = control::AngleDistanceDerivative::kExact;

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
  std::string gravityFile;                  //!< coefficient file or shape model (resolved path), "" for point mass
  int gravityDegree = 0;
  ImpactRadius impactRadius = ImpactRadius::kCircumscribing;
  ControllerKind controller = ControllerKind::kQlaw;
  OrbitSpec reference;                      //!< the target orbit as written
  double referenceEq21E = 0.0;              //!< [-] e_r of Eq. 21 (for the record when e is tabulated)
  sim::SimConfig config;                    //!< what simulate() runs
};

//! Read and validate a scenario file (relative paths resolve against its folder).
[[nodiscard]] Scenario loadScenario(const std::string& file);
//! Parse scenario text; relative paths resolve against `baseDir`; `name` stands for the file.
[[nodiscard]] Scenario parseScenario(const std::string& text, const std::string& name, const std::string& baseDir);

}  // namespace srpgnc::io
