#include "run_outputs.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "epoch_parse.hpp"
#include "input_error.hpp"
#include "srpgnc/core/constants.hpp"

namespace srpgnc::app {

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "null";  // never expected; JSON has no NaN
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string elementsJson(const orbit::OrbitalElements& el) {
  return "{\"a_m\": " + num(el.a) + ", \"e\": " + num(el.e) + ", \"i_rad\": " + num(el.i) + ", \"omega_rad\": " +
         num(el.omega) + ", \"raan_rad\": " + num(el.raan) + "}";
}

const char* methodName(IntegratorOptions::Method m) { return m == IntegratorOptions::Method::kAdams ? "adams" : "bdf"; }

}  // namespace

const std::vector<std::string>& trajectoryColumns() {
  static const std::vector<std::string> kColumns = {
      "t_s",     "x_ACH_m", "y_ACH_m",   "z_ACH_m",  "vx_ACH_mps", "vy_ACH_mps",     "vz_ACH_mps", "a_m",
      "e",       "i_rad",   "omega_rad", "raan_rad", "alpha_rad",  "beta_rad",       "V",          "chi_x",
      "chi_y",   "chi_z",   "d_sun_m",   "g0_mps2",  "t_day",      "f_rad",          "r_m",        "energy_m2ps2",
      "vdot_control", "elements_status"};
  return kColumns;
}

void writeTrajectoryCsv(const std::string& path, const SimulationResult& result) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  const auto& cols = trajectoryColumns();
  for (std::size_t k = 0; k < cols.size(); ++k) out << (k ? "," : "") << cols[k];
  out << "\n";
  char buf[64];
  std::string line;
  for (const Sample& s : result.samples) {
    const double values[] = {s.t,          s.r_ACH.x(),   s.r_ACH.y(),       s.r_ACH.z(),   s.v_ACH.x(),
                             s.v_ACH.y(),  s.v_ACH.z(),   s.elements.a,      s.elements.e,  s.elements.i,
                             s.elements.omega, s.elements.raan, s.alpha,     s.beta,        s.V,
                             s.chi.x(),    s.chi.y(),     s.chi.z(),         s.dSun,        s.g0,
                             s.t / kSecondsPerDay, s.elements.f, s.r_ACH.norm(), s.energy,  s.vDotControl};
    line.clear();
    for (double v : values) {
      // std::to_chars: the shortest exact formatting at 13 significant digits, ~10x faster than printf.
      const auto res = std::to_chars(buf, buf + sizeof buf, std::isfinite(v) ? v : 0.0, std::chars_format::scientific, 12);
      line.append(buf, res.ptr);
      line.push_back(',');
    }
    line += toString(s.elementsStatus);
    line.push_back('\n');
    out << line;
  }
  if (!out) throw InputError(path + ": write failed");
}

Convergence convergenceOf(const Scenario& sc, const SimulationResult& r) {
  const double aRef = r.reference.a;
  const double period = kTwoPi * std::sqrt(aRef * aRef * aRef / sc.body.mu);
  return analyseConvergence(r.samples, aRef, r.reference.e, period, 50.0, 0.01, 10.0, 0.005);
}

void writeSummaryJson(const std::string& path, const Scenario& sc, const SimulationResult& r) {
  const Convergence c = convergenceOf(sc, r);
  double rMin = INFINITY, rMax = 0.0;
  for (const Sample& s : r.samples) {
    rMin = std::min(rMin, s.r_ACH.norm());
    rMax = std::max(rMax, s.r_ACH.norm());
  }
  std::ostringstream j;
  j << "{\n";
  j << "  \"scenario\": " << quoted(sc.name) << ",\n";
  j << "  \"scenario_file\": " << quoted(sc.file) << ",\n";
  j << "  \"description\": " << quoted(sc.description) << ",\n";
  j << "  \"epoch\": " << quoted(formatEpoch(sc.epoch)) << ",\n";
  j << "  \"duration_day\": " << num(sc.duration / kSecondsPerDay) << ",\n";
  j << "  \"t_end_day\": " << num(r.samples.empty() ? 0.0 : r.samples.back().t / kSecondsPerDay) << ",\n";
  j << "  \"d_epoch_au\": " << num(r.dEpoch / kAstronomicalUnit) << ",\n";
  j << "  \"g0_epoch_mps2\": " << num(r.g0Epoch) << ",\n";
  j << "  \"mu_m3ps2\": " << num(sc.body.mu) << ",\n";
  j << "  \"initial_elements_centre\": " << elementsJson(r.initialCentre) << ",\n";
  j << "  \"initial_elements_controller\": " << elementsJson(r.initialController) << ",\n";
  j << "  \"reference\": {\"a_m\": " << num(r.reference.a) << ", \"e\": " << num(r.reference.e)
    << ", \"i_rad\": " << num(r.reference.i) << ", \"omega_rad\": " << num(r.reference.omega)
    << ", \"raan_rad\": " << num(r.reference.raan) << ", \"x_offset_m\": " << num(r.referenceXOffset)
    << ", \"e_eq21\": " << num(r.referenceEq21E) << ", \"period_day\": "
    << num(c.period / kSecondsPerDay) << "},\n";
  j << "  \"events\": [";
  for (std::size_t k = 0; k < r.events.size(); ++k) {
    j << (k ? ", " : "") << "{\"type\": " << quoted(r.events[k].type) << ", \"t_day\": " << num(r.events[k].t / kSecondsPerDay);
    if (!r.events[k].detail.empty()) j << ", \"detail\": " << quoted(r.events[k].detail);
    j << "}";
  }
  j << "],\n";
  j << "  \"converged\": " << (c.converged ? "true" : "false") << ",\n";
  j << "  \"t_converged_day\": " << (c.converged ? num(c.tConverged / kSecondsPerDay) : "null") << ",\n";
  j << "  \"t_converged_confirmed_day\": " << (c.converged ? num(c.tConfirmed / kSecondsPerDay) : "null") << ",\n";
  j << "  \"converged_strict\": " << (c.strictConverged ? "true" : "false") << ",\n";
  j << "  \"t_converged_strict_day\": " << (c.strictConverged ? num(c.tStrictConverged / kSecondsPerDay) : "null") << ",\n";
  j << "  \"convergence_criterion\": \"trailing one-orbit mean |a - a_r| < 50 m and |e - e_r| < 0.01 held for one more orbit (strict: 10 m, 0.005); t_converged_day is the first window's start, t_converged_confirmed_day = that + 2 orbits\",\n";
  if (c.finalMeanAvailable) {
    j << "  \"final_mean_errors\": {\"da_m\": " << num(c.finalMeanDa) << ", \"de\": " << num(c.finalMeanDe) << "},\n";
  } else {
    j << "  \"final_mean_errors\": null,\n";
  }
  j << "  \"r_min_m\": " << num(r.samples.empty() ? 0.0 : rMin) << ",\n";
  j << "  \"r_max_m\": " << num(rMax) << ",\n";
  j << "  \"impact_radius_m\": " << num(r.rImpact) << ",\n";
  j << "  \"control_updates\": " << r.controlUpdates << ",\n";
  j << "  \"alpha_at_limit_fraction\": "
    << num(r.controlUpdates > 0 ? static_cast<double>(r.alphaAtLimit) / static_cast<double>(r.controlUpdates) : 0.0) << ",\n";
  j << "  \"controller_status_counts\": {\"ok\": " << r.controllerStatusCounts[0] << ", \"no_control_authority\": "
    << r.controllerStatusCounts[1] << ", \"singular_elements\": " << r.controllerStatusCounts[2]
    << ", \"non_finite\": " << r.controllerStatusCounts[3] << "},\n";
  j << "  \"solver\": {\"method\": " << quoted(methodName(sc.integrator.method)) << ", \"rtol\": " << num(sc.integrator.rtol)
    << ", \"atol_position_m\": " << num(sc.integrator.atolPosition) << ", \"atol_velocity_mps\": "
    << num(sc.integrator.atolVelocity) << ", \"steps\": " << r.stats.steps << ", \"rhs_evals\": " << r.stats.rhsEvals
    << ", \"error_test_failures\": " << r.stats.errTestFails << ", \"nonlinear_iterations\": " << r.stats.nonlinIters
    << ", \"nonlinear_convergence_failures\": " << r.stats.nonlinConvFails << ", \"reinits\": " << r.stats.reinits
    << ", \"root_evals\": " << r.stats.rootEvals << "},\n";
  j << "  \"config\": {\"control_period_s\": " << num(sc.controlPeriod) << ", \"output_cadence_s\": " << num(sc.outputCadence)
    << ", \"controller\": "
    << quoted(sc.controller == Scenario::ControllerKind::kNone ? "none" : sc.controller == Scenario::ControllerKind::kConstant ? "constant" : "qlaw")
    << ", \"element_origin\": " << quoted(sc.controllerParams.origin == control::ElementOrigin::kShifted ? "shifted" : "centre")
    << ", \"angle_derivative\": "
    << quoted(sc.controllerParams.qlaw.angleDerivative == control::AngleDistanceDerivative::kExact ? "exact" : "paper")
    << ", \"gravity\": "
    << quoted(sc.gravity == GravityModel::kPointMass ? "point_mass" : sc.gravity == GravityModel::kPolyhedron ? "polyhedron" : "spherical_harmonics")
    << ", \"gravity_degree\": " << sc.gravityDegree << ", \"solar_tide\": " << (sc.solarTide ? "true" : "false")
    << ", \"srp\": " << (sc.srpEnabled ? "true" : "false") << ", \"sigma_m2_per_kg\": " << num(sc.srp.sigma)
    << ", \"alpha_max_deg\": " << num(sc.alphaMax / kDegToRad) << "},\n";
  j << "  \"numerical_error\": " << (r.numericalError.empty() ? "null" : quoted(r.numericalError)) << ",\n";
  j << "  \"wall_s\": " << num(r.wallSeconds) << "\n";
  j << "}\n";
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  out << j.str();
}

}  // namespace srpgnc::app
