#include "scenario.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "epoch_parse.hpp"
#include "input_error.hpp"
#include "srpgnc/core/constants.hpp"
#include "yaml_reader.hpp"

namespace srpgnc::app {

namespace {

namespace fs = std::filesystem;

std::string resolvePath(const std::string& baseDir, const std::string& path) {
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::path(baseDir) / p).lexically_normal().string();
}

std::string requireExistingFile(YamlMap& map, const std::string& key, const std::string& baseDir) {
  const std::string path = resolvePath(baseDir, map.requireString(key));
  if (!fs::is_regular_file(path)) map.fail(key, "names a file that does not exist (" + path + ")");
  return path;
}

Range angleRange() { return Range::closed(-360.0, 360.0); }

OrbitSpec readOrbit(YamlMap& m) {
  OrbitSpec o;
  const std::string type = m.requireChoice("type", {"frozen_terminator", "elements"});
  o.frozen = type == "frozen_terminator";
  o.a = m.requireDouble("a_km", Range::positive()) * 1000.0;
  if (o.frozen) {
    if (m.has("e")) o.eccentricity = m.requireDouble("e", Range{0.0, 1.0, true, true});
    const std::string form = m.optionalChoice("eq21_form", "paper_matching", {"paper_matching", "printed"});
    o.form = form == "printed" ? control::FrozenEccentricityForm::kPrinted : control::FrozenEccentricityForm::kPaperMatching;
  } else {
    o.elements.a = o.a;
    o.elements.e = m.requireDouble("e", Range{0.0, 1.0, true, true});
    o.elements.i = m.requireDouble("i_deg", Range{0.0, 180.0, true, true}) * kDegToRad;
    o.elements.omega = m.requireDouble("omega_deg", angleRange()) * kDegToRad;
    o.elements.raan = m.requireDouble("raan_deg", angleRange()) * kDegToRad;
    o.elements.f = m.optionalDouble("f_deg", 0.0, angleRange()) * kDegToRad;
    o.elements.p = orbit::semiLatusRectum(o.elements.a, o.elements.e);
    o.xOffset = m.optionalDouble("x_offset_m", 0.0, Range::any());
  }
  m.finish();
  return o;
}

Vec3 vector3(YamlMap& m, const std::string& key) {
  const std::vector<double> v = m.requireVector(key, 3, Range::any());
  return Vec3(v[0], v[1], v[2]);
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& name, const std::string& baseDir) {
  YamlMap root = YamlMap::loadString(text, name);
  Scenario sc;
  sc.file = name;
  sc.name = root.requireString("name");
  sc.description = root.optionalString("description", "");
  sc.body = loadBodyFile(requireExistingFile(root, "body", baseDir));
  sc.epoch = parseEpoch(root.requireString("epoch"), root.where("epoch"));
  sc.duration = root.requireDouble("duration_day", Range::positive()) * kSecondsPerDay;

  // Spacecraft.
  {
    YamlMap m = root.requireMap("spacecraft");
    if (m.has("sigma_m2_per_kg")) {
      sc.srp.sigma = m.requireDouble("sigma_m2_per_kg", Range::positive());
      if (m.has("area_m2") || m.has("mass_kg")) m.fail("sigma_m2_per_kg", "conflicts with area_m2/mass_kg: give one or the other");
    } else {
      if (!m.has("area_m2") && !m.has("mass_kg")) {
        throw InputError(m.where("sigma_m2_per_kg") + ": give sigma_m2_per_kg, or area_m2 and mass_kg");
      }
      sc.srp.sigma = m.requireDouble("area_m2", Range::positive()) / m.requireDouble("mass_kg", Range::positive());
    }
    sc.srp.rho = m.requireDouble("rho", Range::closed(0.0, 1.0));
    sc.srp.s = m.requireDouble("s", Range::closed(0.0, 1.0));
    sc.srp.epsFront = m.requireDouble("eps_front", Range::closed(0.0, 1.0));
    sc.srp.epsBack = m.requireDouble("eps_back", Range::closed(0.0, 1.0));
    if (sc.srp.epsFront + sc.srp.epsBack <= 0.0) m.fail("eps_front", "and eps_back must not both be 0 (Eq. 2)");
    sc.srp.lambertian = m.optionalDouble("lambertian", kLambertianCoefficient, Range::closed(0.0, 1.0));
    sc.alphaMax = m.requireDouble("alpha_max_deg", Range{0.0, 90.0, true, false}) * kDegToRad;
    m.finish();
  }

  // Gravity.
  {
    YamlMap m = root.requireMap("gravity");
    const std::string model = m.requireChoice("model", {"point_mass", "spherical_harmonics", "polyhedron"});
    if (model == "spherical_harmonics") {
      sc.gravity = GravityModel::kSphericalHarmonics;
      sc.gravityFile = requireExistingFile(m, "file", baseDir);
      sc.gravityDegree = m.requireInt("degree", 0, kMaxGravityDegree);
      sc.shField = readShFile(sc.gravityFile, sc.gravityDegree);
      const double muFile = sc.shField->coefficients.mu;
      if (std::abs(muFile - sc.body.mu) > 1e-12 * sc.body.mu) {
        m.fail("file", "has mu = " + std::to_string(muFile) + " m^3/s^2 but the body file has " +
                           std::to_string(sc.body.mu) + " (" + sc.body.file + ")");
      }
    } else if (model == "polyhedron") {
      sc.gravity = GravityModel::kPolyhedron;
      sc.gravityFile = requireExistingFile(m, "shape_file", baseDir);
    } else {
      sc.gravity = GravityModel::kPointMass;
    }
    m.finish();
  }
  {
    YamlMap m = root.requireMap("perturbations");
    sc.solarTide = m.optionalBool("solar_tide", true);
    sc.srpEnabled = m.optionalBool("srp", true);
    if (!m.has("solar_tide") || !m.has("srp")) {
      throw InputError(m.where("solar_tide") + ": both 'solar_tide' and 'srp' must be given (true/false)");
    }
    m.finish();
  }

  {
    YamlMap m = root.requireMap("reference");
    sc.reference = readOrbit(m);
  }

  // Initial state.
  {
    YamlMap m = root.requireMap("initial_state");
    const std::string type = m.requireChoice("type", {"frozen_periapsis_plus_dv", "elements", "cartesian"});
    if (type == "cartesian") {
      sc.initialKind = Scenario::InitialKind::kCartesian;
      sc.r0_ACH = vector3(m, "r_ach_m");
      sc.v0_ACH = vector3(m, "v_ach_mps");
    } else {
      sc.initialKind = type == "elements" ? Scenario::InitialKind::kElements : Scenario::InitialKind::kFrozenPeriapsisPlusDv;
      if (m.has("orbit")) {
        YamlMap o = m.requireMap("orbit");
        sc.initialOrbit = readOrbit(o);
        if (sc.initialKind == Scenario::InitialKind::kFrozenPeriapsisPlusDv && !sc.initialOrbit.frozen) {
          m.fail("orbit", "must be a frozen_terminator orbit for type frozen_periapsis_plus_dv");
        }
        if (sc.initialKind == Scenario::InitialKind::kElements && sc.initialOrbit.frozen) {
          m.fail("orbit", "must be of type elements for type elements");
        }
      } else if (sc.initialKind == Scenario::InitialKind::kFrozenPeriapsisPlusDv) {
        sc.initialOrbit = sc.reference;  // the reference orbit's periapsis
        if (!sc.initialOrbit.frozen) m.fail("type", "needs a frozen reference orbit or an 'orbit' map");
      } else {
        throw InputError(m.where("orbit") + ": missing required key 'initial_state.orbit'");
      }
    }
    sc.dv_ACH = m.has("dv_ach_mps") ? vector3(m, "dv_ach_mps") : Vec3::Zero();
    m.finish();
  }

  // Controller.
  {
    YamlMap m = root.requireMap("controller");
    const std::string type = m.requireChoice("type", {"none", "constant", "qlaw"});
    control::ControllerParams& p = sc.controllerParams;
    p.controlEnabled = type != "none";
    sc.controller = type == "none" ? Scenario::ControllerKind::kNone
                                   : (type == "constant" ? Scenario::ControllerKind::kConstant : Scenario::ControllerKind::kQlaw);
    p.gain = type == "constant" ? control::GainKind::kConstant : control::GainKind::kQlaw;
    const std::string origin = m.optionalChoice("element_origin", "centre", {"shifted", "centre"});
    p.origin = origin == "centre" ? control::ElementOrigin::kCentre : control::ElementOrigin::kShifted;
    if (type == "constant") {
      if (m.has("k")) {
        const std::vector<double> k = m.requireVector("k", 5, Range::nonNegative());
        for (std::size_t j = 0; j < 5; ++j) p.constantGain.k[j] = k[j];
      }
      p.constantGain.aUnit = m.optionalChoice("a_unit", "km", {"km", "m"}) == "km" ? 1000.0 : 1.0;
    } else {
      control::QlawParams& q = p.qlaw;
      q.wp = m.optionalDouble("wp", q.wp, Range::nonNegative());
      if (m.has("w")) {
        const std::vector<double> w = m.requireVector("w", 5, Range::nonNegative());
        for (std::size_t j = 0; j < 5; ++j) q.w[j] = w[j];
      }
      q.m = m.optionalDouble("m", q.m, Range::positive());
      q.n = m.optionalDouble("n", q.n, Range::positive());
      if (std::fmod(q.n, 2.0) != 0.0) m.fail("n", "must be an even number");
      q.r = m.optionalDouble("r", q.r, Range::positive());
      q.b = m.optionalDouble("b", q.b, Range::nonNegative());
      q.rpMin = m.optionalDouble("rp_min_km", q.rpMin / 1000.0, Range::positive()) * 1000.0;
      q.k = m.optionalDouble("penalty_k", q.k, Range::nonNegative());
      const std::string deriv = m.optionalChoice("angle_derivative", "paper", {"paper", "exact"});
      q.angleDerivative = deriv == "exact" ? control::AngleDistanceDerivative::kExact : control::AngleDistanceDerivative::kPaper;
    }
    m.finish();
  }
  sc.controlPeriod = root.requireDouble("control_period_s", Range{1.0, 86400.0, false, false});

  if (auto m = root.optionalMap("integrator")) {
    IntegratorOptions& o = sc.integrator;
    o.method = m->optionalChoice("method", "adams", {"adams", "bdf"}) == "bdf" ? IntegratorOptions::Method::kBdf
                                                                              : IntegratorOptions::Method::kAdams;
    o.rtol = m->optionalDouble("rtol", o.rtol, Range{1e-14, 1e-3, false, false});
    o.atolPosition = m->optionalDouble("atol_position_m", o.atolPosition, Range::positive());
    o.atolVelocity = m->optionalDouble("atol_velocity_mps", o.atolVelocity, Range::positive());
    o.maxSteps = m->optionalInt("max_steps", static_cast<int>(o.maxSteps), 1, 100000000);
    m->finish();
  }
  if (auto m = root.optionalMap("output")) {
    sc.outputCadence = m->optionalDouble("cadence_s", sc.outputCadence, Range{1.0, 1e7, false, false});
    m->finish();
  }
  if (auto m = root.optionalMap("events")) {
    sc.escapeRadius = m->optionalDouble("escape_radius_km", sc.escapeRadius / 1000.0, Range::positive()) * 1000.0;
    sc.escapeOnPositiveEnergy = m->optionalBool("escape_on_positive_energy", true);
    sc.impactRadius = m->optionalChoice("impact_radius", "circumscribing", {"circumscribing", "mean"}) == "mean"
                          ? ImpactRadius::kMean
                          : ImpactRadius::kCircumscribing;
    m->finish();
  }
  root.finish();
  if (sc.controlPeriod > sc.duration) root.fail("control_period_s", "is longer than the run (duration_day)");
  return sc;
}

Scenario loadScenario(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseScenario(text.str(), file, fs::path(file).parent_path().string());
}

}  // namespace srpgnc::app
