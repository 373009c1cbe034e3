// Oracle: the key table (srpgnc/io/scenario_keys.hpp) is what the reader reads with. Every
// number of the table, written out of its range into the S2 scenario (in the context where the
// key applies), is refused with the table's range in the message; every default of the table is
// the default of the struct member it sets; every key of the shipped scenarios is in the table;
// and the key reference of scenarios/README.md is the table's rendering.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/core/capacity.hpp"
#include "srpgnc/io/campaign.hpp"
#include "srpgnc/io/run_outputs.hpp"
#include "srpgnc/io/scenario_keys.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "srpgnc/sim/sim_config.hpp"
#include "io_test_support.hpp"
#include "test_meshes.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::io;

namespace {

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> split(std::string_view path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot = path.find('.'); dot != std::string_view::npos; dot = path.find('.', start)) {
    parts.emplace_back(path.substr(start, dot - start));
    start = dot + 1;
  }
  parts.emplace_back(path.substr(start));
  return parts;
}

//! The S2 tree with the context in which `path` applies (a block that is absent by default, the
//! controller or initial-state type the key belongs to).
YAML::Node contextFor(const std::string& path) {
  YAML::Node root = YAML::Load(readText(test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml"));
  if (path.rfind("reference.", 0) == 0 && path != "reference.a_km") {
    // Element keys through an initial orbit of type elements (they do not apply to a frozen design).
    YAML::Node orbit =
        YAML::Load("{type: elements, a_km: 2.0, e: 0.07, i_deg: 90, omega_deg: -90, raan_deg: 90, f_deg: 0}");
    root["initial_state"] = YAML::Load("{type: elements}");
    root["initial_state"]["orbit"] = orbit;
  }
  if (path == "controller.k")
    root["controller"] = YAML::Load("{type: constant, element_origin: centre, k: [1, 1, 1, 1, 1]}");
  if (path.rfind("controller.deadband.", 0) == 0) root["controller"]["deadband"] = YAML::Load("{a_m: 50, e: 0.01}");
  if (path == "spacecraft.area_m2" || path == "spacecraft.mass_kg") {
    root["spacecraft"].remove("sigma_m2_per_kg");
    root["spacecraft"]["area_m2"] = 74.0;
    root["spacecraft"]["mass_kg"] = 5476.0;
  }
  if (path.rfind("truth.facets.", 0) == 0 || path == "truth.mass_kg") {
    root["truth"] = YAML::Load(
        "{mass_kg: 10, facets: [{area_m2: 1, normal: [0, 0, 1], rho: 0.5, s: 0.5, eps_front: 0.5, eps_back: 0.5}]}");
  }
  if (path == "truth.shadow_radius_m") root["truth"] = YAML::Load("{shadow: sphere}");
  if (path == "truth.bond_albedo") root["truth"] = YAML::Load("{body_light: point}");
  if (path == "truth.phase_slope_mag_per_deg")
    root["truth"] = YAML::Load("{body_light: point, bond_albedo: 0.016, phase_law: linear}");
  if (path.rfind("navigation.", 0) == 0) {
    root["navigation"] = YAML::Load("{shape_file: ../../data/bennu/101955bennu_nolan2013.tab}");
    if (path == "navigation.gauss_markov_tau_s") root["navigation"]["gauss_markov_sigma_mps2"] = 1e-9;
    if (path.find("initial_") != std::string::npos && path.find("sigma") == std::string::npos)
      root["navigation"]["initial_error"] = "given";
  }
  if (path == "initial_state.r_ach_m" || path == "initial_state.v_ach_mps") {
    root["initial_state"] = YAML::Load("{type: cartesian, r_ach_m: [0, 0, -1900], v_ach_mps: [0, 0.05, 0]}");
  }
  return root;
}

//! A value of `spec` outside its range, in the file's unit.
double outside(const KeySpec& spec) {
  const Range& r = *spec.range;
  if (std::isfinite(r.hi)) return r.hi * 2.0 + 1.0;
  return r.lo - 1.0;
}

const std::set<std::string> kIntegerKeys = {"gravity.degree", "integrator.max_steps", "navigation.landmark_count",
                                            "navigation.gravity_degree", "navigation.max_landmarks_per_image"};

}  // namespace

TEST(ScenarioKeys, EveryNumberOutsideTheTablesRangeIsRefusedWithThatRange) {
  int checked = 0;
  for (const KeySpec& spec : scenarioKeys()) {
    if (!spec.range) continue;
    const std::string path(spec.path);
    YAML::Node root = contextFor(path);
    std::vector<std::string> parts = split(path);
    if (parts[0] == "reference" && path != "reference.a_km") parts = {"initial_state", "orbit", parts[1]};
    // Walk to the parent map (created where absent: truth, errors, integrator, ...); a facet's
    // key is in the first item of the facet list.
    std::vector<YAML::Node> chain = {root};
    if (path.rfind("truth.facets.", 0) == 0) parts = {"truth", "facets", parts.back()};
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      if (parts[k] == "facets") {
        chain.push_back(chain.back()["facets"][0]);
        continue;
      }
      YAML::Node child = chain.back()[parts[k]];
      if (!child.IsMap()) chain.back()[parts[k]] = YAML::Load("{}");
      chain.push_back(chain.back()[parts[k]]);
    }
    const double bad = outside(spec);
    if (spec.unit == "list" || path.find("_ach_") != std::string::npos || path.find("bias") != std::string::npos) {
      const std::size_t n = spec.unit == "list" ? 5 : 3;
      YAML::Node list(YAML::NodeType::Sequence);
      for (std::size_t k = 0; k < n; ++k)
        list.push_back(k == 1 ? bad : (spec.range->contains(0.0) ? 0.0 : spec.range->lo));
      chain.back()[parts.back()] = list;
    } else {
      chain.back()[parts.back()] = bad;
    }
    std::ostringstream text;
    text << root;
    std::string message = "(no error)";
    try {
      (void)parseScenario(text.str(), "keys.yaml", test::paperDir());
    } catch (const InputError& ex) {
      message = ex.what();
    }
    std::string expected = spec.range->describe();
    if (kIntegerKeys.count(path) != 0) {
      expected = "an integer in [" + std::to_string(static_cast<long>(spec.range->lo)) + ", " +
                 std::to_string(static_cast<long>(spec.range->hi)) + "]";
    }
    EXPECT_NE(message.find(std::string(leafKey(spec))), std::string::npos) << path << ": " << message;
    EXPECT_NE(message.find("must be " + expected), std::string::npos) << path << " = " << bad << ": " << message;
    ++checked;
  }
  EXPECT_GE(checked, 50);
  std::printf("%d numeric keys refused outside their table range\n", checked);
}

TEST(ScenarioKeys, TableDefaultsAreTheDefaultsOfTheMembersTheySet) {
  // Oracle: the structs' own default member values (what an absent block leaves in place).
  const control::QlawParams q;
  const sim::IntegratorOptions o;
  const sim::SimConfig c;
  const srp::OpticalSrpParams optics;
  const control::ControllerParams cp;
  const std::map<std::string, double> members = {
      {"controller.wp", q.wp},
      {"controller.stark_rescue_margin_m2ps2", cp.starkRescueMargin},
      {"controller.m", q.m},
      {"controller.n", q.n},
      {"controller.r", q.r},
      {"controller.b", q.b},
      {"controller.rp_min_km", q.rpMin},
      {"controller.penalty_k", q.k},
      {"integrator.rtol", o.rtol},
      {"integrator.atol_position_m", o.atolPosition},
      {"integrator.atol_velocity_mps", o.atolVelocity},
      {"integrator.max_steps", static_cast<double>(o.maxSteps)},
      {"output.cadence_s", c.outputCadence},
      {"events.escape_radius_km", c.events.escapeRadius},
      {"spacecraft.lambertian", optics.lambertian},
      {"errors.navigation_position_sigma_m", c.errors.navPositionSigma},
      {"errors.navigation_velocity_sigma_mps", c.errors.navVelocitySigma},
      {"errors.pointing_sigma_deg", c.errors.pointingSigma},
      {"truth.facets.b_front", srp::Facet{}.bFront},
      {"navigation.landmark_count", c.navigation.landmarkCount},
      {"navigation.landmark_sigma_m", c.navigation.landmarkSigma},
      {"navigation.gravity_degree", c.navigation.gravityDegree},
      {"navigation.image_period_s", c.navigation.camera.imagePeriod},
      {"navigation.half_field_of_view_deg", c.navigation.camera.halfFieldOfView},
      {"navigation.max_landmarks_per_image", c.navigation.camera.maxLandmarksPerImage},
      {"navigation.bearing_sigma_rad", c.navigation.camera.bearingSigma},
      {"navigation.altimeter_period_s", c.navigation.altimeter.period},
      {"navigation.altimeter_sigma_m", c.navigation.altimeter.sigma},
      {"navigation.acceleration_psd_m2ps3", c.navigation.noise.accelerationPsd},
      {"navigation.srp_scale_psd_per_s", c.navigation.noise.srpScalePsd},
      {"navigation.gauss_markov_sigma_mps2", c.navigation.noise.gaussMarkovSigma},
      {"navigation.gauss_markov_tau_s", c.navigation.noise.gaussMarkovTau},
      {"navigation.gate_sigma", c.navigation.gate},
      {"navigation.divergence_position_sigma_m", c.navigation.divergencePositionSigma},
      {"navigation.step_s", c.navigation.maxStep},
      {"navigation.initial_position_sigma_m", c.navigation.initialPositionSigma},
      {"navigation.initial_velocity_sigma_mps", c.navigation.initialVelocitySigma},
      {"navigation.initial_srp_scale_sigma", c.navigation.initialSrpScaleSigma},
      {"navigation.initial_srp_scale", c.navigation.initialSrpScale},
      {"navigation.settle_day", c.navigation.settleTime},
      {"truth.facets.b_back", srp::Facet{}.bBack}};
  for (const auto& [path, member] : members) {
    const KeySpec& spec = scenarioKey(path);
    ASSERT_TRUE(spec.fallback.has_value()) << path;
    EXPECT_EQ(spec.toSi * *spec.fallback, member) << path;
  }
  // Every entry with a fallback is either checked above or has no struct default to match.
  int withFallback = 0;
  for (const KeySpec& spec : scenarioKeys()) withFallback += spec.fallback ? 1 : 0;
  EXPECT_EQ(withFallback,
            static_cast<int>(members.size()) + 6);  // + f_deg, x_offset_m, slew, guard, c20, c22 (0 or 1 by meaning)
}

TEST(ScenarioKeys, EveryMemberIsTheFieldTheSimulationLayerNames) {
  // Oracle: sim::checkRunnable (the core's configure() calls behind it). Each key with a member
  // gets the S2 configuration with that parameter made invalid directly in SimConfig (past the
  // reader's bounds); the ConfigError must name exactly the table's member, which is what maps
  // the error back to the key. Every member of the table is exercised.
  const Scenario sc = parseScenario(test::s2ScenarioText(35.0), "s2.yaml", test::paperDir());
  const test::TestMesh mesh = test::ellipsoid(290.0, 260.0, 230.0, 2);
  auto shape = std::make_shared<ground::PolyhedronModel>();
  ASSERT_EQ(shape->build(mesh.vertices, mesh.faces, 4.0).status, Status::kOk);
  // The navigation of S2 on a test ellipsoid, with one of its parameters broken.
  const auto nav = [shape](std::function<void(sim::NavigationConfig&)> breakIt) {
    return [shape, breakIt](sim::SimConfig& c) {
      c.navigation.enabled = true;
      c.navigation.shape = shape;
      breakIt(c.navigation);
    };
  };
  const std::map<std::string, std::function<void(sim::SimConfig&)>> breakers = {
      {"navigation.landmark_count", nav([](sim::NavigationConfig& n) { n.landmarkCount = 0; })},
      {"navigation.landmark_sigma_m", nav([](sim::NavigationConfig& n) { n.landmarkSigma = -1.0; })},
      {"navigation.gravity_degree", nav([](sim::NavigationConfig& n) { n.gravityDegree = kMaxGravityDegree + 1; })},
      {"navigation.image_period_s", nav([](sim::NavigationConfig& n) { n.camera.imagePeriod = 0.0; })},
      {"navigation.half_field_of_view_deg", nav([](sim::NavigationConfig& n) { n.camera.halfFieldOfView = 2.0; })},
      {"navigation.max_landmarks_per_image", nav([](sim::NavigationConfig& n) { n.camera.maxLandmarksPerImage = 0; })},
      {"navigation.bearing_sigma_rad", nav([](sim::NavigationConfig& n) { n.camera.bearingSigma = 0.0; })},
      {"navigation.altimeter_period_s", nav([](sim::NavigationConfig& n) { n.altimeter.period = -1.0; })},
      {"navigation.altimeter_sigma_m", nav([](sim::NavigationConfig& n) { n.altimeter.sigma = 0.0; })},
      {"navigation.acceleration_psd_m2ps3", nav([](sim::NavigationConfig& n) { n.noise.accelerationPsd = -1.0; })},
      {"navigation.srp_scale_psd_per_s", nav([](sim::NavigationConfig& n) { n.noise.srpScalePsd = -1.0; })},
      {"navigation.gauss_markov_sigma_mps2", nav([](sim::NavigationConfig& n) { n.noise.gaussMarkovSigma = -1.0; })},
      {"navigation.gauss_markov_tau_s",
       nav([](sim::NavigationConfig& n) {
         n.noise.gaussMarkovSigma = 1e-9;
         n.noise.gaussMarkovTau = 0.0;
       })},
      {"navigation.gate_sigma", nav([](sim::NavigationConfig& n) { n.gate = 0.0; })},
      {"navigation.divergence_position_sigma_m", nav([](sim::NavigationConfig& n) { n.divergencePositionSigma = 0.0; })},
      {"navigation.step_s", nav([](sim::NavigationConfig& n) { n.maxStep = 0.0; })},
      {"navigation.initial_position_sigma_m", nav([](sim::NavigationConfig& n) { n.initialPositionSigma = -1.0; })},
      {"navigation.settle_day", nav([](sim::NavigationConfig& n) { n.settleTime = -1.0; })},
      {"duration_day", [](sim::SimConfig& c) { c.duration = -1.0; }},
      {"control_period_s", [](sim::SimConfig& c) { c.controlPeriod = 0.0; }},
      {"output.cadence_s", [](sim::SimConfig& c) { c.outputCadence = 0.0; }},
      {"spacecraft.alpha_max_deg", [](sim::SimConfig& c) { c.controller.alphaMax = 2.0; }},
      {"spacecraft.max_slew_rate_deg_s", [](sim::SimConfig& c) { c.truth.maxSlewRate = -1.0; }},
      {"gravity.degree", [](sim::SimConfig& c) { c.truth.field.degree = kMaxGravityDegree + 1; }},
      {"controller.wp", [](sim::SimConfig& c) { c.controller.qlaw.wp = -1.0; }},
      {"controller.m", [](sim::SimConfig& c) { c.controller.qlaw.m = 0.0; }},
      {"controller.n", [](sim::SimConfig& c) { c.controller.qlaw.n = 3.0; }},
      {"controller.r", [](sim::SimConfig& c) { c.controller.qlaw.r = 0.0; }},
      {"controller.b", [](sim::SimConfig& c) { c.controller.qlaw.b = -1.0; }},
      {"controller.rp_min_km", [](sim::SimConfig& c) { c.controller.qlaw.rpMin = 0.0; }},
      {"controller.penalty_k", [](sim::SimConfig& c) { c.controller.qlaw.k = -1.0; }},
      {"controller.escape_guard_apoapsis_km", [](sim::SimConfig& c) { c.controller.escapeGuardApoapsis = 1.0; }},
      {"controller.stark_rescue_margin_m2ps2", [](sim::SimConfig& c) { c.controller.starkRescueMargin = 1.0; }},
      {"controller.deadband", [](sim::SimConfig& c) { c.controller.deadband.bandA = 50.0; }},
      {"integrator.fixed_step_s",
       [](sim::SimConfig& c) {
         c.integrator.method = sim::IntegratorOptions::Method::kRk4;
         c.integrator.fixedStep = 0.0;
       }},
      {"events.escape_radius_km", [](sim::SimConfig& c) { c.events.escapeRadius = 1.0; }},
      {"events.impact_radius", [](sim::SimConfig& c) { c.events.impactRadius = 0.0; }},
      {"truth.facets.area_m2",
       [](sim::SimConfig& c) {
         c.truth.facets = {srp::Facet{}};
         c.truth.facets[0].area = -1.0;
         c.truth.mass = 1.0;
       }},
      {"truth.facets.normal",
       [](sim::SimConfig& c) {
         c.truth.facets = {srp::Facet{}};
         c.truth.facets[0].area = 1.0;
         c.truth.facets[0].normal_P = Vec3::Zero();
         c.truth.mass = 1.0;
       }},
      {"truth.mass_kg",
       [](sim::SimConfig& c) {
         c.truth.facets = {srp::Facet{}};
         c.truth.mass = 0.0;
       }},
      {"truth.shadow", [](sim::SimConfig& c) { c.truth.shadow = sim::ShadowModel::kShape; }},
      {"truth.body_light", [](sim::SimConfig& c) { c.truth.bodyLight = sim::BodyLightModel::kShape; }},
      {"truth.bond_albedo",
       [](sim::SimConfig& c) {
         c.truth.bodyLight = sim::BodyLightModel::kPoint;
         c.truth.bodyLightParams.radius = 245.0;
         c.truth.bodyLightParams.bondAlbedo = 2.0;
       }},
      {"truth.phase_slope_mag_per_deg",
       [](sim::SimConfig& c) {
         c.truth.bodyLight = sim::BodyLightModel::kPoint;
         c.truth.bodyLightParams.radius = 245.0;
         c.truth.bodyLightParams.phaseSlope = -1.0;
       }},
      {"truth.shadow_radius_m",
       [](sim::SimConfig& c) {
         c.truth.shadow = sim::ShadowModel::kSphere;
         c.truth.shadowRadius = 0.0;
       }},
  };
  std::size_t members = 0;
  for (const KeySpec& spec : scenarioKeys()) {
    if (spec.member.empty()) continue;
    ++members;
    const auto breaker = breakers.find(std::string(spec.path));
    ASSERT_NE(breaker, breakers.end()) << spec.path << ": a member without a case here";
    sim::SimConfig c = sc.config;
    breaker->second(c);
    std::string field = "(no error)";
    try {
      sim::checkRunnable(c);
    } catch (const sim::ConfigError& ex) {
      field = ex.field();
    }
    EXPECT_EQ(field, spec.member) << spec.path;
    EXPECT_EQ(scenarioKeyOfMember(field), &spec) << spec.path;
  }
  EXPECT_EQ(members, breakers.size());
}

TEST(ScenarioKeys, EveryKeyOfTheShippedScenariosIsInTheTable) {
  int files = 0, keys = 0;
  for (const char* folder : {"scenarios/paper", "scenarios/examples"}) {
    for (const auto& entry : std::filesystem::directory_iterator(test::sourceDir() / folder)) {
      if (entry.path().extension() != ".yaml") continue;
      ++files;
      const std::function<void(const YAML::Node&, const std::string&)> walk = [&](const YAML::Node& map,
                                                                                  const std::string& prefix) {
        for (const auto& kv : map) {
          std::string path = prefix + kv.first.as<std::string>();
          if (path.rfind("initial_state.orbit.", 0) == 0) path = "reference." + path.substr(20);
          if (path.rfind("truth.gravity.", 0) == 0) path = "gravity." + path.substr(14);
          EXPECT_NO_THROW((void)scenarioKey(path)) << entry.path() << ": " << path;
          ++keys;
          if (kv.second.IsMap()) walk(kv.second, path + ".");
        }
      };
      walk(YAML::LoadFile(entry.path().string()), "");
    }
  }
  EXPECT_GE(files, 10);
  std::printf("%d keys of %d shipped scenarios, all in the table\n", keys, files);
}

namespace {
//! The block of scenarios/README.md between `<!-- NAME: begin -->` and `<!-- NAME: end -->`
//! against `generated`; SRPGNC_REGEN_DOCS=1 rewrites it instead.
void expectReadmeBlock(const std::string& name, const std::string& generated,
                       const char* file = "scenarios/README.md") {
  const std::filesystem::path readme = test::sourceDir() / file;
  std::string text = readText(readme);
  const std::string begin = "<!-- " + name + ": begin -->\n", end = "<!-- " + name + ": end -->";
  const std::size_t b = text.find(begin), e = text.find(end);
  ASSERT_NE(b, std::string::npos) << name;
  ASSERT_NE(e, std::string::npos) << name;
  const std::string current = text.substr(b + begin.size(), e - b - begin.size());
  if (current != generated && std::getenv("SRPGNC_REGEN_DOCS") != nullptr) {
    text.replace(b + begin.size(), e - b - begin.size(), generated);
    std::ofstream(readme) << text;
    std::printf("rewrote the %s block of %s\n", name.c_str(), readme.string().c_str());
    return;
  }
  EXPECT_EQ(current, generated)
      << "run SRPGNC_REGEN_DOCS=1 build/bin/test_io --gtest_filter='ScenarioKeys.*:OutputColumns.*' and read the diff";
}
}  // namespace

TEST(ScenarioKeys, ReferenceInTheReadmeIsTheTable) { expectReadmeBlock("scenario keys", keyReferenceMarkdown()); }

TEST(OutputColumns, TrajectoryReferenceInTheReadmeIsTheTable) {
  expectReadmeBlock("trajectory.csv columns", trajectoryReferenceMarkdown());
}

TEST(OutputColumns, CasesReferenceInTheCampaignDocsIsTheTable) {
  expectReadmeBlock("cases.csv columns", caseColumnsMarkdown(), "docs/campaigns.md");
}

TEST(OutputColumns, CasesRowsFollowTheTable) {
  // Oracle: the column table. A result with every field set writes a header whose columns after
  // `outcome` are the table's names and a row whose cells read back as the table's values.
  CampaignSpec spec;
  CaseResult r;
  r.k = 7;
  r.outcome = CaseOutcome::kConverged;
  r.tConverged_day = 12.25;
  r.finalMeanErrors << 3.5, 0.004, 1e-3, -2e-3, 5e-4;
  r.rMin = 1850.5;
  r.rMax = 3790.25;
  r.alphaAtLimit = 0.375;
  r.wall = 0.125;
  std::vector<std::string> names, cells;
  std::string cell, header = casesHeader(spec), row = caseRow(r);
  for (std::stringstream ss(header.substr(0, header.size() - 1)); std::getline(ss, cell, ',');) names.push_back(cell);
  for (std::stringstream ss(row.substr(0, row.size() - 1)); std::getline(ss, cell, ',');) cells.push_back(cell);
  const auto table = caseNumberColumns();
  ASSERT_EQ(names.size(), table.size() + 3);  // case, outcome, the table, message (no draws here)
  ASSERT_EQ(names[1], "outcome");
  EXPECT_EQ(names.back(), "message");
  for (std::size_t j = 0; j < table.size(); ++j) {
    EXPECT_EQ(names[2 + j], table[j].name);
    EXPECT_EQ(std::stod(cells[2 + j]), table[j].value(r)) << table[j].name;
  }
}

TEST(OutputColumns, TheWriterTheRowAndThePythonColumnsFollowTheTable) {
  // Oracle: the column table. A simulated sample written by TrajectoryCsvWriter reads back as
  // the table's names in its header and, cell by cell, the table's value functions (shortest
  // round-trip form: exact) and text functions.
  const Scenario sc = parseScenario(test::s2ScenarioText(0.05), "s2.yaml", test::paperDir());
  const auto path = std::filesystem::temp_directory_path() / "srpgnc_columns_test.csv";
  sim::SimConfig config = sc.config;
  config.keepSamples = true;
  TrajectoryCsvWriter writer(path.string());
  const sim::SimResult r = sim::simulate(config, writer);
  writer.close();
  ASSERT_FALSE(r.samples.empty());
  std::ifstream in(path);
  std::string header, row, cell;
  std::getline(in, header);
  std::getline(in, row);
  std::vector<std::string> names, cells;
  for (std::stringstream ss(header); std::getline(ss, cell, ',');) names.push_back(cell);
  for (std::stringstream ss(row); std::getline(ss, cell, ',');) cells.push_back(cell);
  std::vector<TrajectoryColumn> table;  // a run without navigation: no navigation columns
  for (const TrajectoryColumn& c : trajectoryColumnTable())
    if (!c.navigation) table.push_back(c);
  ASSERT_GT(trajectoryColumnTable().size(), table.size());
  ASSERT_EQ(names.size(), table.size());
  ASSERT_EQ(cells.size(), table.size());
  const sim::Sample& first = r.samples.front();
  for (std::size_t k = 0; k < table.size(); ++k) {
    EXPECT_EQ(names[k], table[k].name);
    if (table[k].value != nullptr) {
      EXPECT_EQ(std::stod(cells[k]), table[k].value(first)) << table[k].name;
    } else {
      EXPECT_EQ(cells[k], table[k].text(first)) << table[k].name;
    }
  }
  EXPECT_EQ(trajectoryRow(first).size() + kTrajectoryTextColumns, table.size());
  std::filesystem::remove(path);
}
