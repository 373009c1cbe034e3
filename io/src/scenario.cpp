#include "srpgnc/io/scenario.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "srpgnc/io/bounds.hpp"
#include "srpgnc/io/epoch_parse.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/input_file.hpp"
#include "srpgnc/core/units.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/ground/shape_harmonics.hpp"
#include "srpgnc/io/mesh_file.hpp"
#include "srpgnc/io/scenario_keys.hpp"
#include "srpgnc/io/sh_file.hpp"
#include "srpgnc/io/yaml_reader.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "srpgnc/sim/number_text.hpp"

namespace srpgnc::io {

namespace {

namespace fs = std::filesystem;

std::string resolvePath(const std::string& baseDir, const std::string& path) {
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::path(baseDir) / p).lexically_normal().string();
}

std::string requireExistingFile(YamlMap& map, const std::string& key, const std::string& baseDir) {
  const std::string path = resolvePath(baseDir, map.requireString(key));
  if (const std::string problem = inputFileProblem(path); !problem.empty())
    map.fail(key, "names a file that " + problem + " (" + path + ")");
  return path;
}

//! A number of `m` by its key table entry (srpgnc/io/scenario_keys.hpp), in SI.
double num(YamlMap& m, std::string_view path) { return readNumber(m, scenarioKey(path)); }
//! The same, `current` kept when the key is absent.
double numOr(YamlMap& m, std::string_view path, double current) { return readNumberOr(m, scenarioKey(path), current); }
Vec3 vec3(YamlMap& m, std::string_view path) {
  const std::vector<double> v = readNumbers(m, scenarioKey(path), 3);
  return Vec3(v[0], v[1], v[2]);
}
bool has(YamlMap& m, std::string_view path) { return m.has(std::string(leafKey(scenarioKey(path)))); }

OrbitSpec readOrbit(YamlMap& m) {
  OrbitSpec o;
  const std::string type = m.requireChoice("type", {"frozen_terminator", "elements"});
  o.frozen = type == "frozen_terminator";
  o.a = num(m, "reference.a_km");
  if (o.frozen) {
    if (has(m, "reference.e")) o.eccentricity = num(m, "reference.e");
    o.form = m.optionalEnum("eq21_form", control::FrozenEccentricityForm::kPaperMatching,
                            control::kFrozenEccentricityFormNames);
  } else {
    o.elements.a = o.a;
    o.elements.e = num(m, "reference.e");
    o.elements.i = num(m, "reference.i_deg");
    o.elements.omega = num(m, "reference.omega_deg");
    o.elements.raan = num(m, "reference.raan_deg");
    o.elements.f = num(m, "reference.f_deg");
    o.elements.p = orbit::semiLatusRectum(o.elements.a, o.elements.e);
    o.xOffset = num(m, "reference.x_offset_m");
  }
  m.finish();
  return o;
}

struct ResolvedOrbit {
  orbit::OrbitalElements elements;  //!< about its origin (ACH axes)
  double xOffset = 0.0;             //!< [m]
  double eq21E = 0.0;               //!< [-]
};

//! A frozen design through the core's designFrozenReference (with the truth spacecraft at the
//! scenario epoch), or explicit elements as written.
ResolvedOrbit resolveOrbit(const OrbitSpec& spec, const Scenario& sc, YamlMap& map, const std::string& key) {
  ResolvedOrbit out;
  if (!spec.frozen) {
    out.elements = spec.elements;
    out.xOffset = spec.xOffset;
    return out;
  }
  control::FrozenReferenceDesign d;
  d.a = spec.a;
  d.e = spec.eccentricity.value_or(0.0);
  d.form = spec.form;
  d.epoch = sc.config.epoch;
  d.bodyOrbit = sc.body.orbit;
  control::ControllerParams scratch;
  control::FrozenReference ref;
  if (const ParamStatus st = control::designFrozenReference(d, sc.body.mu, sc.config.truth.srpParams, scratch, ref);
      !st.ok()) {
    map.fail(key, "frozen orbit design failed: " + paramStatusText("", st));
  }
  out.elements = ref.elements;
  out.xOffset = ref.xOffset;
  out.eq21E = ref.eq21E;
  return out;
}

//! A gravity block (model and file) into `truth`, with the files read through `files`.
void readGravity(YamlMap& m, Scenario& sc, const std::string& baseDir, ScenarioFiles& files, double mu,
                 sim::TruthModel& truth) {
  truth.gravity = m.requireEnum("model", sim::kGravityModelNames);
  if (truth.gravity == sim::GravityModel::kSphericalHarmonics) {
    sc.gravityFile = requireExistingFile(m, "file", baseDir);
    sc.gravityDegree = readInteger(m, scenarioKey("gravity.degree"));
    truth.field = files.field(sc.gravityFile, sc.gravityDegree);
    const double muFile = truth.field.mu;
    if (std::abs(muFile - mu) > 1e-12 * mu) {
      m.fail("file", "has mu = " + sim::numberText(muFile) + " m^3/s^2 but the body file has " + sim::numberText(mu) +
                         " (" + sc.body.file + ")");
    }
  } else if (truth.gravity == sim::GravityModel::kPolyhedron) {
    sc.gravityFile = requireExistingFile(m, "shape_file", baseDir);
    truth.polyhedron = files.polyhedron(sc.gravityFile, mu, m.where("shape_file"));
  }
}

}  // namespace

std::vector<std::string> ScenarioFiles::paths() {
  const std::lock_guard<std::mutex> lock(mutex_);
  return {paths_.begin(), paths_.end()};
}

BodyDescription ScenarioFiles::body(const std::string& path) {
  const std::lock_guard<std::mutex> lock(mutex_);
  paths_.insert(path);
  auto it = bodies_.find(path);
  if (it == bodies_.end()) it = bodies_.emplace(path, loadBodyFile(path)).first;
  return it->second;
}

gravity::ShCoefficients<kMaxGravityDegree> ScenarioFiles::field(const std::string& path, int degree) {
  const std::lock_guard<std::mutex> lock(mutex_);
  paths_.insert(path);
  const auto key = std::make_pair(path, degree);
  auto it = fields_.find(key);
  if (it == fields_.end()) it = fields_.emplace(key, readShFile(path, degree).coefficients).first;
  return it->second;
}

std::shared_ptr<const ground::PolyhedronModel> ScenarioFiles::polyhedron(const std::string& path, double mu,
                                                                         const std::string& where) {
  const std::lock_guard<std::mutex> lock(mutex_);
  paths_.insert(path);
  const auto key = std::make_pair(path, mu);
  if (auto it = polyhedra_.find(key); it != polyhedra_.end()) return it->second;
  Mesh mesh = loadMesh(path);
  // The dynamics are centred on the centre of mass (as the coefficient files are).
  const Vec3 centroid = ground::massProperties(mesh.vertices, mesh.faces).centroid;
  for (Vec3& v : mesh.vertices) v -= centroid;
  auto model = std::make_shared<ground::PolyhedronModel>();
  if (const ground::MeshCheck check = model->build(mesh.vertices, mesh.faces, mu); check.status != Status::kOk) {
    throw InputError(where + ": mesh " + check.problem);
  }
  polyhedra_.emplace(key, model);
  return model;
}

std::string requireOutputName(YamlMap& root) {
  std::string name = root.requireString("name");
  // The name becomes a folder (runs/<name>): a plain file name, never a path.
  if (name.empty() || name.size() > 100 || name[0] == '.' || name[0] == '-' ||
      name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-") !=
          std::string::npos) {
    root.fail("name",
              "must be 1-100 characters of A-Z a-z 0-9 . _ - not starting with . or - (it names the output folder)");
  }
  return name;
}

Scenario parseScenario(const std::string& text, const std::string& name, const std::string& baseDir) {
  return buildScenario(YamlMap::loadString(text, name), baseDir);
}

namespace {

//! The spacecraft block: the optics of the truth (and, in a scenario, of the knowledge), the
//! slew limit and the cone.
void readSpacecraft(YamlMap& m, sim::SimConfig& cfg) {
  if (m.has("sigma_m2_per_kg")) {
    cfg.truth.srpParams.sigma = num(m, "spacecraft.sigma_m2_per_kg");
    if (m.has("area_m2") || m.has("mass_kg"))
      m.fail("sigma_m2_per_kg", "conflicts with area_m2/mass_kg: give one or the other");
  } else {
    if (!m.has("area_m2") && !m.has("mass_kg")) {
      throw InputError(m.where("sigma_m2_per_kg") + ": give sigma_m2_per_kg, or area_m2 and mass_kg");
    }
    const double area = num(m, "spacecraft.area_m2");
    cfg.truth.srpParams.sigma = area / num(m, "spacecraft.mass_kg");
  }
  srp::OpticalSrpParams& optics = cfg.truth.srpParams;
  optics.rho = num(m, "spacecraft.rho");
  optics.s = num(m, "spacecraft.s");
  optics.epsFront = num(m, "spacecraft.eps_front");
  optics.epsBack = num(m, "spacecraft.eps_back");
  optics.lambertian = num(m, "spacecraft.lambertian");
  // Slowest limit accepted: 1 deg a day; below it (5e-324 underflowed to "at once") no
  // command would ever be reached. Checked on the file's value, before it can underflow.
  const KeySpec& slew = scenarioKey("spacecraft.max_slew_rate_deg_s");
  const double slew_deg_s = m.optionalDouble(std::string(leafKey(slew)), *slew.fallback, *slew.range);
  if (slew_deg_s != 0.0 && slew_deg_s < 1.0 / 86400.0) {
    m.fail("max_slew_rate_deg_s", "must be 0 (no limit) or at least 1.16e-05 deg/s (1 deg a day)");
  }
  cfg.truth.maxSlewRate = slew.toSi * slew_deg_s;
  cfg.controller.alphaMax = num(m, "spacecraft.alpha_max_deg");
  m.finish();
}

//! The initial state block, after the reference (a frozen start defaults to its periapsis).
void readInitialState(YamlMap& m, Scenario& sc) {
  sim::SimConfig& cfg = sc.config;
  const std::string type = m.requireChoice("type", {"frozen_periapsis_plus_dv", "elements", "cartesian"});
  if (type == "cartesian") {
    cfg.r0_ACH = vec3(m, "initial_state.r_ach_m");
    cfg.v0_ACH = vec3(m, "initial_state.v_ach_mps");
  } else {
    const bool periapsis = type == "frozen_periapsis_plus_dv";
    OrbitSpec initial;
    if (m.has("orbit")) {
      YamlMap o = m.requireMap("orbit");
      initial = readOrbit(o);
      if (periapsis && !initial.frozen)
        m.fail("orbit", "must be a frozen_terminator orbit for type frozen_periapsis_plus_dv");
      if (!periapsis && initial.frozen) m.fail("orbit", "must be of type elements for type elements");
    } else if (periapsis) {
      initial = sc.reference;  // the reference orbit's periapsis
      if (!initial.frozen) m.fail("type", "needs a frozen reference orbit or an 'orbit' map");
    } else {
      throw InputError(m.where("orbit") + ": missing required key 'initial_state.orbit'");
    }
    const ResolvedOrbit init = resolveOrbit(initial, sc, m, m.has("orbit") ? "orbit" : "type");
    orbit::OrbitalElements el = init.elements;
    if (periapsis) el.f = 0.0;
    if (orbit::cartesianFromElements(el, sc.body.mu, cfg.r0_ACH, cfg.v0_ACH) != Status::kOk) {
      m.fail(m.has("orbit") ? "orbit" : "type", "the elements do not give a valid state");
    }
    cfg.r0_ACH += Vec3(init.xOffset, 0.0, 0.0);
  }
  if (has(m, "initial_state.dv_ach_mps")) cfg.v0_ACH += vec3(m, "initial_state.dv_ach_mps");
  if (has(m, "initial_state.dr_ach_m")) cfg.r0_ACH += vec3(m, "initial_state.dr_ach_m");
  m.finish();
}

//! The controller block, after the spacecraft and the reference.
void readController(YamlMap& m, Scenario& sc) {
  sim::SimConfig& cfg = sc.config;
  sc.controller = m.requireEnum("type", kControllerKindNames);
  control::ControllerParams& p = cfg.controller;
  p.mu = sc.body.mu;  // knowledge = truth for a scenario; campaigns disperse the truth
  p.srp = cfg.truth.srpParams;
  p.controlEnabled = sc.controller != ControllerKind::kNone;
  p.gain = sc.controller == ControllerKind::kConstant ? control::GainKind::kConstant : control::GainKind::kQlaw;
  // The YAML default of both variant choices is the one docs/control.md's measurements support.
  p.origin = m.optionalEnum("element_origin", kDefaultElementOrigin, control::kElementOriginNames);
  p.qlaw.angleDerivative = kDefaultAngleDerivative;
  if (sc.controller == ControllerKind::kConstant) {
    if (m.has("k")) {
      const std::vector<double> k = readNumbers(m, scenarioKey("controller.k"), 5);
      for (std::size_t j = 0; j < 5; ++j) p.constantGain.k[j] = k[j];
    }
    p.constantGain.aUnit = m.optionalChoice("a_unit", "km", {"km", "m"}) == "km" ? kmToM(1.0) : 1.0;
  } else {
    control::QlawParams& q = p.qlaw;
    q.wp = num(m, "controller.wp");
    if (has(m, "controller.w")) {
      const std::vector<double> w = readNumbers(m, scenarioKey("controller.w"), 5);
      for (std::size_t j = 0; j < 5; ++j) q.w[j] = w[j];
    }
    q.m = num(m, "controller.m");
    q.n = num(m, "controller.n");
    if (std::fmod(q.n, 2.0) != 0.0) m.fail("n", "must be an even number");
    q.r = num(m, "controller.r");
    q.b = num(m, "controller.b");
    q.rpMin = num(m, "controller.rp_min_km");
    q.k = num(m, "controller.penalty_k");
    q.angleDerivative =
        m.optionalEnum("angle_derivative", kDefaultAngleDerivative, control::kAngleDistanceDerivativeNames);
    q.bestRates = m.optionalEnum("best_rates", control::BestCaseRates::kPetropoulos, control::kBestCaseRatesNames);
  }
  // 0: off (the paper's law); above the reference apoapsis, or it would fight stationkeeping.
  p.escapeGuardApoapsis = num(m, "controller.escape_guard_apoapsis_km");
  const double referenceApoapsis = p.reference.a * (1.0 + p.reference.e);
  if (p.escapeGuardApoapsis > 0.0 && p.escapeGuardApoapsis <= referenceApoapsis) {
    m.fail("escape_guard_apoapsis_km",
           "must be 0 (off) or above the reference apoapsis " + sim::numberText(mToKm(referenceApoapsis)) + " km");
  }
  if (p.escapeGuardApoapsis > 0.0 && sc.controller == ControllerKind::kNone) {
    m.fail("escape_guard_apoapsis_km", "steers the spacecraft: it needs a controller (type is none)");
  }
  // The Stark rescue: on unless the file says false (a controller of type none steers nothing:
  // off, and an error when the file asks for it).
  const bool rescue = m.optionalBool("stark_rescue", p.starkRescue);
  if (rescue && m.has("stark_rescue") && sc.controller == ControllerKind::kNone)
    m.fail("stark_rescue", "steers the spacecraft: it needs a controller (type is none)");
  p.starkRescue = rescue && sc.controller != ControllerKind::kNone;
  p.starkRescueMargin = num(m, "controller.stark_rescue_margin_m2ps2");
  if (!p.starkRescue && has(m, "controller.stark_rescue_margin_m2ps2"))
    m.fail("stark_rescue_margin_m2ps2", "applies with the Stark rescue on only (stark_rescue: true)");
  if (auto band = m.optionalMap("deadband")) {
    p.deadband.bandA = num(*band, "controller.deadband.a_m");
    p.deadband.bandE = num(*band, "controller.deadband.e");
    band->finish();
  }
  m.finish();
}

//! Truth that differs from what the controller knows (campaigns write these; each key optional).
void readTruth(YamlMap& m, Scenario& sc, const std::string& baseDir, ScenarioFiles& files) {
  sim::SimConfig& cfg = sc.config;
  srp::OpticalSrpParams& t = cfg.truth.srpParams;
  t.sigma = numOr(m, "truth.sigma_m2_per_kg", t.sigma);
  t.rho = numOr(m, "truth.rho", t.rho);
  t.s = numOr(m, "truth.s", t.s);
  t.epsFront = numOr(m, "truth.eps_front", t.epsFront);
  t.epsBack = numOr(m, "truth.eps_back", t.epsBack);
  if (t.epsFront + t.epsBack <= 0.0) m.fail("eps_front", "and eps_back must not both be 0 (Eq. 2)");
  if (auto g = m.optionalMap("gravity")) {
    readGravity(*g, sc, baseDir, files, sc.body.mu, cfg.truth);
    g->finish();
  }
  const double mu = numOr(m, "truth.mu_m3_per_s2", cfg.body.mu);
  if (mu != cfg.body.mu) {
    // The truth body is heavier or lighter: the field keeps its normalized coefficients.
    if (cfg.truth.gravity == sim::GravityModel::kPolyhedron) {
      cfg.truth.polyhedron = files.polyhedron(sc.gravityFile, mu, m.where("mu_m3_per_s2"));
    }
    cfg.truth.field.mu = mu;
    cfg.body.mu = mu;
  }
  if (m.has("facets") && m.node()["facets"].IsSequence() && m.node()["facets"].size() > srp::FacetSrp::kMaxFacets)
    m.fail("facets", "holds " + std::to_string(m.node()["facets"].size()) + " facets, more than the " +
                         std::to_string(srp::FacetSrp::kMaxFacets) + " the force model takes");
  for (YamlMap& f : m.optionalMapList("facets")) {
    srp::Facet facet;
    facet.area = num(f, "truth.facets.area_m2");
    facet.normal_P = vec3(f, "truth.facets.normal");
    facet.rho = num(f, "truth.facets.rho");
    facet.s = num(f, "truth.facets.s");
    facet.epsFront = num(f, "truth.facets.eps_front");
    facet.epsBack = num(f, "truth.facets.eps_back");
    facet.bFront = num(f, "truth.facets.b_front");
    facet.bBack = num(f, "truth.facets.b_back");
    facet.twoSided = f.optionalBool("two_sided", false);
    f.finish();
    cfg.truth.facets.push_back(facet);
  }
  if (!cfg.truth.facets.empty()) {
    cfg.truth.mass = num(m, "truth.mass_kg");
  } else if (has(m, "truth.mass_kg")) {
    m.fail("mass_kg", "applies with `facets` only");
  }
  cfg.truth.shadow = m.optionalEnum("shadow", cfg.truth.shadow, sim::kShadowModelNames);
  if (cfg.truth.shadow == sim::ShadowModel::kSphere) {
    cfg.truth.shadowRadius = numOr(m, "truth.shadow_radius_m", sc.body.radiusMean);
  }
  if (cfg.truth.shadow != sim::ShadowModel::kSphere && has(m, "truth.shadow_radius_m")) {
    m.fail("shadow_radius_m", "applies with `shadow: sphere` only");
  }
  cfg.truth.bodyLight = m.optionalEnum("body_light", cfg.truth.bodyLight, sim::kBodyLightModelNames);
  srp::BodyLightParams& light = cfg.truth.bodyLightParams;
  if (cfg.truth.bodyLight != sim::BodyLightModel::kNone) {
    light.radius = sc.body.radiusMean;
    light.bondAlbedo = num(m, "truth.bond_albedo");
    light.phaseLaw = m.optionalEnum("phase_law", light.phaseLaw, sim::kPhaseLawNames);
    light.thermal = m.optionalEnum("thermal", light.thermal, sim::kThermalModelNames);
    if (light.phaseLaw == srp::PhaseLaw::kLinear) {
      light.phaseSlope = num(m, "truth.phase_slope_mag_per_deg");
    } else if (has(m, "truth.phase_slope_mag_per_deg")) {
      m.fail("phase_slope_mag_per_deg", "applies with `phase_law: linear` only");
    }
    if (light.phaseLaw == srp::PhaseLaw::kLinear && cfg.truth.bodyLight == sim::BodyLightModel::kShape) {
      m.fail("phase_law", "`linear` applies with `body_light: point` only (the faces of `shape` are Lambertian)");
    }
  } else {
    for (const char* key : {"bond_albedo", "phase_law", "phase_slope_mag_per_deg", "thermal"}) {
      if (m.has(key)) m.fail(key, "applies with `body_light: point` or `shape` only");
    }
  }
  const double c20 = num(m, "truth.c20_scale");
  const double c22 = num(m, "truth.c22_scale");
  if ((c20 != 1.0 || c22 != 1.0) && cfg.truth.gravity != sim::GravityModel::kSphericalHarmonics) {
    m.fail(c20 != 1.0 ? "c20_scale" : "c22_scale", "applies to a spherical-harmonic truth field only");
  }
  if (cfg.truth.field.degree >= 2) {
    cfg.truth.field.c(2, 0) *= c20;
    cfg.truth.field.c(2, 2) *= c22;
    cfg.truth.field.s(2, 2) *= c22;
  }
  m.finish();
}

//! Navigation and pointing errors.
void readErrors(YamlMap& m, sim::ErrorModel& e) {
  e.seed = m.optionalUint64("seed", 0);
  e.navPositionSigma = num(m, "errors.navigation_position_sigma_m");
  e.navVelocitySigma = num(m, "errors.navigation_velocity_sigma_mps");
  if (has(m, "errors.navigation_position_bias_m")) e.navPositionBias_ACH = vec3(m, "errors.navigation_position_bias_m");
  if (has(m, "errors.navigation_velocity_bias_mps"))
    e.navVelocityBias_ACH = vec3(m, "errors.navigation_velocity_bias_mps");
  e.pointingSigma = num(m, "errors.pointing_sigma_deg");
  if (has(m, "errors.pointing_bias_deg")) e.pointingBias_ACH = vec3(m, "errors.pointing_bias_deg");
  m.finish();
}

enum class InitialError { kDraw, kGiven };
constexpr std::array<EnumName<InitialError>, 2> kInitialErrorNames{
    {{InitialError::kDraw, "draw"}, {InitialError::kGiven, "given"}}};

//! The onboard navigation filter (docs/navigation.md).
void readNavigation(YamlMap& m, Scenario& sc, const std::string& baseDir, ScenarioFiles& files) {
  sim::NavigationConfig& n = sc.config.navigation;
  n.enabled = true;
  const std::string shape = requireExistingFile(m, "shape_file", baseDir);
  n.shape = files.polyhedron(shape, sc.body.mu, m.where("shape_file"));
  // The shape must be this body's, in km: its extent within 20 % of the body's circumscribing
  // radius (and of a polyhedral gravity shape's), or the spacecraft would navigate on another body.
  const auto sameSize = [](double a, double b) { return a <= 1.2 * b && b <= 1.2 * a; };
  const double extent = n.shape->maxVertexRadius();
  if (!sameSize(extent, sc.body.radiusCircumscribing)) {
    m.fail("shape_file", "is a shape of largest radius " + sim::numberText(extent) +
                             " m (read in km), not within 20 % of the body's circumscribing radius " +
                             sim::numberText(sc.body.radiusCircumscribing) + " m (" + sc.body.file +
                             "): another body's shape, or a file in metres?");
  }
  if (const auto& poly = sc.config.truth.polyhedron; poly && !sameSize(extent, poly->maxVertexRadius())) {
    m.fail("shape_file", "is a shape of largest radius " + sim::numberText(extent) +
                             " m, not within 20 % of the gravity shape's " + sim::numberText(poly->maxVertexRadius()) +
                             " m (" + sc.gravityFile + ")");
  }
  n.landmarkCount = readInteger(m, scenarioKey("navigation.landmark_count"));
  if (static_cast<std::size_t>(n.landmarkCount) > n.shape->vertices().size())
    m.fail("landmark_count", "exceeds the " + std::to_string(n.shape->vertices().size()) + " vertices of " + shape +
                                 " (the landmarks are vertices of the shape)");
  n.landmarkSigma = num(m, "navigation.landmark_sigma_m");
  n.gravityDegree = readInteger(m, scenarioKey("navigation.gravity_degree"));
  n.camera.imagePeriod = num(m, "navigation.image_period_s");
  n.camera.halfFieldOfView = num(m, "navigation.half_field_of_view_deg");
  n.camera.maxLandmarksPerImage = readInteger(m, scenarioKey("navigation.max_landmarks_per_image"));
  n.camera.bearingSigma = num(m, "navigation.bearing_sigma_rad");
  n.altimeter.period = num(m, "navigation.altimeter_period_s");
  n.altimeter.sigma = num(m, "navigation.altimeter_sigma_m");
  n.noise.accelerationPsd = num(m, "navigation.acceleration_psd_m2ps3");
  n.noise.srpScalePsd = num(m, "navigation.srp_scale_psd_per_s");
  n.noise.gaussMarkovSigma = num(m, "navigation.gauss_markov_sigma_mps2");
  if (n.noise.gaussMarkovSigma > 0.0) {
    n.noise.gaussMarkovTau = readNumber(m, [] {
      KeySpec k = scenarioKey("navigation.gauss_markov_tau_s");
      k.fallback.reset();  // required with the sigma
      return k;
    }());
  } else if (has(m, "navigation.gauss_markov_tau_s")) {
    m.fail("gauss_markov_tau_s", "applies with `gauss_markov_sigma_mps2` > 0 only");
  }
  n.gate = num(m, "navigation.gate_sigma");
  n.divergencePositionSigma = num(m, "navigation.divergence_position_sigma_m");
  n.maxStep = num(m, "navigation.step_s");
  n.initialPositionSigma = num(m, "navigation.initial_position_sigma_m");
  n.initialVelocitySigma = num(m, "navigation.initial_velocity_sigma_mps");
  n.initialSrpScaleSigma = num(m, "navigation.initial_srp_scale_sigma");
  n.drawInitialError = m.optionalEnum("initial_error", InitialError::kDraw, kInitialErrorNames) == InitialError::kDraw;
  const char* given[] = {"initial_position_error_ach_m", "initial_velocity_error_ach_mps", "initial_srp_scale"};
  if (n.drawInitialError) {
    for (const char* key : given)
      if (m.has(key)) m.fail(key, "applies with `initial_error: given` only");
  } else {
    if (has(m, "navigation.initial_position_error_ach_m"))
      n.initialPositionError_ACH = vec3(m, "navigation.initial_position_error_ach_m");
    if (has(m, "navigation.initial_velocity_error_ach_mps"))
      n.initialVelocityError_ACH = vec3(m, "navigation.initial_velocity_error_ach_mps");
    n.initialSrpScale = num(m, "navigation.initial_srp_scale");
  }
  n.settleTime = num(m, "navigation.settle_day");
  if (n.settleTime >= sc.config.duration)
    m.fail("settle_day", "is not before the end of the run (duration_day): no sample would be counted");
  n.seed = m.optionalUint64("seed", 1);
  m.finish();
}

void readIntegrator(YamlMap& m, sim::IntegratorOptions& o) {
  o.method = m.optionalEnum("method", o.method, sim::kIntegratorMethodNames);
  o.rtol = num(m, "integrator.rtol");
  o.atolPosition = num(m, "integrator.atol_position_m");
  o.atolVelocity = num(m, "integrator.atol_velocity_mps");
  if (has(m, "integrator.fixed_step_s") || o.method == sim::IntegratorOptions::Method::kRk4) {
    o.fixedStep = num(m, "integrator.fixed_step_s");
    if (o.method == sim::IntegratorOptions::Method::kCvodeAdams ||
        o.method == sim::IntegratorOptions::Method::kCvodeBdf) {
      m.fail("fixed_step_s", "applies to dp54, the erk_* methods and rk4 only (CVODE chooses its own steps)");
    }
  }
  o.maxSteps = readInteger(m, scenarioKey("integrator.max_steps"));
  m.finish();
}

}  // namespace

Scenario buildScenario(YamlMap root, const std::string& baseDir, ScenarioFiles* filesIn) {
  ScenarioFiles ownFiles;
  ScenarioFiles& files = filesIn != nullptr ? *filesIn : ownFiles;
  const std::string name = root.file();
  Scenario sc;
  sc.file = name;
  sc.name = requireOutputName(root);
  sc.description = root.optionalString("description", "");
  sc.body = files.body(requireExistingFile(root, "body", baseDir));
  sim::SimConfig& cfg = sc.config;
  cfg.epoch = parseEpoch(root.requireString("epoch"), root.where("epoch"));
  cfg.duration = num(root, "duration_day");
  cfg.body.mu = sc.body.mu;
  cfg.body.orbit = sc.body.orbit;
  cfg.body.rotation = sc.body.rotation;

  // Spacecraft.
  {
    YamlMap m = root.requireMap("spacecraft");
    readSpacecraft(m, sc.config);
  }

  // Gravity.
  {
    YamlMap m = root.requireMap("gravity");
    readGravity(m, sc, baseDir, files, sc.body.mu, cfg.truth);
    m.finish();
  }
  {
    YamlMap m = root.requireMap("perturbations");
    cfg.truth.solarTide = m.optionalBool("solar_tide", true);
    cfg.truth.srp = m.optionalBool("srp", true);
    if (!m.has("solar_tide") || !m.has("srp")) {
      throw InputError(m.where("solar_tide") + ": both 'solar_tide' and 'srp' must be given (true/false)");
    }
    m.finish();
  }

  {
    YamlMap m = root.requireMap("reference");
    sc.reference = readOrbit(m);
    const ResolvedOrbit ref = resolveOrbit(sc.reference, sc, m, "a_km");
    cfg.controller.reference = ref.elements;
    cfg.controller.xOffset = ref.xOffset;
    sc.referenceEq21E = ref.eq21E;
  }

  // Initial state.
  {
    YamlMap m = root.requireMap("initial_state");
    readInitialState(m, sc);
  }

  // Controller.
  {
    YamlMap m = root.requireMap("controller");
    readController(m, sc);
  }
  cfg.controlPeriod = num(root, "control_period_s");

  // Truth that differs from what the controller knows (campaigns write these; each key optional).
  // The field of the gravity block is what the navigation filter knows, whatever the truth's.
  sc.config.navigation.field = cfg.truth.gravity == sim::GravityModel::kSphericalHarmonics
                                   ? cfg.truth.field
                                   : gravity::ShCoefficients<kMaxGravityDegree>{};
  if (auto m = root.optionalMap("truth")) readTruth(*m, sc, baseDir, files);
  if (auto m = root.optionalMap("errors")) readErrors(*m, sc.config.errors);
  if (auto m = root.optionalMap("navigation")) readNavigation(*m, sc, baseDir, files);

  if (auto m = root.optionalMap("integrator")) readIntegrator(*m, sc.config.integrator);
  if (auto m = root.optionalMap("output")) {
    cfg.outputCadence = num(*m, "output.cadence_s");
    sc.writeOem = m->optionalBool("oem", false);
    sc.writeAem = m->optionalBool("aem", false);
    m->finish();
  }
  if (auto m = root.optionalMap("events")) {
    cfg.events.escapeRadius = num(*m, "events.escape_radius_km");
    cfg.events.escapeOnPositiveEnergy = m->optionalBool("escape_on_positive_energy", true);
    sc.impactRadius = m->optionalEnum("impact_radius", ImpactRadius::kCircumscribing, kImpactRadiusNames);
    m->finish();
  }
  cfg.events.impactRadius = sc.impactRadius == ImpactRadius::kMean ? sc.body.radiusMean : sc.body.radiusCircumscribing;
  root.finish();
  if (cfg.controlPeriod > cfg.duration) root.fail("control_period_s", "is longer than the run (duration_day)");
  if (cfg.duration / cfg.outputCadence > bounds::kMaxSamples) {
    throw InputError(sc.file + ": output.cadence_s: " + sim::numberText(cfg.outputCadence) + " s over " +
                     sim::numberText(secondsToDays(cfg.duration)) + " d gives more than " +
                     std::to_string(static_cast<long>(bounds::kMaxSamples)) + " samples");
  }
  // What the simulation layer checks (every component simulate() configures), blamed on the
  // keys that set it.
  try {
    sim::checkRunnable(cfg);
  } catch (const sim::ConfigError& ex) {
    // The field the simulation layer names, mapped back to the key that set it.
    if (ex.field() == "events.impactRadius" && cfg.truth.gravity == sim::GravityModel::kSphericalHarmonics) {
      throw InputError(sc.file + ": events.impact_radius: the impact radius " +
                       sim::numberText(cfg.events.impactRadius) + " m is below the reference radius " +
                       sim::numberText(cfg.truth.field.radius) + " m of " + sc.gravityFile +
                       " (the series diverges inside it): use a field with a smaller reference radius "
                       "or the circumscribing impact radius");
    }
    if (ex.field() == "r0_ACH") throw InputError(sc.file + ": initial_state: the spacecraft " + ex.rule());
    if (ex.field() == "truth.polyhedron") throw InputError(sc.gravityFile + ": the mesh " + ex.rule());
    if (const KeySpec* key = scenarioKeyOfMember(ex.field())) {
      throw InputError(sc.file + ": " + std::string(key->path) + " " + ex.rule(), std::string(key->path), ex.rule());
    }
    throw InputError(sc.file + ": " + ex.what());
  }
  return sc;
}

Scenario loadScenario(const std::string& file) {
  return parseScenario(readInputFile(file, kMaxYamlBytes), file, fs::path(file).parent_path().string());
}

}  // namespace srpgnc::io
