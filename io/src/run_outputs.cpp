#include "srpgnc/io/run_outputs.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "srpgnc/io/epoch_parse.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/core/units.hpp"

namespace srpgnc::io {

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


}  // namespace

const std::vector<std::string>& trajectoryColumns() {
  static const std::vector<std::string> kColumns = {
      "t_s",          "x_ACH_m",       "y_ACH_m",       "z_ACH_m",     "vx_ACH_mps",      "vy_ACH_mps",
      "vz_ACH_mps",   "a_m",           "e",             "i_rad",       "omega_rad",       "raan_rad",
      "alpha_rad",    "beta_rad",      "V",             "chi_x",       "chi_y",           "chi_z",
      "d_sun_m",      "g0_mps2",       "t_day",         "f_rad",       "r_m",             "energy_m2ps2",
      "vdot_control", "a_ref_m",       "e_ref",         "i_ref_rad",   "omega_ref_rad",   "raan_ref_rad",
      "elements_status"};
  return kColumns;
}

std::vector<double> trajectoryRow(const sim::Sample& s) {
  const orbit::OrbitalElements& el = s.elements;
  const orbit::OrbitalElements& ref = s.elementsRef;
  return {s.t,          s.r_SA_ACH.x(), s.r_SA_ACH.y(), s.r_SA_ACH.z(), s.v_SA_ACH.x(),        s.v_SA_ACH.y(),
          s.v_SA_ACH.z(), el.a,         el.e,           el.i,           el.omega,              el.raan,
          s.alpha,      s.beta,         s.V,            s.chi_ACH.x(),  s.chi_ACH.y(),         s.chi_ACH.z(),
          s.dSun,       s.g0,           secondsToDays(s.t), el.f,       s.r_SA_ACH.norm(),     s.energy,
          s.vDotControl, ref.a,         ref.e,          ref.i,          ref.omega,             ref.raan};
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::string& path)
    : path_(path), partial_(path + ".partial"), out_(partial_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw OutputError(partial_ + ": cannot write file (" + std::strerror(errno) + ")");
  const auto& cols = trajectoryColumns();
  for (std::size_t k = 0; k < cols.size(); ++k) out_ << (k ? "," : "") << cols[k];
  out_ << "\n";
}

void TrajectoryCsvWriter::onSample(const sim::Sample& s) {
  char buf[64];
  line_.clear();
  for (const double v : trajectoryRow(s)) {
    // std::to_chars, shortest form that reads back to the same double (Ryu: ~5x faster than a
    // fixed precision, and exact). Values are finite: the loop stops with a non_finite_state
    // event before such a sample.
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    line_.append(buf, res.ptr);
    line_.push_back(',');
  }
  line_ += toString(s.elementsStatus);
  line_.push_back('\n');
  out_ << line_;
}

namespace {
//! Flush and close a PATH.partial stream and rename it to PATH; on a failed write the partial
//! file is removed. The one way an output file becomes visible.
void closeAndRename(std::ofstream& out, const std::string& partial, const std::string& path) {
  out.flush();
  const bool flushed = static_cast<bool>(out);
  out.close();
  if (!flushed || !out) {
    std::remove(partial.c_str());
    throw OutputError(path + ": write failed (disk full or file too large?)");
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    throw OutputError(path + ": cannot rename " + partial + " (" + std::strerror(errno) + ")");
  }
}
}  // namespace

void TrajectoryCsvWriter::close() { closeAndRename(out_, partial_, path_); }

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  std::ofstream out(partial, std::ios::binary | std::ios::trunc);
  if (!out) throw OutputError(partial + ": cannot write file (" + std::strerror(errno) + ")");
  out << text;
  closeAndRename(out, partial, path);
}

namespace {

std::string finalErrorsJson(const sim::Convergence& c) {
  if (!c.finalMeanAvailable) return "null";
  const Vec5& d = c.finalMeanErrors;
  return "{\"da_m\": " + num(d(0)) + ", \"de\": " + num(d(1)) + ", \"di_rad\": " + num(d(2)) + ", \"domega_rad\": " +
         num(d(3)) + ", \"draan_rad\": " + num(d(4)) + "}";
}

std::string statusCountsJson(const sim::ControlStats& st) {
  std::string out = "{";
  bool first = true;
  for (std::size_t k = 0; k < sim::kStatusCount; ++k) {
    if (st.statusCounts[k] == 0) continue;
    out += std::string(first ? "" : ", ") + quoted(toString(static_cast<Status>(k))) + ": " + std::to_string(st.statusCounts[k]);
    first = false;
  }
  return out + "}";
}

std::string boolJson(bool b) { return b ? "true" : "false"; }
std::string dayOrNull(bool ok, double t) { return ok ? num(secondsToDays(t)) : "null"; }

}  // namespace

void writeSummaryJson(const std::string& path, const Scenario& sc, const sim::SimResult& r) {
  const sim::SimConfig& cfg = sc.config;
  const control::ControllerParams& cp = cfg.controller;
  const sim::Convergence& c = r.convergence;
  const sim::IntegratorStats& st = r.solver;
  std::ostringstream j;
  j << "{\n";
  j << "  \"scenario\": " << quoted(sc.name) << ",\n";
  j << "  \"scenario_file\": " << quoted(sc.file) << ",\n";
  j << "  \"description\": " << quoted(sc.description) << ",\n";
  j << "  \"epoch\": " << quoted(formatEpoch(cfg.epoch)) << ",\n";
  j << "  \"duration_day\": " << num(secondsToDays(cfg.duration)) << ",\n";
  j << "  \"t_end_day\": " << num(secondsToDays(r.tEnd)) << ",\n";
  j << "  \"complete\": " << boolJson(r.complete) << ",\n";
  j << "  \"d_epoch_au\": " << num(metresToAu(r.dEpoch)) << ",\n";
  j << "  \"g0_epoch_mps2\": " << num(r.g0Epoch) << ",\n";
  j << "  \"mu_m3ps2\": " << num(sc.body.mu) << ",\n";
  j << "  \"initial_elements_centre\": " << elementsJson(r.initialCentre) << ",\n";
  j << "  \"initial_elements_controller\": " << elementsJson(r.initialController) << ",\n";
  j << "  \"initial_elements_reference_origin\": " << elementsJson(r.initialReference) << ",\n";
  j << "  \"reference\": {\"a_m\": " << num(cp.reference.a) << ", \"e\": " << num(cp.reference.e)
    << ", \"i_rad\": " << num(cp.reference.i) << ", \"omega_rad\": " << num(cp.reference.omega)
    << ", \"raan_rad\": " << num(cp.reference.raan) << ", \"x_offset_m\": " << num(cp.xOffset)
    << ", \"e_eq21\": " << num(sc.referenceEq21E) << ", \"period_day\": " << num(secondsToDays(c.period)) << "},\n";
  j << "  \"events\": [";
  for (std::size_t k = 0; k < r.events.size(); ++k) {
    j << (k ? ", " : "") << "{\"type\": " << quoted(sim::toString(r.events[k].kind)) << ", \"t_day\": " << num(secondsToDays(r.events[k].t));
    if (!r.events[k].detail.empty()) j << ", \"detail\": " << quoted(r.events[k].detail);
    j << "}";
  }
  j << "],\n";
  j << "  \"converged\": " << boolJson(c.converged) << ",\n";
  j << "  \"t_converged_day\": " << dayOrNull(c.converged, c.tConverged) << ",\n";
  j << "  \"t_converged_confirmed_day\": " << dayOrNull(c.converged, c.tConfirmed) << ",\n";
  j << "  \"converged_strict\": " << boolJson(c.strictConverged) << ",\n";
  j << "  \"t_converged_strict_day\": " << dayOrNull(c.strictConverged, c.tStrictConverged) << ",\n";
  j << "  \"convergence_criterion\": \"elements about the reference orbit's own origin (r - x_offset x_ACH); trailing "
       "one-orbit mean |a - a_r| < 50 m and |e - e_r| < 0.01 held for one more orbit (strict: 10 m, 0.005); "
       "t_converged_day is the first window's start, t_converged_confirmed_day = that + 2 orbits\",\n";
  j << "  \"final_mean_errors\": " << finalErrorsJson(c) << ",\n";
  j << "  \"r_min_m\": " << num(r.rMin) << ",\n";
  j << "  \"r_max_m\": " << num(r.rMax) << ",\n";
  j << "  \"impact_radius_m\": " << num(cfg.events.impactRadius) << ",\n";
  j << "  \"inside_reference_sphere_evaluations\": " << r.insideReferenceSphereEvaluations << ",\n";
  j << "  \"control_updates\": " << r.control.updates << ",\n";
  j << "  \"alpha_at_limit_fraction\": "
    << num(r.control.updates > 0 ? static_cast<double>(r.control.alphaAtLimit) / static_cast<double>(r.control.updates) : 0.0)
    << ",\n";
  j << "  \"controller_status_counts\": " << statusCountsJson(r.control) << ",\n";
  j << "  \"solver\": {\"method\": " << quoted(nameOf(sim::kIntegratorMethodNames, cfg.integrator.method))
    << ", \"rtol\": " << num(cfg.integrator.rtol) << ", \"atol_position_m\": " << num(cfg.integrator.atolPosition)
    << ", \"atol_velocity_mps\": " << num(cfg.integrator.atolVelocity) << ", \"steps\": " << st.steps
    << ", \"rhs_evals\": " << st.rhsEvals << ", \"error_test_failures\": " << st.errTestFails
    << ", \"nonlinear_iterations\": " << st.nonlinIters << ", \"nonlinear_convergence_failures\": " << st.nonlinConvFails
    << ", \"reinits\": " << st.reinits << ", \"root_evals\": " << st.rootEvals << "},\n";
  j << "  \"config\": {\"control_period_s\": " << num(cfg.controlPeriod) << ", \"output_cadence_s\": " << num(cfg.outputCadence)
    << ", \"controller\": " << quoted(nameOf(kControllerKindNames, sc.controller))
    << ", \"element_origin\": " << quoted(nameOf(control::kElementOriginNames, cp.origin))
    << ", \"angle_derivative\": " << quoted(nameOf(control::kAngleDistanceDerivativeNames, cp.qlaw.angleDerivative))
    << ", \"gravity\": " << quoted(nameOf(sim::kGravityModelNames, cfg.truth.gravity))
    << ", \"gravity_degree\": " << sc.gravityDegree << ", \"solar_tide\": " << boolJson(cfg.truth.solarTide)
    << ", \"srp\": " << boolJson(cfg.truth.srp) << ", \"sigma_m2_per_kg\": " << num(cfg.truth.srpParams.sigma)
    << ", \"alpha_max_deg\": " << num(radToDeg(cp.alphaMax)) << "},\n";
  j << "  \"numerical_error\": " << (r.failed() ? quoted(r.failureMessage()) : "null") << ",\n";
  j << "  \"wall_s\": " << num(r.wallSeconds) << "\n";
  j << "}\n";
  writeFileAtomically(path, j.str());
}

}  // namespace srpgnc::io
