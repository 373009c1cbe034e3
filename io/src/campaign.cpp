#include "srpgnc/io/campaign.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "json_out.hpp"
#include "srpgnc/core/units.hpp"
#include "srpgnc/io/epoch_parse.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/input_file.hpp"
#include "srpgnc/io/scenario_keys.hpp"
#include "srpgnc/io/sha256.hpp"
#include "srpgnc/io/run_outputs.hpp"
#include "srpgnc/version.hpp"

namespace srpgnc::io {

namespace fs = std::filesystem;

namespace {

//! The admissible file values of a scenario key a dispersion draws (srpgnc/io/scenario_keys.hpp).
Range rangeOf(std::string_view path) { return *scenarioKey(path).range; }

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

YAML::Node vec(const Vec3& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.SetStyle(YAML::EmitterStyle::Flow);
  for (int k = 0; k < 3; ++k) n.push_back(num(v(k)));
  return n;
}

std::string absolute(const std::string& dir, const std::string& path) {
  const fs::path p(path);
  return fs::absolute(p.is_absolute() ? p : fs::path(dir) / p).lexically_normal().string();
}

//! Make the file keys of a scenario-like document absolute (so a case runs from anywhere): every
//! key of kind "path" in the key table, and those of `gravity` again inside `truth.gravity`.
void absolutePaths(YAML::Node doc, const std::string& dir) {
  const auto fix = [&](const std::string& path) {
    YAML::Node n;
    n.reset(doc);
    std::size_t from = 0;
    for (;;) {
      if (!n.IsMap()) return;
      const std::size_t dot = path.find('.', from);
      const std::string key = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
      if (!n[key]) return;
      if (dot == std::string::npos) {
        if (n[key].IsScalar()) n[key] = absolute(dir, n[key].Scalar());
        return;
      }
      n.reset(n[key]);  // rebinds (operator= would overwrite the node n refers to)
      from = dot + 1;
    }
  };
  for (const KeySpec& k : scenarioKeys()) {
    if (k.unit != "path") continue;
    fix(std::string(k.path));
    if (k.path.rfind("gravity.", 0) == 0) fix("truth." + std::string(k.path));
  }
}

std::optional<Distribution> readDistribution(YamlMap& parent, const std::string& key, const Range& range,
                                             double defaultMean) {
  if (!parent.has(key)) return std::nullopt;
  std::optional<YamlMap> m = parent.optionalMap(key);
  Distribution d;
  const std::string kind = m->requireChoice("distribution", {"fixed", "normal", "uniform"});
  if (kind == "fixed") {
    d.kind = Distribution::Kind::kFixed;
    d.value = m->requireDouble("value", range);
  } else if (kind == "normal") {
    d.kind = Distribution::Kind::kNormal;
    d.value = m->optionalDouble("mean", defaultMean, range);
    // A sigma wider than the admissible interval draws mostly invalid cases: bounded by its width.
    const double width = range.hi - range.lo;
    d.sigma = m->requireDouble("sigma", Range::closed(0.0, std::isfinite(width) ? width : 1e6));
  } else {
    d.kind = Distribution::Kind::kUniform;
    d.lo = m->requireDouble("lo", range);
    d.hi = m->requireDouble("hi", range);
    if (!(d.hi >= d.lo)) m->fail("hi", "must be >= lo");
  }
  m->finish();
  return d;
}

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

//! A path as one word of the journal header (NAME=DIGEST words): blanks and '=' escaped.
std::string digestName(const std::string& path) {
  std::string out;
  for (const char ch : path) {
    if (ch == '%' || ch == '=' || static_cast<unsigned char>(ch) <= 0x20) {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned char>(ch));
      out += hex;
    } else {
      out += ch;
    }
  }
  return out;
}

}  // namespace

// --- Draws -----------------------------------------------------------------------------------

CaseRng::CaseRng(std::uint64_t seed, long index) noexcept
    : state_(seed * 0x9E3779B97F4A7C15ULL ^ (static_cast<std::uint64_t>(index) + 0xD1B54A32D192ED03ULL)) {
  for (int k = 0; k < 4; ++k) (void)next();
}

std::uint64_t CaseRng::next() noexcept {  // splitmix64
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double CaseRng::uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double CaseRng::normal() noexcept {
  const double u1 = uniform() + 0x1.0p-54;  // in (0, 1): log is finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

Vec3 CaseRng::isotropic() noexcept {
  const double z = 2.0 * uniform() - 1.0, phi = kTwoPi * uniform();  // Archimedes: z uniform
  const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {rho * std::cos(phi), rho * std::sin(phi), z};
}

double Distribution::draw(CaseRng& rng) const noexcept {
  switch (kind) {
    case Kind::kFixed:
      return value;
    case Kind::kNormal:
      return value + sigma * rng.normal();
    case Kind::kUniform:
      return lo + (hi - lo) * rng.uniform();
  }
  return value;
}

// --- The campaign file ------------------------------------------------------------------------

CampaignSpec loadCampaign(const std::string& file) {
  CampaignSpec c;
  c.yamlText = readInputFile(file, kMaxYamlBytes);
  YamlMap root = YamlMap::loadString(c.yamlText, file);
  const std::string dir = fs::path(file).parent_path().string();
  c.file = file;
  c.name = requireOutputName(root);
  // The base scenario: a file (relative to the campaign file) or an inline map. The documents as
  // parsed keep their positions (a clone does not): errors of the merged scenario are reported
  // where the value was written.
  std::string baseDir = dir;
  YAML::Node baseDocument, overridesDocument;
  std::string baseText;  //!< the base file's bytes as read (parsed and digested once)
  if (root.has("base") && root.node()["base"].IsMap()) {
    c.baseFile = file + " (base)";
    c.baseTree = YAML::Clone(root.node()["base"]);
    (void)root.optionalMap("base");  // known key
  } else {
    c.baseFile = absolute(dir, root.requireString("base"));
    if (const std::string problem = inputFileProblem(c.baseFile); !problem.empty()) {
      root.fail("base", "names a file that " + problem + " (" + c.baseFile + ")");
    }
    baseText = readInputFile(c.baseFile, kMaxYamlBytes);
    baseDocument = YamlMap::loadString(baseText, c.baseFile).node();
    c.baseTree = YAML::Clone(baseDocument);
    baseDir = fs::path(c.baseFile).parent_path().string();
  }
  absolutePaths(c.baseTree, baseDir);
  // Overrides: maps merged into the base (e.g. the controller variant), scalars replaced.
  if (root.has("overrides")) {
    std::optional<YamlMap> o = root.optionalMap("overrides");
    std::function<void(YAML::Node, const YAML::Node&)> merge = [&](YAML::Node into, const YAML::Node& from) {
      for (const auto& entry : from) {
        const std::string key = entry.first.Scalar();
        if (entry.second.IsMap() && into[key] && into[key].IsMap()) {
          merge(into[key], entry.second);
        } else {
          into[key] = YAML::Clone(entry.second);
        }
      }
    };
    overridesDocument = o->node();
    YAML::Node overrides = YAML::Clone(o->node());
    absolutePaths(overrides, dir);
    merge(c.baseTree, overrides);
  }
  try {
    c.nominal = buildScenario(YamlMap::fromNode(YAML::Clone(c.baseTree), c.baseFile), baseDir);
  } catch (const InputError& ex) {
    // A bad value of a key: in the overrides when they set it (the campaign file's line), else in
    // the base (its own file and line; an inline base is the campaign file's).
    if (ex.keyPath().empty()) throw;
    if (const std::string at = positionOfKey(overridesDocument, ex.keyPath()); !at.empty()) {
      throw InputError(file + ":" + at + " key 'overrides." + ex.keyPath() + "': " + ex.detail(), ex.keyPath(),
                       ex.detail());
    }
    const bool inlineBase = !baseDocument.IsDefined() || baseDocument.IsNull();
    const YAML::Node& base = inlineBase ? root.node()["base"] : baseDocument;
    if (const std::string at = positionOfKey(base, ex.keyPath()); !at.empty()) {
      throw InputError((inlineBase ? file : c.baseFile) + ":" + at + " key '" + (inlineBase ? "base." : "") +
                           ex.keyPath() + "': " + ex.detail(),
                       ex.keyPath(), ex.detail());
    }
    throw;
  }
  c.inputDigests = {{"version", sha256Hex(kVersionString)}, {"campaign", sha256Hex(c.yamlText)}};
  if (!baseText.empty()) c.inputDigests.emplace_back("base", sha256Hex(baseText));
  c.cases = root.requireInt("cases", 1, 10000000);
  if (!root.has("seed")) (void)root.requireString("seed");  // names the missing key
  c.seed = root.optionalUint64("seed", 0);
  c.keep = root.optionalEnum("keep_trajectories", KeepTrajectories::kNone, kKeepTrajectoriesNames);
  const srp::OpticalSrpParams& srpNominal = c.nominal.config.truth.srpParams;
  if (auto d = root.optionalMap("dispersions")) {
    if (auto m = d->optionalMap("insertion")) {
      c.dvMagnitude_mmps = readDistribution(*m, "dv_magnitude_mmps", Range::closed(0.0, 1e4), 0.0);
      c.dvDirection = m->optionalChoice("direction", "isotropic", {"isotropic", "per_axis"}) == "per_axis"
                          ? CampaignSpec::Direction::kPerAxis
                          : CampaignSpec::Direction::kIsotropic;
      if (c.dvDirection == CampaignSpec::Direction::kPerAxis) {
        const std::vector<double> s = m->requireVector("dv_sigma_mmps", 3, Range::closed(0.0, 1e4));
        c.dvAxisSigma_mmps = Vec3(s[0], s[1], s[2]);
        if (c.dvMagnitude_mmps)
          m->fail("dv_magnitude_mmps", "does not apply to direction: per_axis (give dv_sigma_mmps)");
      } else if (!c.dvMagnitude_mmps) {
        m->fail("direction", "isotropic needs dv_magnitude_mmps");
      }
      c.positionSigma_m = m->optionalDouble("position_sigma_m", 0.0, Range::closed(0.0, 1e5));
      m->finish();
    }
    if (auto m = d->optionalMap("truth")) {
      c.sigmaScale = readDistribution(*m, "sigma_scale", Range::closed(0.0, 100.0), 1.0);
      c.rho = readDistribution(*m, "rho", rangeOf("truth.rho"), srpNominal.rho);
      c.s = readDistribution(*m, "s", rangeOf("truth.s"), srpNominal.s);
      c.epsFront = readDistribution(*m, "eps_front", rangeOf("truth.eps_front"), srpNominal.epsFront);
      c.epsBack = readDistribution(*m, "eps_back", rangeOf("truth.eps_back"), srpNominal.epsBack);
      c.muScale = readDistribution(*m, "mu_scale", Range::closed(0.01, 100.0), 1.0);
      c.c20Scale = readDistribution(*m, "c20_scale", rangeOf("truth.c20_scale"), 1.0);
      c.c22Scale = readDistribution(*m, "c22_scale", rangeOf("truth.c22_scale"), 1.0);
      if (m->has("gravity")) {
        c.truthGravity = YAML::Clone(m->node()["gravity"]);
        YAML::Node wrapper;
        wrapper["gravity"] = c.truthGravity;
        absolutePaths(wrapper, dir);
        (void)m->optionalMap("gravity");  // checked when each case is built
      }
      m->finish();
    }
    if (auto m = d->optionalMap("navigation")) {
      c.navPositionSigma_m = m->optionalDouble("position_sigma_m", 0.0, rangeOf("errors.navigation_position_sigma_m"));
      c.navVelocitySigma_mps =
          m->optionalDouble("velocity_sigma_mps", 0.0, rangeOf("errors.navigation_velocity_sigma_mps"));
      c.navPositionBiasSigma_m = m->optionalDouble("position_bias_sigma_m", 0.0, Range::closed(0.0, 1e4));
      c.navVelocityBiasSigma_mps = m->optionalDouble("velocity_bias_sigma_mps", 0.0, Range::closed(0.0, 10.0));
      m->finish();
    }
    if (auto m = d->optionalMap("pointing")) {
      c.pointingSigma_deg = m->optionalDouble("sigma_deg", 0.0, Range::closed(0.0, 30.0));
      c.pointingBiasSigma_deg = m->optionalDouble("bias_sigma_deg", 0.0, Range::closed(0.0, 30.0));
      m->finish();
    }
    if (auto m = d->optionalMap("navigation_filter")) {
      if (!c.nominal.config.navigation.enabled)
        d->fail("navigation_filter", "needs a `navigation` block in the base scenario");
      for (const auto& entry : m->node()) {
        const std::string key = entry.first.Scalar();
        const KeySpec* spec = nullptr;
        for (const KeySpec& k : scenarioKeys())
          if (k.path == "navigation." + key) spec = &k;
        if (spec == nullptr || !spec->range || spec->unit == "list" || key.find("_ach_") != std::string::npos)
          m->fail(key, "is not a number key of `navigation` (scenarios/README.md)");
        const YAML::Node base = c.baseTree["navigation"][key];
        const double nominal = base && base.IsScalar() ? base.as<double>() : spec->fallback.value_or(0.0);
        c.navigationFilter.emplace_back(key, *readDistribution(*m, key, *spec->range, nominal));
      }
      m->finish();
    }
    c.epochOffset_day = readDistribution(*d, "epoch_offset_day", Range::closed(-3650.0, 3650.0), 0.0);
    c.controlPeriod_s =
        readDistribution(*d, "control_period_s", rangeOf("control_period_s"), c.nominal.config.controlPeriod);
    d->finish();
  }
  root.finish();
  // Case 0 must build: the dispersions' keys are checked once, with the file named. Every file
  // it reads (body, fields, shapes of the knowledge, the truth and the navigation) is digested
  // for --resume: every case reads the same files.
  ScenarioFiles read;
  try {
    (void)buildScenario(YamlMap::fromNode(drawCase(c, 0).scenario, file + " (case 0)"), baseDir, &read);
  } catch (const InputError& ex) {
    throw InputError(std::string(ex.what()) + " [the dispersions of " + file + " make an invalid scenario]");
  }
  for (const std::string& path : read.paths())
    c.inputDigests.emplace_back("file:" + digestName(path), sha256OfFile(path));
  return c;
}

std::vector<std::string> drawColumns(const CampaignSpec& c) {
  std::vector<std::string> cols;
  if (c.dvMagnitude_mmps || c.dvDirection == CampaignSpec::Direction::kPerAxis) {
    for (const char* n : {"dv_x_mmps", "dv_y_mmps", "dv_z_mmps", "dv_mmps", "dv_azimuth_deg", "dv_elevation_deg"})
      cols.emplace_back(n);
  }
  if (c.positionSigma_m > 0.0) {
    for (const char* n : {"dr_x_m", "dr_y_m", "dr_z_m"}) cols.emplace_back(n);
  }
  if (c.sigmaScale) cols.emplace_back("truth_sigma_m2_per_kg");
  if (c.rho) cols.emplace_back("truth_rho");
  if (c.s) cols.emplace_back("truth_s");
  if (c.epsFront) cols.emplace_back("truth_eps_front");
  if (c.epsBack) cols.emplace_back("truth_eps_back");
  if (c.muScale) cols.emplace_back("truth_mu_m3ps2");
  if (c.c20Scale) cols.emplace_back("truth_c20_scale");
  if (c.c22Scale) cols.emplace_back("truth_c22_scale");
  if (c.navPositionBiasSigma_m > 0.0) {
    for (const char* n : {"nav_bias_x_m", "nav_bias_y_m", "nav_bias_z_m"}) cols.emplace_back(n);
  }
  if (c.navVelocityBiasSigma_mps > 0.0) {
    for (const char* n : {"nav_bias_vx_mps", "nav_bias_vy_mps", "nav_bias_vz_mps"}) cols.emplace_back(n);
  }
  if (c.pointingBiasSigma_deg > 0.0) {
    for (const char* n : {"pointing_bias_x_deg", "pointing_bias_y_deg", "pointing_bias_z_deg"}) cols.emplace_back(n);
  }
  if (c.epochOffset_day) cols.emplace_back("epoch_offset_s");
  if (c.controlPeriod_s) cols.emplace_back("control_period_s");
  for (const auto& [key, d] : c.navigationFilter) cols.emplace_back("navigation_" + key);
  return cols;
}

CaseDraws drawCase(const CampaignSpec& c, long k) {
  CaseDraws out;
  YAML::Node doc;
  YAML::Node truthGravity;
  {
    // yaml-cpp nodes share memory: copy the campaign's trees one thread at a time.
    static std::mutex cloneLock;
    const std::lock_guard<std::mutex> guard(cloneLock);
    doc = YAML::Clone(c.baseTree);
    if (c.truthGravity.IsMap()) truthGravity = YAML::Clone(c.truthGravity);
  }
  doc["name"] = c.name + "_case_" + std::to_string(k);
  doc["description"] = "case " + std::to_string(k) + " of campaign " + c.name + " (" + c.file + ")";
  const auto put = [&](const std::string& name, double v) { out.values.emplace_back(name, v); };
  const srp::OpticalSrpParams& nominal = c.nominal.config.truth.srpParams;
  // Always draw in the same order, each dispersion from its own calls, so that adding one
  // dispersion to a campaign does not change the others' draws (each uses a sub-stream).
  CaseRng insertion(c.seed ^ 0x1111, k), truth(c.seed ^ 0x2222, k), nav(c.seed ^ 0x3333, k), timing(c.seed ^ 0x4444, k);
  if (c.dvMagnitude_mmps || c.dvDirection == CampaignSpec::Direction::kPerAxis) {
    Vec3 dv;
    if (c.dvDirection == CampaignSpec::Direction::kPerAxis) {
      dv = Vec3(c.dvAxisSigma_mmps.x() * insertion.normal(), c.dvAxisSigma_mmps.y() * insertion.normal(),
                c.dvAxisSigma_mmps.z() * insertion.normal());
    } else {
      const double magnitude = c.dvMagnitude_mmps->draw(insertion);
      dv = magnitude * insertion.isotropic();
    }
    doc["initial_state"]["dv_ach_mps"] = vec(mmpsToMps(1.0) * dv);
    put("dv_x_mmps", dv.x());
    put("dv_y_mmps", dv.y());
    put("dv_z_mmps", dv.z());
    put("dv_mmps", dv.norm());
    put("dv_azimuth_deg", radToDeg(std::atan2(dv.y(), dv.x())));
    put("dv_elevation_deg", dv.norm() > 0.0 ? radToDeg(std::asin(std::clamp(dv.z() / dv.norm(), -1.0, 1.0))) : 0.0);
  }
  // A per-axis normal vector of the case: written into `node`, and as three columns
  // PREFIX{x,y,z}SUFFIX.
  const auto vectorValue = [&](CaseRng& rng, double sigma, YAML::Node node, const std::string& prefix,
                               const std::string& suffix) {
    const Vec3 v = sigma * Vec3(rng.normal(), rng.normal(), rng.normal());
    node = vec(v);
    put(prefix + "x" + suffix, v.x());
    put(prefix + "y" + suffix, v.y());
    put(prefix + "z" + suffix, v.z());
  };
  if (c.positionSigma_m > 0.0) vectorValue(insertion, c.positionSigma_m, doc["initial_state"]["dr_ach_m"], "dr_", "_m");
  YAML::Node t = doc["truth"];
  const auto truthValue = [&](const std::optional<Distribution>& d, const char* key, const char* column, double scale,
                              bool fraction) {
    if (!d) return;
    double v = d->draw(truth) * scale;
    if (fraction) v = clamp01(v);
    t[key] = num(v);
    put(column, v);
  };
  truthValue(c.sigmaScale, "sigma_m2_per_kg", "truth_sigma_m2_per_kg", nominal.sigma, false);
  truthValue(c.rho, "rho", "truth_rho", 1.0, true);
  truthValue(c.s, "s", "truth_s", 1.0, true);
  truthValue(c.epsFront, "eps_front", "truth_eps_front", 1.0, true);
  truthValue(c.epsBack, "eps_back", "truth_eps_back", 1.0, true);
  truthValue(c.muScale, "mu_m3_per_s2", "truth_mu_m3ps2", c.nominal.body.mu, false);
  truthValue(c.c20Scale, "c20_scale", "truth_c20_scale", 1.0, false);
  truthValue(c.c22Scale, "c22_scale", "truth_c22_scale", 1.0, false);
  // A default YAML::Node is "defined" (null): only a dispersion's gravity map replaces the
  // scenario's own truth.gravity.
  if (c.truthGravity.IsMap()) t["gravity"] = truthGravity;
  if (t.size() == 0) doc.remove("truth");
  if (c.navPositionSigma_m > 0.0 || c.navVelocitySigma_mps > 0.0 || c.navPositionBiasSigma_m > 0.0 ||
      c.navVelocityBiasSigma_mps > 0.0 || c.pointingSigma_deg > 0.0 || c.pointingBiasSigma_deg > 0.0) {
    YAML::Node e = doc["errors"];
    e["seed"] = std::to_string(nav.next() >> 11);  // < 2^53: exact as a YAML number
    if (c.navPositionSigma_m > 0.0) e["navigation_position_sigma_m"] = num(c.navPositionSigma_m);
    if (c.navVelocitySigma_mps > 0.0) e["navigation_velocity_sigma_mps"] = num(c.navVelocitySigma_mps);
    if (c.navPositionBiasSigma_m > 0.0)
      vectorValue(nav, c.navPositionBiasSigma_m, e["navigation_position_bias_m"], "nav_bias_", "_m");
    if (c.navVelocityBiasSigma_mps > 0.0) {
      vectorValue(nav, c.navVelocityBiasSigma_mps, e["navigation_velocity_bias_mps"], "nav_bias_v", "_mps");
    }
    if (c.pointingSigma_deg > 0.0) e["pointing_sigma_deg"] = num(c.pointingSigma_deg);
    if (c.pointingBiasSigma_deg > 0.0)
      vectorValue(nav, c.pointingBiasSigma_deg, e["pointing_bias_deg"], "pointing_bias_", "_deg");
  }
  if (c.epochOffset_day) {
    const double offset = std::round(daysToSeconds(c.epochOffset_day->draw(timing)));  // whole seconds: exact in text
    doc["epoch"] = formatEpoch(c.nominal.config.epoch.plusSeconds(offset));
    put("epoch_offset_s", offset);
  }
  if (c.controlPeriod_s) {
    const double period = std::clamp(c.controlPeriod_s->draw(timing), 1.0, 86400.0);
    doc["control_period_s"] = num(period);
    put("control_period_s", period);
  }
  if (c.nominal.config.navigation.enabled) {
    CaseRng filter(c.seed ^ 0x5555, k);
    YAML::Node n = doc["navigation"];
    n["seed"] = std::to_string(filter.next() >> 11);  // < 2^53: exact as a YAML number
    for (const auto& [key, d] : c.navigationFilter) {
      const KeySpec& spec = scenarioKey("navigation." + key);
      // Clamped into the range, inside an open end (the bound itself is not a valid value).
      const Range& r = *spec.range;
      const double lo = r.loOpen ? std::nextafter(r.lo, r.hi) : r.lo, hi = r.hiOpen ? std::nextafter(r.hi, r.lo) : r.hi;
      double v = std::clamp(d.draw(filter), lo, hi);
      if (spec.doc.find("an integer") != std::string_view::npos) v = std::round(v);
      n[key] = num(v);
      put("navigation_" + key, v);
    }
  }
  out.scenario = doc;
  return out;
}

std::string caseScenarioText(const CampaignSpec& c, long k) {
  YAML::Emitter emitter;
  emitter << drawCase(c, k).scenario;
  return "# Case " + std::to_string(k) + " of campaign '" + c.name + "' (" + c.file + "), written by srpgnc " +
         kVersionString + ".\n# `srpgnc run` of this file reproduces the case exactly.\n" + emitter.c_str() + "\n";
}

// --- Running a case ---------------------------------------------------------------------------

CaseResult runCase(const CampaignSpec& c, long k, ScenarioFiles& files, const std::string& trajectoryPath) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult r;
  r.k = k;
  try {
    CaseDraws draws = drawCase(c, k);
    for (const auto& [name, v] : draws.values) r.draws.push_back(v);
    Scenario sc = buildScenario(YamlMap::fromNode(draws.scenario, c.file + " (case " + std::to_string(k) + ")"),
                                fs::path(c.file).parent_path().string(), &files);
    sc.config.keepSamples = false;
    sim::SimResult res;
    if (!trajectoryPath.empty()) {
      TrajectoryCsvWriter writer(trajectoryPath, sc.config.navigation.enabled);
      res = sim::simulate(sc.config, writer);
      writer.close();
    } else {
      res = sim::simulate(sc.config);
    }
    const auto has = [&](sim::EventKind kind) {
      return std::any_of(res.events.begin(), res.events.end(), [kind](const sim::Event& e) { return e.kind == kind; });
    };
    if (res.failed()) {
      r.outcome = CaseOutcome::kNumericalFailure;
      r.message = res.failureMessage();
    } else if (has(sim::EventKind::kImpact)) {
      r.outcome = CaseOutcome::kImpact;
    } else if (has(sim::EventKind::kEscapeEnergy) || has(sim::EventKind::kEscapeRadius)) {
      r.outcome = CaseOutcome::kEscape;
    } else if (res.convergence.converged) {
      r.outcome = CaseOutcome::kConverged;
    } else {
      r.outcome = CaseOutcome::kBoundNotConverged;
    }
    if (res.convergence.converged) r.tConverged_day = secondsToDays(res.convergence.tConverged);
    if (res.convergence.finalMeanAvailable) r.finalMeanErrors = res.convergence.finalMeanErrors;
    r.rMin = res.rMin;
    r.rMax = res.rMax;
    r.alphaAtLimit = res.control.fraction(res.control.alphaAtLimit);
    r.timeInShadow_day = secondsToDays(res.timeInShadow);
    r.starkMargin = res.starkMarginInitial;
  } catch (const OutputError&) {
    throw;  // the case's trajectory could not be written: the campaign's fault, not the case's outcome
  } catch (const InputError& ex) {  // the drawn values make a scenario the reader refuses
    r.outcome = CaseOutcome::kInvalidDraw;
    r.message = ex.what();
    r.draws.resize(drawColumns(c).size(), std::nan(""));
  } catch (const std::exception& ex) {  // a case never stops the campaign
    r.outcome = CaseOutcome::kNumericalFailure;
    r.message = ex.what();
    r.draws.resize(drawColumns(c).size(), std::nan(""));
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

// --- Outputs ----------------------------------------------------------------------------------

namespace {
// clang-format off
const std::array kCaseColumns = {
    CaseColumn{"t_converged_day", "day", "start of the convergence window (docs/design.md §7); empty when not converged", [](const CaseResult& r) { return r.tConverged_day >= 0.0 ? r.tConverged_day : std::nan(""); }},
    CaseColumn{"final_da_m", "m", "final one-orbit mean error of a about the reference origin", [](const CaseResult& r) { return r.finalMeanErrors(0); }},
    CaseColumn{"final_de", "-", "the same for e", [](const CaseResult& r) { return r.finalMeanErrors(1); }},
    CaseColumn{"final_di_rad", "rad", "the same for i", [](const CaseResult& r) { return r.finalMeanErrors(2); }},
    CaseColumn{"final_domega_rad", "rad", "the same for omega", [](const CaseResult& r) { return r.finalMeanErrors(3); }},
    CaseColumn{"final_draan_rad", "rad", "the same for the node", [](const CaseResult& r) { return r.finalMeanErrors(4); }},
    CaseColumn{"r_min_m", "m", "smallest distance from the centre", [](const CaseResult& r) { return r.rMin; }},
    CaseColumn{"r_max_m", "m", "largest distance from the centre", [](const CaseResult& r) { return r.rMax; }},
    CaseColumn{"alpha_at_limit_fraction", "-", "fraction of control updates with the pitch at alpha_max", [](const CaseResult& r) { return r.alphaAtLimit; }},
    CaseColumn{"time_in_shadow_day", "day", "time with part of the solar disc hidden by the body (`truth.shadow`; 0 without a shadow model)", [](const CaseResult& r) { return r.timeInShadow_day; }},
    CaseColumn{"stark_margin_m2ps2", "m^2/s^2", "E* - E of the insertion state in the Stark model (docs/capture.md): < 0, energy it must lose to be confined; -1: no energy confines it", [](const CaseResult& r) { return r.starkMargin; }},
    CaseColumn{"wall_s", "s", "the case's wall time (the one column that differs between identical runs)", [](const CaseResult& r) { return r.wall; }, 4},
};
// clang-format on
}  // namespace

std::span<const CaseColumn> caseNumberColumns() noexcept { return kCaseColumns; }

std::string caseColumnsMarkdown() {
  std::string out = "| column | unit | meaning |\n| --- | --- | --- |\n";
  out += "| `case` | - | the case number K (its draws depend on the seed and K only) |\n";
  out +=
      "| the drawn values | their keys' units | one named column per dispersed value (for insertion errors also the "
      "magnitude and the ACH azimuth/elevation) |\n";
  out +=
      "| `outcome` | - | `converged`, `bound_not_converged`, `escape`, `impact`, `numerical_failure`, `invalid_draw` "
      "(the draws made a scenario the reader refuses; the message names the key and value) |\n";
  for (const CaseColumn& c : kCaseColumns) {
    out += "| `" + std::string(c.name) + "` | " + std::string(c.unit) + " | " + std::string(c.meaning) + " |\n";
  }
  return out + "| `message` | - | the failure, quoted |\n";
}

std::string casesHeader(const CampaignSpec& c) {
  std::string h = "case";
  for (const std::string& col : drawColumns(c)) h += "," + col;
  h += ",outcome";
  for (const CaseColumn& col : kCaseColumns) h += "," + std::string(col.name);
  return h + ",message\n";
}

std::string caseRow(const CaseResult& r) {
  const auto cell = [](double v) { return std::isfinite(v) ? num(v) : std::string(); };
  std::string row = std::to_string(r.k);
  for (double v : r.draws) row += "," + cell(v);
  row += std::string(",") + nameOf(kCaseOutcomeNames, r.outcome);
  for (const CaseColumn& col : kCaseColumns) {
    const double v = col.value(r);
    if (col.decimals >= 0 && std::isfinite(v)) {
      char fixed[32];
      std::snprintf(fixed, sizeof fixed, "%.*f", col.decimals, v);
      row += std::string(",") + fixed;
    } else {
      row += "," + cell(v);
    }
  }
  row += ",";
  // The message as one CSV field: quoted, inner quotes doubled, control characters dropped.
  if (!r.message.empty()) {
    std::string m = "\"";
    for (char ch : r.message) {
      if (ch == '"')
        m += "\"\"";
      else if (static_cast<unsigned char>(ch) >= 0x20)
        m += ch;
    }
    row += m + "\"";
  }
  return row + "\n";
}

bool parseCaseRow(const std::string& line, std::size_t draws, long& k) {
  // A complete row ends with a newline (read by getline) and has at least the fixed columns.
  const std::size_t commas = static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
  if (commas < draws + 12) return false;
  try {
    std::size_t used = 0;
    k = std::stol(line, &used);
    return used > 0 && line[used] == ',';
  } catch (const std::exception&) {
    return false;
  }
}

namespace {
constexpr std::size_t kRowDigestHex = 16;    //!< hex digits of SHA-256 kept per journal row (64 bits)
constexpr std::size_t kInputDigestHex = 16;  //!< hex digits of each input's SHA-256 in the journal header
}  // namespace

std::string journalHeader(const CampaignSpec& spec) {
  std::string h = "# srpgnc campaign journal";
  for (const auto& [name, digest] : spec.inputDigests) h += " " + name + "=" + digest.substr(0, kInputDigestHex);
  return h + "\n";
}

std::string journalLine(const std::string& row) { return row + "|" + sha256Hex(row).substr(0, kRowDigestHex) + "\n"; }

std::map<long, std::string> readJournal(const std::string& path, const CampaignSpec& spec,
                                        std::vector<std::string>& damaged) {
  std::map<long, std::string> rows;
  std::error_code ec;
  if (!fs::exists(path, ec)) return rows;
  std::istringstream in(readInputFile(path, kMaxJournalBytes));
  std::string line;
  std::getline(in, line);
  const std::string expected = journalHeader(spec);
  if (line.rfind("# srpgnc campaign journal", 0) != 0) {
    throw InputError(path +
                     ":1: the journal has no header (an empty file, or not a campaign journal): run without "
                     "--resume to start afresh");
  }
  if (line + "\n" != expected) {
    // Name each input whose digest differs (or the line when it is no journal header at all).
    std::string changed;
    std::istringstream words(line);
    std::map<std::string, std::string> found;
    for (std::string w; words >> w;) {
      if (const std::size_t eq = w.find('='); eq != std::string::npos) found[w.substr(0, eq)] = w.substr(eq + 1);
    }
    for (const auto& [name, digest] : spec.inputDigests) {
      if (found[name] != digest.substr(0, kInputDigestHex)) changed += (changed.empty() ? "" : ", ") + name;
    }
    throw InputError(
        path + ":1: the journal was written for other inputs (changed: " + (changed.empty() ? "the header" : changed) +
        "); its cases would not be this campaign's: run without --resume to start afresh");
  }
  std::getline(in, line);  // the cases.csv header
  const std::size_t draws = drawColumns(spec).size();
  std::size_t lineNo = 2;
  while (std::getline(in, line)) {
    ++lineNo;
    const bool complete = !in.eof();  // a line cut by a kill has no newline
    const std::size_t bar = line.rfind('|');
    long k = -1;
    const bool intact = complete && bar != std::string::npos && line.size() - bar - 1 == kRowDigestHex &&
                        sha256Hex(line.substr(0, bar)).substr(0, kRowDigestHex) == line.substr(bar + 1);
    if (!intact || !parseCaseRow(line.substr(0, bar), draws, k) || k < 0 || k >= spec.cases) {
      if (!line.empty())
        damaged.push_back(path + ":" + std::to_string(lineNo) + ": damaged or cut journal line: its case runs again");
      continue;
    }
    rows[k] = line.substr(0, bar);
  }
  return rows;
}

void wilsonInterval(long k, long n, double& lo, double& hi) noexcept {
  if (n <= 0) {
    lo = 0.0;
    hi = 1.0;
    return;
  }
  constexpr double z = 1.959963984540054;  // 97.5 % normal quantile
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn;
  const double denom = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn));
  lo = std::max(0.0, centre - half);
  hi = std::min(1.0, centre + half);
}

std::string campaignJson(const CampaignSpec& c, const std::vector<CaseResult>& results, double wallSeconds,
                         int workers) {
  std::map<CaseOutcome, long> counts;
  std::vector<double> times;
  for (const CaseResult& r : results) {
    ++counts[r.outcome];
    if (r.tConverged_day >= 0.0) times.push_back(r.tConverged_day);
  }
  std::sort(times.begin(), times.end());
  const long n = static_cast<long>(results.size());
  Json outcomes = Json::object();
  for (const auto& entry : kCaseOutcomeNames) {
    const long k = counts.count(entry.value) != 0 ? counts[entry.value] : 0;
    double lo = 0.0, hi = 0.0;
    wilsonInterval(k, n, lo, hi);
    outcomes[entry.name] = {{"count", k},
                            {"fraction", n > 0 ? static_cast<double>(k) / static_cast<double>(n) : 0.0},
                            {"wilson95", {lo, hi}}};
  }
  Json quantiles = nullptr;  // no case converged
  if (!times.empty()) {
    const auto q = [&](double p) {
      const double x = p * static_cast<double>(times.size() - 1);
      const std::size_t i = static_cast<std::size_t>(std::floor(x));
      const double f = x - static_cast<double>(i);
      return i + 1 < times.size() ? times[i] * (1.0 - f) + times[i + 1] * f : times[i];
    };
    quantiles = {{"p05", q(0.05)}, {"p25", q(0.25)}, {"median", q(0.5)},
                 {"p75", q(0.75)}, {"p95", q(0.95)}, {"max", times.back()}};
  }
  Json j;
  j["campaign"] = c.name;
  j["campaign_file"] = c.file;
  j["base"] = c.baseFile;
  j["srpgnc_version"] = kVersionString;
  j["cases"] = n;
  j["seed"] = c.seed;
  j["outcomes"] = outcomes;
  j["t_converged_day_quantiles"] = quantiles;
  j["campaign_yaml"] = c.yamlText;  // the bytes the cases were built from, not the file as it is now
  j["campaign_sha256"] = sha256Hex(c.yamlText);
  j["workers"] = workers;
  j["wall_s"] = wallSeconds;
  j["cases_per_s"] = wallSeconds > 0.0 ? static_cast<double>(n) / wallSeconds : 0.0;
  return dumpJson(j);
}

}  // namespace srpgnc::io
