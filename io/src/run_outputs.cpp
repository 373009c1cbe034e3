#include "srpgnc/io/run_outputs.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "json_out.hpp"
#include "srpgnc/io/epoch_parse.hpp"
#include "srpgnc/version.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/output_file.hpp"
#include "srpgnc/core/units.hpp"

namespace srpgnc::io {

namespace {

Json elementsJson(const orbit::OrbitalElements& el) {
  return {{"a_m", el.a}, {"e", el.e}, {"i_rad", el.i}, {"omega_rad", el.omega}, {"raan_rad", el.raan}};
}

// clang-format off
const std::array kTrajectoryColumns = {
    TrajectoryColumn{"t_s", "s", "time since the epoch", [](const sim::Sample& s) { return s.t; }, nullptr, 1e-9, 0.0},
    TrajectoryColumn{"x_ACH_m", "m", "position about the body centre, ACH axes: x", [](const sim::Sample& s) { return s.r_SA_ACH.x(); }, nullptr, 1e-3, 0.0},
    TrajectoryColumn{"y_ACH_m", "m", "y", [](const sim::Sample& s) { return s.r_SA_ACH.y(); }, nullptr, 1e-3, 0.0},
    TrajectoryColumn{"z_ACH_m", "m", "z", [](const sim::Sample& s) { return s.r_SA_ACH.z(); }, nullptr, 1e-3, 0.0},
    TrajectoryColumn{"vx_ACH_mps", "m/s", "inertial velocity in ACH axes: x", [](const sim::Sample& s) { return s.v_SA_ACH.x(); }, nullptr, 1e-9, 0.0},
    TrajectoryColumn{"vy_ACH_mps", "m/s", "y", [](const sim::Sample& s) { return s.v_SA_ACH.y(); }, nullptr, 1e-9, 0.0},
    TrajectoryColumn{"vz_ACH_mps", "m/s", "z", [](const sim::Sample& s) { return s.v_SA_ACH.z(); }, nullptr, 1e-9, 0.0},
    TrajectoryColumn{"a_m", "m", "osculating semi-major axis the controller uses (about its origin, ACH axes)", [](const sim::Sample& s) { return s.elements.a; }, nullptr, 1e-3, 0.0},
    TrajectoryColumn{"e", "-", "its eccentricity", [](const sim::Sample& s) { return s.elements.e; }, nullptr, 1e-9, 0.0},
    TrajectoryColumn{"i_rad", "rad", "its inclination", [](const sim::Sample& s) { return s.elements.i; }, nullptr, 1e-9, 0.0},
    TrajectoryColumn{"omega_rad", "rad", "its argument of periapsis", [](const sim::Sample& s) { return s.elements.omega; }, nullptr, 1e-8, 0.0},
    TrajectoryColumn{"raan_rad", "rad", "its node", [](const sim::Sample& s) { return s.elements.raan; }, nullptr, 1e-9, 0.0},
    TrajectoryColumn{"alpha_rad", "rad", "attitude command in force up to the row's time (zero-order hold): pitch; at a control update, the command that ends there (the new one is in the next row; docs/outputs.md)", [](const sim::Sample& s) { return s.alpha; }, nullptr, 1e-7, 0.0},
    TrajectoryColumn{"beta_rad", "rad", "clock angle of that command", [](const sim::Sample& s) { return s.beta; }, nullptr, 1e-7, 0.0},
    TrajectoryColumn{"V", "gain-dependent (Q-law: s^2)", "Lyapunov function at the row's state (0 when the elements are singular)", [](const sim::Sample& s) { return s.V; }, nullptr, 0.0, 1e-6},
    TrajectoryColumn{"chi_x", "V s^2/m", "the chi that command was computed from, x (so alpha, beta, chi belong together)", [](const sim::Sample& s) { return s.chi_ACH.x(); }, nullptr, 0.0, 1e-6},
    TrajectoryColumn{"chi_y", "V s^2/m", "chi, y", [](const sim::Sample& s) { return s.chi_ACH.y(); }, nullptr, 0.0, 1e-6},
    TrajectoryColumn{"chi_z", "V s^2/m", "chi, z", [](const sim::Sample& s) { return s.chi_ACH.z(); }, nullptr, 0.0, 1e-6},
    TrajectoryColumn{"d_sun_m", "m", "Sun distance", [](const sim::Sample& s) { return s.dSun; }, nullptr, 1.0, 0.0},
    TrajectoryColumn{"g0_mps2", "m/s^2", "sigma P(d)", [](const sim::Sample& s) { return s.g0; }, nullptr, 1e-18, 0.0},
    TrajectoryColumn{"t_day", "day", "time since the epoch", [](const sim::Sample& s) { return secondsToDays(s.t); }, nullptr, 1e-12, 0.0},
    TrajectoryColumn{"f_rad", "rad", "true anomaly of the controller's elements", [](const sim::Sample& s) { return s.elements.f; }, nullptr, 1e-8, 0.0},
    TrajectoryColumn{"r_m", "m", "distance from the centre", [](const sim::Sample& s) { return s.r_SA_ACH.norm(); }, nullptr, 1e-3, 0.0},
    TrajectoryColumn{"energy_m2ps2", "m^2/s^2", "osculating two-body energy about the centre", [](const sim::Sample& s) { return s.energy; }, nullptr, 1e-12, 0.0},
    TrajectoryColumn{"stark_margin_m2ps2", "m^2/s^2", "E* - E in the Stark model (point mass + the Sun-facing SRP force; docs/capture.md): > 0 with `stark_confined` 1, the energy the orbit may gain and stay confined; < 0, the energy it must lose; -1 where no energy confines it", [](const sim::Sample& s) { return s.starkMargin; }, nullptr, 1e-12, 0.0},
    TrajectoryColumn{"stark_confined", "-", "1 when the Stark model confines the state (the barrier exists beyond it), else 0", [](const sim::Sample& s) { return s.starkConfined ? 1.0 : 0.0; }, nullptr, 0.5, 0.0},
    TrajectoryColumn{"vdot_control", "V/s", "control part of dV/dt at the row's state under the command in force (0 while `control_mode` is the escape guard or the Stark rescue, which steer no V)", [](const sim::Sample& s) { return s.vDotControl; }, nullptr, 0.0, 1e-6},
    TrajectoryColumn{"a_ref_m", "m", "osculating a of r - x_offset x_ACH (the reference orbit's own origin), ACH axes: what convergence is judged on", [](const sim::Sample& s) { return s.elementsRef.a; }, nullptr, 1e-3, 0.0},
    TrajectoryColumn{"e_ref", "-", "e about the reference origin", [](const sim::Sample& s) { return s.elementsRef.e; }, nullptr, 1e-9, 0.0},
    TrajectoryColumn{"i_ref_rad", "rad", "i about the reference origin", [](const sim::Sample& s) { return s.elementsRef.i; }, nullptr, 1e-9, 0.0},
    TrajectoryColumn{"omega_ref_rad", "rad", "omega about the reference origin", [](const sim::Sample& s) { return s.elementsRef.omega; }, nullptr, 1e-8, 0.0},
    TrajectoryColumn{"raan_ref_rad", "rad", "node about the reference origin", [](const sim::Sample& s) { return s.elementsRef.raan; }, nullptr, 1e-9, 0.0},
    TrajectoryColumn{"alpha_actual_rad", "rad", "pitch of the panel the truth SRP force follows: the command in force, except while slewing (`spacecraft.max_slew_rate_deg_s`) or with pointing errors", [](const sim::Sample& s) { return s.alphaActual; }, nullptr, 1e-7, 0.0},
    TrajectoryColumn{"beta_actual_rad", "rad", "clock angle of the panel", [](const sim::Sample& s) { return s.betaActual; }, nullptr, 1e-7, 0.0},
    TrajectoryColumn{"sunlit", "-", "visible fraction of the solar disc, the factor on the SRP force (`truth.shadow`; 1 without a shadow model)", [](const sim::Sample& s) { return s.sunlit; }, nullptr, 1e-9, 0.0},
    TrajectoryColumn{"nav_dx_ACH_m", "m", "the navigation filter's position error (estimate - truth) at its latest step, ACH axes: x (with `navigation`; docs/navigation.md)", [](const sim::Sample& s) { return s.nav.dr_ACH.x(); }, nullptr, 1e-6, 0.0, true},
    TrajectoryColumn{"nav_dy_ACH_m", "m", "its y", [](const sim::Sample& s) { return s.nav.dr_ACH.y(); }, nullptr, 1e-6, 0.0, true},
    TrajectoryColumn{"nav_dz_ACH_m", "m", "its z", [](const sim::Sample& s) { return s.nav.dr_ACH.z(); }, nullptr, 1e-6, 0.0, true},
    TrajectoryColumn{"nav_dvx_ACH_mps", "m/s", "velocity error, x", [](const sim::Sample& s) { return s.nav.dv_ACH.x(); }, nullptr, 1e-12, 0.0, true},
    TrajectoryColumn{"nav_dvy_ACH_mps", "m/s", "velocity error, y", [](const sim::Sample& s) { return s.nav.dv_ACH.y(); }, nullptr, 1e-12, 0.0, true},
    TrajectoryColumn{"nav_dvz_ACH_mps", "m/s", "velocity error, z", [](const sim::Sample& s) { return s.nav.dv_ACH.z(); }, nullptr, 1e-12, 0.0, true},
    TrajectoryColumn{"nav_3sigma_x_ACH_m", "m", "3 sigma of the position estimate, x (the filter's covariance rotated to ACH)", [](const sim::Sample& s) { return 3.0 * s.nav.sigmaR_ACH.x(); }, nullptr, 1e-6, 0.0, true},
    TrajectoryColumn{"nav_3sigma_y_ACH_m", "m", "3 sigma, y", [](const sim::Sample& s) { return 3.0 * s.nav.sigmaR_ACH.y(); }, nullptr, 1e-6, 0.0, true},
    TrajectoryColumn{"nav_3sigma_z_ACH_m", "m", "3 sigma, z", [](const sim::Sample& s) { return 3.0 * s.nav.sigmaR_ACH.z(); }, nullptr, 1e-6, 0.0, true},
    TrajectoryColumn{"nav_3sigma_vx_ACH_mps", "m/s", "3 sigma of the velocity estimate, x", [](const sim::Sample& s) { return 3.0 * s.nav.sigmaV_ACH.x(); }, nullptr, 1e-12, 0.0, true},
    TrajectoryColumn{"nav_3sigma_vy_ACH_mps", "m/s", "3 sigma, vy", [](const sim::Sample& s) { return 3.0 * s.nav.sigmaV_ACH.y(); }, nullptr, 1e-12, 0.0, true},
    TrajectoryColumn{"nav_3sigma_vz_ACH_mps", "m/s", "3 sigma, vz", [](const sim::Sample& s) { return 3.0 * s.nav.sigmaV_ACH.z(); }, nullptr, 1e-12, 0.0, true},
    TrajectoryColumn{"nav_srp_scale", "-", "the SRP scale estimate (truth: the true sigma over the spacecraft's)", [](const sim::Sample& s) { return s.nav.srpScale; }, nullptr, 1e-9, 0.0, true},
    TrajectoryColumn{"nav_3sigma_srp_scale", "-", "its 3 sigma", [](const sim::Sample& s) { return 3.0 * s.nav.srpScaleSigma; }, nullptr, 1e-9, 0.0, true},
    TrajectoryColumn{"nav_nees", "-", "normalised estimation error squared of the 6 position and velocity states", [](const sim::Sample& s) { return s.nav.nees; }, nullptr, 1e-6, 0.0, true},
    TrajectoryColumn{"nav_nis", "-", "sum of the normalised innovations squared of the step's accepted measurements", [](const sim::Sample& s) { return s.nav.nis; }, nullptr, 1e-6, 0.0, true},
    TrajectoryColumn{"nav_nis_dof", "-", "their degrees of freedom", [](const sim::Sample& s) { return static_cast<double>(s.nav.nisDof); }, nullptr, 0.5, 0.0, true},
    TrajectoryColumn{"elements_status", "-", "`ok`, `near_circular`, `near_equatorial`, `hyperbolic`, ... (the controller's elements)", nullptr, [](const sim::Sample& s) { return toString(s.elementsStatus); }},
    TrajectoryColumn{"control_mode", "-", "what the command in force was chosen for: `lyapunov` (the Q-law / constant-gain law), `escape_guard` (`controller.escape_guard_apoapsis_km`), `deadband` (`controller.deadband`) or `stark_rescue` (`controller.stark_rescue_margin_m2ps2`)", nullptr, [](const sim::Sample& s) { return nameOf(control::kControlModeNames, s.mode); }},
};
// clang-format on

}  // namespace

std::span<const TrajectoryColumn> trajectoryColumnTable() noexcept { return kTrajectoryColumns; }

std::string trajectoryReferenceMarkdown() {
  std::string out = "| column | unit | meaning |\n| --- | --- | --- |\n";
  for (const TrajectoryColumn& c : kTrajectoryColumns) {
    out += "| `" + std::string(c.name) + "` | " + std::string(c.unit) + " | " + std::string(c.meaning) +
           (c.navigation ? " (with `navigation` only)" : "") + " |\n";
  }
  return out;
}

std::array<const char*, kTrajectoryTextColumns> trajectoryText(const sim::Sample& s) {
  std::array<const char*, kTrajectoryTextColumns> out{};
  for (std::size_t k = 0; k < kTrajectoryTextColumns; ++k)
    out[k] = kTrajectoryColumns[kTrajectoryColumns.size() - kTrajectoryTextColumns + k].text(s);
  return out;
}

const std::vector<std::string>& trajectoryColumns(bool navigation) {
  const auto names = [](bool nav) {
    std::vector<std::string> out;
    for (const TrajectoryColumn& c : kTrajectoryColumns)
      if (nav || !c.navigation) out.emplace_back(c.name);
    return out;
  };
  static const std::vector<std::string> kPlain = names(false), kWithNavigation = names(true);
  return navigation ? kWithNavigation : kPlain;
}

std::vector<double> trajectoryRow(const sim::Sample& s, bool navigation) {
  std::vector<double> row;
  row.reserve(kTrajectoryColumns.size() - kTrajectoryTextColumns);
  for (const TrajectoryColumn& c : kTrajectoryColumns) {
    if (c.value != nullptr && (navigation || !c.navigation)) row.push_back(c.value(s));
  }
  return row;
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::string& path, bool navigation)
    : out_(path), navigation_(navigation) {
  const auto& cols = trajectoryColumns(navigation);
  for (std::size_t k = 0; k < cols.size(); ++k) {
    if (k != 0) rows_.push_back(',');
    rows_ += cols[k];
  }
  rows_.push_back('\n');
}

void TrajectoryCsvWriter::onSample(const sim::Sample& s) {
  char buf[64];
  for (const TrajectoryColumn& c : kTrajectoryColumns) {
    if (c.value == nullptr || (c.navigation && !navigation_)) continue;
    const double v = c.value(s);
    // std::to_chars, shortest form that reads back to the same double (Ryu: ~5x faster than a
    // fixed precision, and exact). Values are finite: the loop stops with a non_finite_state
    // event before such a sample.
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    rows_.append(buf, res.ptr);
    rows_.push_back(',');
  }
  const auto text = trajectoryText(s);
  for (std::size_t k = 0; k < text.size(); ++k) {
    rows_ += text[k];
    rows_.push_back(k + 1 < text.size() ? ',' : '\n');
  }
  // The rows go to the file in blocks of about 1 MiB (one write each, not one per row); a
  // failed write (a full disk) stops the run there, not at its end.
  if (rows_.size() >= kRowBlockBytes) {
    out_.write(rows_);
    rows_.clear();
  }
}

void TrajectoryCsvWriter::close() {
  out_.write(rows_);
  rows_.clear();
  out_.commit();
}

void writeFileAtomically(const std::string& path, const std::string& text) { writeFileAtomically(path, {text}); }

void writeFileAtomically(const std::string& path, std::initializer_list<std::string_view> pieces) {
  OutputFile out(path);
  for (const std::string_view text : pieces) out.write(text);
  out.commit();
}

namespace {

Json finalErrorsJson(const sim::Convergence& c) {
  if (!c.finalMeanAvailable) return nullptr;
  const Vec5& d = c.finalMeanErrors;
  return {{"da_m", d(0)}, {"de", d(1)}, {"di_rad", d(2)}, {"domega_rad", d(3)}, {"draan_rad", d(4)}};
}

Json statusCountsJson(const sim::ControlStats& st) {
  Json out = Json::object();
  for (std::size_t k = 0; k < kStatusCount; ++k) {
    if (st.statusCounts[k] != 0) out[toString(static_cast<Status>(k))] = st.statusCounts[k];
  }
  return out;
}

Json dayOrNull(bool ok, double t) { return ok ? Json(secondsToDays(t)) : Json(nullptr); }

}  // namespace

std::string summaryJson(const Scenario& sc, const sim::SimResult& r) {
  const sim::SimConfig& cfg = sc.config;
  const control::ControllerParams& cp = cfg.controller;
  const sim::Convergence& c = r.convergence;
  const sim::IntegratorStats& st = r.solver;
  Json events = Json::array();
  for (const sim::Event& e : r.events) {
    Json ev = {{"type", sim::toString(e.kind)}, {"t_day", secondsToDays(e.t)}};
    if (!e.detail.empty()) ev["detail"] = e.detail;
    events.push_back(ev);
  }
  Json j;
  j["scenario"] = sc.name;
  j["scenario_file"] = sc.file;
  j["description"] = sc.description;
  j["srpgnc_version"] = kVersionString;
  j["epoch"] = formatEpoch(cfg.epoch);
  j["duration_day"] = secondsToDays(cfg.duration);
  j["t_end_day"] = secondsToDays(r.tEnd);
  j["complete"] = r.complete;
  j["d_epoch_au"] = metresToAu(r.dEpoch);
  j["g0_epoch_mps2"] = r.g0Epoch;
  j["mu_m3ps2"] = sc.body.mu;
  j["initial_elements_centre"] = elementsJson(r.initialCentre);
  j["initial_elements_controller"] = elementsJson(r.initialController);
  j["initial_elements_reference_origin"] = elementsJson(r.initialReference);
  j["reference"] = {{"a_m", cp.reference.a},         {"e", cp.reference.e},
                    {"i_rad", cp.reference.i},       {"omega_rad", cp.reference.omega},
                    {"raan_rad", cp.reference.raan}, {"x_offset_m", cp.xOffset},
                    {"e_eq21", sc.referenceEq21E},   {"period_day", secondsToDays(c.period)}};
  j["events"] = events;
  j["converged"] = c.converged;
  j["t_converged_day"] = dayOrNull(c.converged, c.tConverged);
  j["t_converged_confirmed_day"] = dayOrNull(c.converged, c.tConfirmed);
  j["converged_strict"] = c.strictConverged;
  j["t_converged_strict_day"] = dayOrNull(c.strictConverged, c.tStrictConverged);
  j["convergence_criterion"] =
      "elements about the reference orbit's own origin (r - x_offset x_ACH); trailing one-orbit mean |a - a_r| < 50 m "
      "and "
      "|e - e_r| < 0.01 held for one more orbit (strict: 10 m, 0.005); t_converged_day is the first window's start, "
      "t_converged_confirmed_day = that + 2 orbits";
  j["final_mean_errors"] = finalErrorsJson(c);
  j["r_min_m"] = r.rMin;
  j["r_max_m"] = r.rMax;
  j["impact_radius_m"] = cfg.events.impactRadius;
  j["inside_reference_sphere_evaluations"] = r.insideReferenceSphereEvaluations;
  j["shadow"] = {{"model", nameOf(sim::kShadowModelNames, cfg.truth.shadow)},
                 {"radius_m", cfg.truth.shadowRadius},
                 {"time_in_shadow_day", secondsToDays(r.timeInShadow)},
                 {"time_in_umbra_day", secondsToDays(r.timeInUmbra)},
                 {"entries", r.shadowEntries}};
  j["stark"] = {{"initial_margin_m2ps2", r.starkMarginInitial},
                {"initial_confined", r.starkConfinedInitial},
                {"min_margin_m2ps2", r.starkMarginMin}};
  const srp::BodyLightParams& light = cfg.truth.bodyLightParams;
  const bool lit = cfg.truth.bodyLight != sim::BodyLightModel::kNone;
  j["body_light"] = {
      {"model", nameOf(sim::kBodyLightModelNames, cfg.truth.bodyLight)},
      {"bond_albedo", lit ? light.bondAlbedo : 0.0},
      {"phase_law", nameOf(sim::kPhaseLawNames, light.phaseLaw)},
      {"thermal", lit ? std::string(nameOf(sim::kThermalModelNames, light.thermal)) : std::string("none")}};
  j["control_updates"] = r.control.updates;
  j["alpha_at_limit_fraction"] = r.control.fraction(r.control.alphaAtLimit);
  j["escape_guard_fraction"] = r.control.fraction(r.control.escapeGuardUpdates);
  j["stark_rescue_fraction"] = r.control.fraction(r.control.starkRescueUpdates);
  j["deadband_fraction"] = r.control.fraction(r.control.deadbandUpdates);
  j["attitude_activity_deg_per_day"] = r.tEnd > 0.0 ? radToDeg(r.control.slewAngle) / secondsToDays(r.tEnd) : 0.0;
  j["controller_status_counts"] = statusCountsJson(r.control);
  if (r.navigationEnabled) {
    const sim::NavigationStats& n = r.navigation;
    // No settled sample (a run that ended before settle_day): no statistic, null.
    const auto settled = [&](double v) { return n.settledSteps > 0 ? Json(v) : Json(nullptr); };
    j["navigation"] = {{"settle_day", secondsToDays(cfg.navigation.settleTime)},
                       {"filter_steps", n.steps},
                       {"images", n.images},
                       {"bearings", n.bearings},
                       {"ranges", n.ranges},
                       {"accepted", n.accepted},
                       {"rejected", n.rejected},
                       {"singular", n.singular},
                       {"diverged_steps", n.count(Status::kFilterDiverged)},
                       {"settled_steps", n.settledSteps},
                       {"rms_position_error_m", settled(n.rmsPositionError())},
                       {"rms_velocity_error_mps", settled(n.rmsVelocityError())},
                       {"position_3sigma_coverage", settled(n.coverage3Sigma())},
                       {"mean_nees", settled(n.meanNees())},
                       {"mean_nis_per_dof", n.meanNisPerDof()},
                       {"srp_scale_truth", n.srpScaleTruth},
                       {"srp_scale_estimate", n.srpScaleEstimate},
                       {"srp_scale_sigma", n.srpScaleSigma}};
  }
  j["solver"] = {{"method", nameOf(sim::kIntegratorMethodNames, cfg.integrator.method)},
                 {"rtol", cfg.integrator.rtol},
                 {"atol_position_m", cfg.integrator.atolPosition},
                 {"atol_velocity_mps", cfg.integrator.atolVelocity},
                 {"steps", st.steps},
                 {"rhs_evals", st.rhsEvals},
                 {"error_test_failures", st.errTestFails},
                 {"nonlinear_iterations", st.nonlinIters},
                 {"nonlinear_convergence_failures", st.nonlinConvFails},
                 {"reinits", st.reinits},
                 {"root_evals", st.rootEvals}};
  j["config"] = {{"control_period_s", cfg.controlPeriod},
                 {"output_cadence_s", cfg.outputCadence},
                 {"controller", nameOf(kControllerKindNames, sc.controller)},
                 {"element_origin", nameOf(control::kElementOriginNames, cp.origin)},
                 {"angle_derivative", nameOf(control::kAngleDistanceDerivativeNames, cp.qlaw.angleDerivative)},
                 {"gravity", nameOf(sim::kGravityModelNames, cfg.truth.gravity)},
                 {"gravity_degree", sc.gravityDegree},
                 {"solar_tide", cfg.truth.solarTide},
                 {"srp", cfg.truth.srp},
                 {"sigma_m2_per_kg", cfg.truth.srpParams.sigma},
                 {"alpha_max_deg", radToDeg(cp.alphaMax)},
                 {"escape_guard_apoapsis_km", mToKm(cp.escapeGuardApoapsis)},
                 {"stark_rescue", cp.starkRescue},
                 {"stark_rescue_margin_m2ps2", cp.starkRescueMargin},
                 {"max_slew_rate_deg_s", radToDeg(cfg.truth.maxSlewRate)},
                 {"best_rates", nameOf(control::kBestCaseRatesNames, cp.qlaw.bestRates)},
                 {"deadband_a_m", cp.deadband.bandA},
                 {"deadband_e", cp.deadband.bandE}};
  j["numerical_error"] = r.failed() ? Json(r.failureMessage()) : Json(nullptr);
  j["wall_s"] = r.wallSeconds;
  return dumpJson(j);
}

void writeSummaryJson(const std::string& path, const Scenario& sc, const sim::SimResult& r) {
  writeFileAtomically(path, summaryJson(sc, r));
}

}  // namespace srpgnc::io
