#pragma once
//! Scenario files (scenarios/README.md documents every key): what to simulate, read and checked
//! in full before anything runs, then turned into a fully loaded `sim::SimConfig` (fields and
//! meshes in memory, frozen orbits designed, units converted here, once).
#include <map>
#include <set>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "srpgnc/control/frozen_terminator_orbit.hpp"
#include "srpgnc/control/orbit_controller.hpp"
#include "srpgnc/io/body_file.hpp"
#include "srpgnc/io/yaml_reader.hpp"
#include "srpgnc/sim/sim_config.hpp"

namespace srpgnc::io {

enum class ImpactRadius { kCircumscribing, kMean };
inline constexpr std::array<EnumName<ImpactRadius>, 2> kImpactRadiusNames{
    {{ImpactRadius::kCircumscribing, "circumscribing"}, {ImpactRadius::kMean, "mean"}}};
enum class ControllerKind { kNone, kConstant, kQlaw };
inline constexpr std::array<EnumName<ControllerKind>, 3> kControllerKindNames{
    {{ControllerKind::kNone, "none"}, {ControllerKind::kConstant, "constant"}, {ControllerKind::kQlaw, "qlaw"}}};

//! YAML defaults of the controller variant (the library has none): the variant the capture
//! study in docs/control.md supports best.
inline constexpr control::ElementOrigin kDefaultElementOrigin = control::ElementOrigin::kCentre;
inline constexpr control::AngleDistanceDerivative kDefaultAngleDerivative = control::AngleDistanceDerivative::kExact;

//! An orbit given as a frozen terminator design (Eqs. 21-22) or as explicit elements.
struct OrbitSpec {
  bool frozen = true;                  //!< frozen terminator design (else explicit elements)
  double a = 0.0;                      //!< [m] about the orbit's origin
  std::optional<double> eccentricity;  //!< tabulated e (frozen); absent: Eq. 21
  control::FrozenEccentricityForm form = control::FrozenEccentricityForm::kPaperMatching;
  orbit::OrbitalElements elements{};  //!< explicit elements (ACH axes)
  double xOffset = 0.0;               //!< [m] explicit origin offset (explicit elements only)
};

struct Scenario {
  std::string name;
  std::string file;  //!< where it was read from ("(embedded)" for the default)
  std::string description;
  BodyDescription body;
  std::string gravityFile;  //!< coefficient file or shape model (resolved path), "" for point mass
  int gravityDegree = 0;
  ImpactRadius impactRadius = ImpactRadius::kCircumscribing;
  ControllerKind controller = ControllerKind::kQlaw;
  OrbitSpec reference;          //!< the target orbit as written
  double referenceEq21E = 0.0;  //!< [-] e_r of Eq. 21 (for the record when e is tabulated)
  bool writeOem = false;        //!< output.oem: trajectory.oem (CCSDS OEM, io/ccsds.hpp)
  bool writeAem = false;        //!< output.aem: attitude.aem (CCSDS AEM)
  sim::SimConfig config;        //!< what simulate() runs
};

//! Files a scenario refers to, read once and shared by the scenarios built with this cache
//! (a campaign builds one scenario per case from the same files). Thread-safe.
class ScenarioFiles {
 public:
  [[nodiscard]] BodyDescription body(const std::string& path);
  [[nodiscard]] gravity::ShCoefficients<kMaxGravityDegree> field(const std::string& path, int degree);
  //! The polyhedron of a shape file, centred on its centre of mass; throws InputError naming `where`.
  [[nodiscard]] std::shared_ptr<const ground::PolyhedronModel> polyhedron(const std::string& path, double mu,
                                                                          const std::string& where);
  //! Every file read through this cache, sorted (a campaign digests them for --resume).
  [[nodiscard]] std::vector<std::string> paths();

 private:
  std::mutex mutex_;
  std::set<std::string> paths_;
  std::map<std::string, BodyDescription> bodies_;
  std::map<std::pair<std::string, int>, gravity::ShCoefficients<kMaxGravityDegree>> fields_;
  std::map<std::pair<std::string, double>, std::shared_ptr<const ground::PolyhedronModel>> polyhedra_;
};

//! Build a scenario from a checked YAML document (YamlMap::loadString / fromNode); relative
//! paths resolve against `baseDir`; `files` caches what it reads (a fresh one when null).
[[nodiscard]] Scenario buildScenario(YamlMap root, const std::string& baseDir, ScenarioFiles* files = nullptr);

//! The `name` key of a scenario or campaign: it names the output folder, so a plain file name.
[[nodiscard]] std::string requireOutputName(YamlMap& root);

//! Read and validate a scenario file (relative paths resolve against its folder).
[[nodiscard]] Scenario loadScenario(const std::string& file);
//! Parse scenario text; relative paths resolve against `baseDir`; `name` stands for the file.
[[nodiscard]] Scenario parseScenario(const std::string& text, const std::string& name, const std::string& baseDir);

}  // namespace srpgnc::io
