//! srpgnc._core: the pybind11 layer under the Python package `srpgnc` (python/srpgnc/__init__.py
//! is the documented API). Arrays in and out are float64 numpy arrays in SI units; every loop
//! over points runs without the GIL. Bad input raises ValueError with the CLI's message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "srpgnc/sim/number_text.hpp"
#include "srpgnc/control/orbit_controller.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/units.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/gravity/sh_gravity.hpp"
#include "srpgnc/io/bounds.hpp"
#include "srpgnc/io/scenario_keys.hpp"
#include "srpgnc/ephemeris/kepler.hpp"
#include "srpgnc/io/campaign.hpp"
#include "srpgnc/io/campaign_runner.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/run_outputs.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/io/sh_file.hpp"
#include "srpgnc/nav/measurement_models.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/control/energy_removal.hpp"
#include "srpgnc/orbit/stark.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "srpgnc/version.hpp"

namespace py = pybind11;
using namespace srpgnc;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

//! ValueError "name: value V must be <range> unit" unless `v` lies in `range` (the YAML
//! reader's bounds, io/bounds.hpp).
double checked(const char* name, double v, const io::Range& range, const char* unit) {
  if (!std::isfinite(v) || !range.contains(v)) {
    throw py::value_error(std::string(name) + ": value " + srpgnc::sim::numberText(v) + " must be " + range.describe() +
                          " " + unit);
  }
  return v;
}

//! A measurement sigma given from Python: a finite number > 0, ValueError naming `name` otherwise
//! (a string would otherwise be pybind11's RuntimeError).
double positiveNumber(const py::handle& value, const std::string& name) {
  double v = NAN;
  try {
    v = py::cast<double>(value);
  } catch (const py::cast_error&) {
    throw py::value_error(name + ": value " + std::string(py::str(py::repr(value))) + " must be a number > 0");
  }
  if (!std::isfinite(v) || !(v > 0.0))
    throw py::value_error(name + ": value " + srpgnc::sim::numberText(v) + " must be a finite number > 0");
  return v;
}

//! Run a simulation without the GIL, taking it back at each control tick to ask Python for a
//! pending signal: Ctrl-C stops the run and raises KeyboardInterrupt at the next tick.
class PythonSignals final : public sim::SimObserver {
 public:
  bool stopRequested() override {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) interrupted_ = true;  // the handler's exception is now set
    return interrupted_;
  }
  //! Raise the pending exception (KeyboardInterrupt) if a signal stopped the run.
  void raiseIfInterrupted() const {
    if (interrupted_) throw py::error_already_set();
  }

 private:
  bool interrupted_ = false;
};

//! A scenario from a path, or from YAML/JSON text with relative paths against base_dir.
io::Scenario scenarioOf(const std::string& pathOrText, bool isText, const std::string& baseDir) {
  return isText ? io::parseScenario(pathOrText, "(scenario dict)", baseDir) : io::loadScenario(pathOrText);
}

//! Rows of an (N, width) array, or a single (width,) vector as one row; ValueError otherwise.
std::size_t rowsOf(const Array& a, py::ssize_t width, const char* name) {
  if (a.ndim() == 1 && a.shape(0) == width) return 1;
  if (a.ndim() == 2 && a.shape(1) == width) return static_cast<std::size_t>(a.shape(0));
  throw py::value_error(std::string(name) + ": expected an array of shape (N, " + std::to_string(width) + ") or (" +
                        std::to_string(width) + ",)");
}

Array newArray(std::size_t n, py::ssize_t width) { return Array({static_cast<py::ssize_t>(n), width}); }

//! A new 1-D array of n elements. Always through the shape constructor, whose strides come from
//! sizeof(T): pybind11 before 2.12 computes the strides of its count constructor from the
//! dtype's item size, read at numpy 1's offset of PyArray_Descr, which is 0 under numpy 2
//! (every element then aliases the first).
template <class T = double>
py::array_t<T> newVector(std::size_t n) {
  return py::array_t<T>(std::vector<py::ssize_t>{static_cast<py::ssize_t>(n)});
}

std::string rowError(const char* what, std::size_t k, Status st) {
  return std::string(what) + ": row " + std::to_string(k) + ": " + toString(st);
}

py::dict elementsDict(const orbit::OrbitalElements& el) {
  py::dict d;
  d["a_m"] = el.a;
  d["e"] = el.e;
  d["i_rad"] = el.i;
  d["omega_rad"] = el.omega;
  d["raan_rad"] = el.raan;
  d["f_rad"] = el.f;
  return d;
}

py::array_t<double> vec3(const Vec3& v) {
  py::array_t<double> out = newVector(3);
  for (int k = 0; k < 3; ++k) out.mutable_at(k) = v(k);
  return out;
}

//! f(k, row) for every row of an (N, W) array named `name`, without the GIL; ValueError naming
//! the first row whose status f returns is not kOk (with `hint` after it).
template <py::ssize_t W, class F>
void forEachRow(const Array& a, const char* name, const char* hint, F f) {
  const std::size_t n = rowsOf(a, W, name);
  const double* in = a.data();
  Status bad = Status::kOk;
  std::size_t badRow = 0;
  {
    py::gil_scoped_release release;
    for (std::size_t k = 0; k < n; ++k) {
      const Status st = f(k, in + static_cast<std::size_t>(W) * k);
      if (st != Status::kOk && bad == Status::kOk) {
        bad = st;
        badRow = k;
      }
    }
  }
  if (bad != Status::kOk) throw py::value_error(rowError(name, badRow, bad) + hint);
}

//! f(k, point) for every row of r (N, 3).
template <class F>
void forEachPoint(const Array& r, F f) {
  forEachRow<3>(r, "r", "", [&](std::size_t k, const double* p) { return f(k, Vec3(p[0], p[1], p[2])); });
}

//! --- run ---------------------------------------------------------------------------------
py::tuple runScenario(const std::string& pathOrText, bool isText, const std::string& baseDir) {
  io::Scenario sc = scenarioOf(pathOrText, isText, baseDir);
  sc.config.keepSamples = true;
  sim::SimResult result;
  PythonSignals signals;
  {
    py::gil_scoped_release release;
    result = sim::simulate(sc.config, signals);
  }
  signals.raiseIfInterrupted();
  const bool navigation = sc.config.navigation.enabled;
  const auto& columns = io::trajectoryColumns(navigation);
  const std::size_t nNumeric = columns.size() - io::kTrajectoryTextColumns;
  Array table = newArray(result.samples.size(), static_cast<py::ssize_t>(nNumeric));
  std::vector<std::vector<std::string>> text(io::kTrajectoryTextColumns);
  auto t = table.mutable_unchecked<2>();
  for (std::size_t k = 0; k < result.samples.size(); ++k) {
    const std::vector<double> row = io::trajectoryRow(result.samples[k], navigation);
    for (std::size_t j = 0; j < nNumeric; ++j) t(static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(j)) = row[j];
    const auto words = io::trajectoryText(result.samples[k]);
    for (std::size_t j = 0; j < words.size(); ++j) text[j].emplace_back(words[j]);
  }
  return py::make_tuple(columns, table, text, io::summaryJson(sc, result));
}

//! --- campaign ----------------------------------------------------------------------------
py::tuple runCampaign(const std::string& file, long cases, int jobs) {
  io::CampaignSpec spec = io::loadCampaign(file);
  if (cases > 0) spec.cases = std::min(spec.cases, cases);
  io::CampaignRun run;
  {
    py::gil_scoped_release release;  // the one campaign runner of the CLI, in memory (no files)
    io::CampaignRunOptions options;
    options.jobs = jobs;
    run = io::runCampaign(spec, options);
  }
  const std::vector<io::CaseResult>& results = run.results;
  const double wall = run.wall;
  const std::vector<std::string> drawNames = io::drawColumns(spec);
  const std::size_t n = results.size();
  py::dict out;
  py::array_t<long> k = newVector<long>(n);
  Array draws = newArray(n, static_cast<py::ssize_t>(drawNames.size()));
  const auto columns = io::caseNumberColumns();  // the cases.csv columns after `outcome`
  std::vector<std::string> numberNames;
  for (const io::CaseColumn& col : columns) numberNames.emplace_back(col.name);
  Array numbers = newArray(n, static_cast<py::ssize_t>(columns.size()));
  std::vector<std::string> outcome, message;
  for (std::size_t c = 0; c < n; ++c) {
    const io::CaseResult& r = results[c];
    k.mutable_at(static_cast<py::ssize_t>(c)) = r.k;
    for (std::size_t j = 0; j < drawNames.size(); ++j)
      draws.mutable_at(static_cast<py::ssize_t>(c), static_cast<py::ssize_t>(j)) = r.draws[j];
    for (std::size_t j = 0; j < columns.size(); ++j) {
      numbers.mutable_at(static_cast<py::ssize_t>(c), static_cast<py::ssize_t>(j)) = columns[j].value(r);
    }
    outcome.push_back(nameOf(io::kCaseOutcomeNames, r.outcome));
    message.push_back(r.message);
  }
  return py::make_tuple(k, drawNames, draws, numberNames, numbers, outcome, message,
                        io::campaignJson(spec, results, wall, jobs));
}

//! --- gravity -----------------------------------------------------------------------------
class PyShGravity {
 public:
  PyShGravity(const std::string& path, int degree) {
    if (degree < 0 || degree > kMaxGravityDegree) {
      throw py::value_error("degree: value " + std::to_string(degree) + " must be in [0, " +
                            std::to_string(kMaxGravityDegree) + "]");
    }
    const io::ShFile file = io::readShFile(path, degree);
    if (const ParamStatus st = field_.configure(file.coefficients); !st.ok()) {
      throw py::value_error(path + ": " + io::paramStatusText("", st));
    }
  }
  Array acceleration(const Array& r) const {
    Array out = newArray(rowsOf(r, 3, "r"), 3);
    double* o = out.mutable_data();
    forEachPoint(r, [&](std::size_t k, const Vec3& p) {
      Vec3 a;
      const Status st = field_.acceleration(p, a);
      for (int j = 0; j < 3; ++j) o[3 * k + static_cast<std::size_t>(j)] = a(j);
      return st == Status::kInsideReferenceSphere ? Status::kOk : st;  // inside R: the value is still returned
    });
    return out;
  }
  py::array_t<double> potential(const Array& r) const {
    py::array_t<double> out = newVector(rowsOf(r, 3, "r"));
    double* o = out.mutable_data();
    forEachPoint(r, [&](std::size_t k, const Vec3& p) {
      const Status st = field_.potential(p, o[k]);
      return st == Status::kInsideReferenceSphere ? Status::kOk : st;
    });
    return out;
  }
  int degree() const { return field_.degree(); }
  double radius() const { return field_.radius(); }
  double mu() const { return field_.mu(); }

 private:
  gravity::ShGravity<kMaxGravityDegree> field_;
};

class PyPolyhedronGravity {
 public:
  PyPolyhedronGravity(const std::string& path, double mu) {
    checked("mu", mu, io::bounds::kMu_m3ps2, "m^3/s^2");
    io::ScenarioFiles files;
    model_ = files.polyhedron(path, mu, path);
  }
  //! Rows of (potential, ax, ay, az).
  Array evaluate(const Array& r) const {
    Array out = newArray(rowsOf(r, 3, "r"), 4);
    double* o = out.mutable_data();
    forEachPoint(r, [&](std::size_t k, const Vec3& p) {
      gravity::PolyhedronEvaluation ev;
      const Status st = model_->gravity().evaluate(p, ev);
      o[4 * k] = ev.potential;
      for (int j = 0; j < 3; ++j) o[4 * k + 1 + static_cast<std::size_t>(j)] = ev.acceleration(j);
      return st;
    });
    return out;
  }
  double volume() const { return model_->volume(); }
  std::size_t faces() const { return model_->faceCount(); }

 private:
  std::shared_ptr<const ground::PolyhedronModel> model_;
};

//! --- elements ----------------------------------------------------------------------------
Array elementsFromCartesian(const Array& states, double mu) {
  checked("mu", mu, io::bounds::kMu_m3ps2, "m^3/s^2");
  Array out = newArray(rowsOf(states, 6, "states"), 6);
  double* o = out.mutable_data();
  forEachRow<6>(states, "states", " (non-finite, or r x v = 0)", [&](std::size_t k, const double* s) {
    orbit::OrbitalElements el;
    const Status st = orbit::elementsFromCartesian(Vec3(s[0], s[1], s[2]), Vec3(s[3], s[4], s[5]), mu, el);
    const double row[6] = {el.a, el.e, el.i, el.omega, el.raan, el.f};
    std::copy(row, row + 6, o + 6 * k);
    return st == Status::kNonFinite ? st : Status::kOk;  // circular, equatorial: the documented conventions
  });
  return out;
}

//! (n, 6) states in ACH axes -> (n, 3): the Stark margin E* - E (-inf where no energy confines),
//! 1.0 when confined (else 0.0), and the separation constant b1 (orbit/stark.hpp), with the force
//! F along +x_ACH.
Array starkConfinement(const Array& states, double mu, double force) {
  checked("mu", mu, io::bounds::kMu_m3ps2, "m^3/s^2");
  if (!(std::isfinite(force) && force > 0.0)) throw py::value_error("force: must be finite and > 0 m/s^2");
  Array out = newArray(rowsOf(states, 6, "states"), 3);
  double* o = out.mutable_data();
  forEachRow<6>(states, "states", " (non-finite, or r = 0)", [&](std::size_t k, const double* s) {
    const Vec3 r(s[0], s[1], s[2]);
    if (!(r.norm() > 0.0)) return Status::kNonFinite;
    const orbit::StarkConfinement c = orbit::starkConfinement(r, Vec3(s[3], s[4], s[5]), mu, force, Vec3::UnitX());
    const double row[3] = {c.margin, c.confined ? 1.0 : 0.0, c.b1};
    std::copy(row, row + 3, o + 3 * k);
    return Status::kOk;
  });
  return out;
}

//! The elements of one row (a [m], e, i, omega, raan, f [rad]) of an (N, 6) array.
orbit::OrbitalElements elementsOfRow(const double* x) {
  orbit::OrbitalElements el;
  el.a = x[0];
  el.e = x[1];
  el.i = x[2];
  el.omega = x[3];
  el.raan = x[4];
  el.f = x[5];
  return el;
}

Array cartesianFromElements(const Array& elements, double mu) {
  checked("mu", mu, io::bounds::kMu_m3ps2, "m^3/s^2");
  Array out = newArray(rowsOf(elements, 6, "elements"), 6);
  double* o = out.mutable_data();
  forEachRow<6>(elements, "elements", " (needs a(1 - e^2) > 0, e >= 0, 1 + e cos f > 0)",
                [&](std::size_t k, const double* x) {
                  orbit::OrbitalElements el = elementsOfRow(x);
                  el.p = orbit::semiLatusRectum(el.a, el.e);
                  Vec3 r = Vec3::Zero(), v = Vec3::Zero();
                  const bool finite = std::isfinite(el.p) && std::isfinite(el.i) && std::isfinite(el.omega) &&
                                      std::isfinite(el.raan) && std::isfinite(el.f);
                  const Status st = finite ? orbit::cartesianFromElements(el, mu, r, v) : Status::kNonFinite;
                  const double row[6] = {r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
                  std::copy(row, row + 6, o + 6 * k);
                  return st;
                });
  return out;
}

//! [rad] true anomalies of mean anomalies M [rad] on an ellipse of eccentricity e in [0, 1)
//! (the library's Kepler solver, srpgnc/ephemeris/kepler.hpp).
py::array_t<double> trueAnomalyFromMean(const Array& meanAnomaly, double e) {
  checked("e", e, io::Range{0.0, 1.0, false, true}, "");
  const std::size_t n = static_cast<std::size_t>(meanAnomaly.size());
  py::array_t<double> out = newVector(n);
  const double* m = meanAnomaly.data();
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(m[k]))
      throw py::value_error("mean_anomaly: row " + std::to_string(k) + ": must be finite (rad)");
    out.mutable_at(static_cast<py::ssize_t>(k)) =
        ephemeris::trueAnomalyFromEccentric(ephemeris::eccentricAnomalyFromMean(m[k], e), e);
  }
  return out;
}

//! --- SRP ---------------------------------------------------------------------------------
srp::OpticalSrpParams srpParams(const py::dict& d) {
  // The keys, units and bounds of the scenario's spacecraft block (srpgnc/io/scenario_keys.hpp).
  using P = srp::OpticalSrpParams;
  static constexpr std::pair<std::string_view, double P::*> kFields[] = {
      {"sigma_m2_per_kg", &P::sigma}, {"rho", &P::rho},          {"s", &P::s},
      {"eps_front", &P::epsFront},    {"eps_back", &P::epsBack}, {"lambertian", &P::lambertian}};
  srp::OpticalSrpParams p;
  for (const auto& item : d) {
    const std::string key = py::str(item.first);
    double v = 0.0;
    try {
      v = item.second.cast<double>();
    } catch (const py::cast_error&) {
      throw py::value_error("params['" + key + "']: value " + std::string(py::repr(item.second)) + " is not a number");
    }
    const auto* field =
        std::find_if(std::begin(kFields), std::end(kFields), [&](const auto& f) { return f.first == key; });
    if (field == std::end(kFields)) {
      throw py::value_error("params: unknown key '" + key +
                            "' (sigma_m2_per_kg, rho, s, eps_front, eps_back, lambertian)");
    }
    const io::KeySpec& spec = io::scenarioKey("spacecraft." + key);
    const std::string unit = spec.unit == "-" ? "" : std::string(spec.unit);
    p.*(field->second) = spec.toSi * checked(("params['" + key + "']").c_str(), v, *spec.range, unit.c_str());
  }
  return p;
}

//! (n, 6) elements about the centre in ACH axes -> (n,): W [m^2/s^2], the best Stark-energy
//! removal of one orbit inside the cone (control/energy_removal.hpp), for the optics `params`,
//! alpha_max [rad] and g0 [m/s^2].
Array energyRemovalPerOrbit(const Array& elements, double mu, const py::dict& params, double alphaMax, double g0) {
  checked("mu", mu, io::bounds::kMu_m3ps2, "m^3/s^2");
  srp::OpticalSrp srp;
  if (const ParamStatus st = srp.configure(srpParams(params)); !st.ok()) {
    throw py::value_error(io::paramStatusText("params", st));
  }
  control::SrpAttitudeLaw law;
  if (const ParamStatus st = law.configure(srp.coefficients(), alphaMax); !st.ok()) {
    throw py::value_error(io::paramStatusText("alpha_max", st));
  }
  if (!(std::isfinite(g0) && g0 > 0.0)) throw py::value_error("g0: must be finite and > 0 m/s^2");
  Array out = newArray(rowsOf(elements, 6, "elements"), 1);
  double* o = out.mutable_data();
  forEachRow<6>(elements, "elements", " (needs a bound orbit: a > 0, 0 <= e < 1)", [&](std::size_t k, const double* x) {
    control::EnergyRemoval w;
    const Status st = control::energyRemovalPerOrbit(elementsOfRow(x), mu, law, srp.coefficients(), g0, 360, w);
    o[k] = w.perOrbit;
    return st;
  });
  return out;
}

Array opticalSrpAcceleration(const Array& alpha, const Array& beta, const Array& d, const py::dict& params) {
  srp::OpticalSrp model;
  if (const ParamStatus st = model.configure(srpParams(params)); !st.ok()) {
    throw py::value_error(io::paramStatusText("params", st));
  }
  const std::size_t n = static_cast<std::size_t>(alpha.size());
  if (beta.size() != alpha.size() || d.size() != alpha.size())
    throw py::value_error("alpha, beta and d must have the same size");
  Array out = newArray(n, 3);
  const double *a = alpha.data(), *b = beta.data(), *dd = d.data();
  double* o = out.mutable_data();
  for (std::size_t k = 0; k < n; ++k) {
    if (!(a[k] >= 0.0 && a[k] <= kPi / 2.0))
      throw py::value_error("alpha: row " + std::to_string(k) + ": must be in [0, pi/2] rad");
    if (!io::bounds::kSunDistance_m.contains(dd[k]) || !std::isfinite(b[k])) {
      throw py::value_error("d, beta: row " + std::to_string(k) + ": d must be " +
                            io::bounds::kSunDistance_m.describe() + " m, beta finite (rad)");
    }
  }
  {
    py::gil_scoped_release release;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3 acc = model.accelerationACH(a[k], b[k], dd[k]);
      for (int j = 0; j < 3; ++j) o[3 * k + static_cast<std::size_t>(j)] = acc(j);
    }
  }
  return out;
}

//! --- controller --------------------------------------------------------------------------
class PyController {
 public:
  PyController(const std::string& pathOrText, bool isText, const std::string& baseDir) {
    const io::Scenario sc = scenarioOf(pathOrText, isText, baseDir);
    params_ = sc.config.controller;
    if (const ParamStatus st = controller_.configure(params_); !st.ok())
      throw py::value_error(io::paramStatusText("controller", st));
    if (const ParamStatus st = orbit_.configure(sc.config.body.orbit); !st.ok())
      throw py::value_error(io::paramStatusText("heliocentric_orbit", st));
    epoch_ = sc.config.epoch;
    r0_ACH_ = sc.config.r0_ACH;
    v0_ACH_ = sc.config.v0_ACH;
  }

  ephemeris::HeliocentricState sunAt(double t) const {
    if (!std::isfinite(t))
      throw py::value_error("t: value " + srpgnc::sim::numberText(t) + " must be finite (s since the epoch)");
    ephemeris::HeliocentricState s;
    orbit_.evaluate(epoch_.plusSeconds(t), s);
    return s;
  }

  py::dict sunState(double t) const {
    const ephemeris::HeliocentricState s = sunAt(t);
    const frames::AchFrame ach = frames::AchFrame::fromHeliocentricState(s);
    py::dict d;
    d["r_AO_N_m"] = vec3(s.r_AO_N);
    d["v_AO_N_mps"] = vec3(s.v_AO_N);
    d["d_m"] = s.d;
    d["f_rad"] = s.f;
    d["fdot_radps"] = s.fdot;
    py::array_t<double> dcm({3, 3});
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) dcm.mutable_at(i, j) = ach.dcm_ACH_N(i, j);
    d["dcm_ACH_N"] = dcm;
    return d;
  }

  //! The body's heliocentric state from a caller's ephemeris: position and velocity relative to
  //! the Sun in N; d, fdot and f follow (f from the osculating heliocentric orbit).
  static ephemeris::HeliocentricState sunFrom(const py::dict& sun) {
    if (!sun.contains("r_AO_N_m") || !sun.contains("v_AO_N_mps")) {
      throw py::value_error("sun: a dict with r_AO_N_m and v_AO_N_mps (the body relative to the Sun, N axes)");
    }
    const Array r = py::cast<Array>(sun["r_AO_N_m"]), v = py::cast<Array>(sun["v_AO_N_mps"]);
    if (rowsOf(r, 3, "sun['r_AO_N_m']") != 1 || rowsOf(v, 3, "sun['v_AO_N_mps']") != 1)
      throw py::value_error("sun: vectors of shape (3,)");
    ephemeris::HeliocentricState s;
    s.r_AO_N = Vec3(r.data()[0], r.data()[1], r.data()[2]);
    s.v_AO_N = Vec3(v.data()[0], v.data()[1], v.data()[2]);
    s.d = s.r_AO_N.norm();
    s.fdot = s.r_AO_N.cross(s.v_AO_N).norm() / (s.d * s.d);
    orbit::OrbitalElements el;
    if (orbit::elementsFromCartesian(s.r_AO_N, s.v_AO_N, kMuSun, el) == Status::kNonFinite || !(s.d > 0.0)) {
      throw py::value_error("sun: non-finite or degenerate heliocentric state");
    }
    s.f = el.f;
    return s;
  }

  py::dict step(double t, const Array& r_N, const Array& v_N, const py::object& sun) const {
    if (rowsOf(r_N, 3, "r_N") != 1 || rowsOf(v_N, 3, "v_N") != 1)
      throw py::value_error("r_N, v_N: one state of shape (3,)");
    control::ControllerInput in;
    in.r_SA_N = Vec3(r_N.data()[0], r_N.data()[1], r_N.data()[2]);
    in.v_SA_N = Vec3(v_N.data()[0], v_N.data()[1], v_N.data()[2]);
    in.sun = sun.is_none() ? sunAt(t) : sunFrom(py::cast<py::dict>(sun));
    control::ControllerOutput out;
    const Status st = controller_.step(in, out);
    const frames::AchFrame ach = frames::AchFrame::fromHeliocentricState(in.sun);
    py::dict d;
    d["status"] = toString(st);
    d["mode"] = nameOf(control::kControlModeNames, out.mode);
    d["energy_m2ps2"] = out.energy;
    d["alpha_rad"] = out.alpha;
    d["beta_rad"] = out.beta;
    d["n_ACH"] = vec3(out.n_ACH);
    py::array_t<double> q = newVector(4);
    q.mutable_at(0) = out.quat_ACH_P.w();
    q.mutable_at(1) = out.quat_ACH_P.x();
    q.mutable_at(2) = out.quat_ACH_P.y();
    q.mutable_at(3) = out.quat_ACH_P.z();
    d["quat_ACH_P_wxyz"] = q;
    d["chi_ACH"] = vec3(out.chi_ACH);
    d["V"] = out.V;
    d["vdot_control"] = out.vDotControl;
    d["g0_mps2"] = out.g0;
    d["elements"] = elementsDict(out.elements);
    d["elements_status"] = toString(out.elementsStatus);
    py::array_t<double> err = newVector(5);
    for (int k = 0; k < 5; ++k) err.mutable_at(k) = out.elementErrors(k);
    d["element_errors"] = err;
    d["r_ACH_m"] = vec3(out.r_SA_ACH);
    d["v_ACH_mps"] = vec3(out.v_SA_ACH);
    d["a_srp_ACH_mps2"] = vec3(out.a_srp_ACH);
    d["a_srp_N_mps2"] = vec3(ach.dcm_ACH_N.transpose() * out.a_srp_ACH);
    return d;
  }

  double mu() const { return params_.mu; }
  py::dict reference() const {
    py::dict d = elementsDict(params_.reference);
    d["x_offset_m"] = params_.xOffset;
    return d;
  }
  //! Initial state of the scenario in N at t = 0 (r, v).
  py::tuple initialState() const {
    const frames::AchFrame ach = frames::AchFrame::fromHeliocentricState(sunAt(0.0));
    return py::make_tuple(vec3(ach.dcm_ACH_N.transpose() * r0_ACH_), vec3(ach.dcm_ACH_N.transpose() * v0_ACH_));
  }

 private:
  control::ControllerParams params_{};
  control::OrbitController controller_{};
  ephemeris::HeliocentricOrbit orbit_{};
  time::Epoch epoch_{};
  Vec3 r0_ACH_ = Vec3::Zero(), v0_ACH_ = Vec3::Zero();
};

//! --- navigation filter -------------------------------------------------------------------
//! The onboard filter of a scenario's `navigation` block, configured as the simulation does
//! (knowledge model, landmark catalogue, mesh, initial estimate), stepped on the caller's own
//! measurements; the measurement models vectorised over states.
class PyNavigation {
 public:
  PyNavigation(const std::string& pathOrText, bool isText, const std::string& baseDir)
      : sc_(std::make_unique<io::Scenario>(scenarioOf(pathOrText, isText, baseDir))) {
    if (!sc_->config.navigation.enabled) throw py::value_error(sc_->file + ": the scenario has no `navigation` block");
    try {
      dynamics_ = std::make_unique<sim::TruthDynamics>(sc_->config);
      navigation_ = std::make_unique<sim::Navigation>(sc_->config, *dynamics_);
    } catch (const sim::ConfigError& ex) {
      throw py::value_error(sc_->file + ": " + ex.what());
    }
    filter_ = navigation_->filter();
    if (const ParamStatus st = spin_.configure(sc_->config.body.rotation); !st.ok())
      throw py::value_error(io::paramStatusText("body.rotation", st));
  }

  //! The longest span one step() propagates over (the filter integrates it in RK4 steps of at
  //! most navigation.step_s): 30 days, a fraction of a second of work.
  static constexpr double kMaxStepSpan = 30.0 * 86400.0;

  py::dict step(double t, double alpha, double beta, const py::object& bearings, const py::object& ranges,
                const py::object& positions) {
    const double tLast = filter_.estimate().t;
    if (!std::isfinite(t) || t < tLast || t - tLast > kMaxStepSpan) {
      throw py::value_error("t: value " + srpgnc::sim::numberText(t) + " must be finite, at or after the last step (" +
                            srpgnc::sim::numberText(tLast) + " s) and at most 30 days (2592000 s) after it");
    }
    std::vector<nav::Measurement> ms;
    if (!bearings.is_none()) {
      const py::dict b = py::cast<py::dict>(bearings);
      if (!b.contains("landmark") || !b.contains("u_N") || !b.contains("sigma_rad"))
        throw py::value_error("bearings: a dict with landmark (N,), u_N (N, 3) and sigma_rad");
      // The indices as numbers first: a cast to integers would make NaN, 2**32 and 1.9 landmarks.
      const Array landmark = py::cast<Array>(b["landmark"]);
      const Array u = py::cast<Array>(b["u_N"]);
      const std::size_t n = rowsOf(u, 3, "bearings['u_N']");
      if (static_cast<std::size_t>(landmark.size()) != n)
        throw py::value_error("bearings: one landmark index per u_N row");
      const double sigma = positiveNumber(b["sigma_rad"], "bearings['sigma_rad']");
      const std::size_t catalogue = filter_.params().landmarks_B.size();
      for (std::size_t k = 0; k < n; ++k) {
        const double index = landmark.data()[k];
        if (!(index >= 0.0 && index < static_cast<double>(catalogue) && index == std::floor(index))) {
          throw py::value_error("bearings['landmark'][" + std::to_string(k) + "]: value " +
                                srpgnc::sim::numberText(index) + " must be an integer index into the catalogue of " +
                                std::to_string(catalogue) + " landmarks");
        }
        const Vec3 direction(u.data()[3 * k], u.data()[3 * k + 1], u.data()[3 * k + 2]);
        if (!(std::abs(direction.norm() - 1.0) <= 1e-6)) {
          throw py::value_error("bearings['u_N'][" + std::to_string(k) + "]: must be a unit vector (norm " +
                                srpgnc::sim::numberText(direction.norm()) + ")");
        }
        nav::Measurement m;
        m.kind = nav::MeasurementKind::kBearing;
        m.landmark = static_cast<int>(index);
        m.value = direction;
        m.sigma = sigma;
        ms.push_back(m);
      }
    }
    if (!ranges.is_none()) {
      const py::dict r = py::cast<py::dict>(ranges);
      if (!r.contains("range_m") || !r.contains("sigma_m"))
        throw py::value_error("ranges: a dict with range_m (M,) and sigma_m");
      const Array v = py::cast<Array>(r["range_m"]);
      const double sigma = positiveNumber(r["sigma_m"], "ranges['sigma_m']");
      for (py::ssize_t k = 0; k < v.size(); ++k) {
        nav::Measurement m;
        m.kind = nav::MeasurementKind::kRange;
        m.range = v.data()[k];
        m.sigma = sigma;
        ms.push_back(m);
      }
    }
    if (!positions.is_none()) {
      const py::dict p = py::cast<py::dict>(positions);
      if (!p.contains("r_N") || !p.contains("sigma_m"))
        throw py::value_error("positions: a dict with r_N (K, 3) and sigma_m");
      const Array v = py::cast<Array>(p["r_N"]);
      const std::size_t n = rowsOf(v, 3, "positions['r_N']");
      const double sigma = positiveNumber(p["sigma_m"], "positions['sigma_m']");
      for (std::size_t k = 0; k < n; ++k) {
        nav::Measurement m;
        m.kind = nav::MeasurementKind::kPosition;
        m.value = Vec3(v.data()[3 * k], v.data()[3 * k + 1], v.data()[3 * k + 2]);
        m.sigma = sigma;
        ms.push_back(m);
      }
    }
    nav::Estimate e;
    {
      py::gil_scoped_release release;
      (void)filter_.step({t, alpha, beta, ms}, e);
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C during the step
    return estimateDict(e);
  }

  py::dict estimate() const { return estimateDict(filter_.estimate()); }

  //! Unit vectors from each position (N, 3) to landmark k at t, N axes, and the Jacobians of the
  //! residual (N, 2, 3) with its axes (N, 2, 3).
  py::dict predictBearings(double t, const Array& r_N, long landmark) const {
    const std::size_t n = rowsOf(r_N, 3, "r_N");
    const auto& cat = filter_.params().landmarks_B;
    if (landmark < 0 || static_cast<std::size_t>(landmark) >= cat.size())
      throw py::value_error("landmark: index " + std::to_string(landmark) + " outside the catalogue of " +
                            std::to_string(cat.size()));
    const Vec3 l_N = dcmAt(t).transpose() * cat[static_cast<std::size_t>(landmark)];
    Array u = newArray(n, 3);
    py::array_t<double> h({static_cast<py::ssize_t>(n), py::ssize_t{2}, py::ssize_t{3}});
    py::array_t<double> axes({static_cast<py::ssize_t>(n), py::ssize_t{2}, py::ssize_t{3}});
    for (std::size_t k = 0; k < n; ++k) {
      const nav::BearingPrediction b =
          nav::predictBearing(Vec3(r_N.data()[3 * k], r_N.data()[3 * k + 1], r_N.data()[3 * k + 2]), l_N);
      const Eigen::Matrix<double, 2, 3> jac = b.jacobian();
      const auto kk = static_cast<py::ssize_t>(k);
      for (py::ssize_t j = 0; j < 3; ++j) {
        u.mutable_at(kk, j) = b.u_N[j];
        for (py::ssize_t i = 0; i < 2; ++i) {
          h.mutable_at(kk, i, j) = jac(i, j);
          axes.mutable_at(kk, i, j) = i == 0 ? b.e1_N[j] : b.e2_N[j];
        }
      }
    }
    py::dict d;
    d["u_N"] = u;
    d["jacobian"] = h;
    d["axes"] = axes;
    return d;
  }

  //! Altimeter ranges from each position (N, 3) along -r to the mesh at t (NaN where the ray
  //! misses) and their gradients (N, 3) in N axes.
  py::dict predictRanges(double t, const Array& r_N) const {
    const std::size_t n = rowsOf(r_N, 3, "r_N");
    const Mat3 dcm = dcmAt(t);
    py::array_t<double> range = newVector(n);
    Array grad = newArray(n, 3);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3 r(r_N.data()[3 * k], r_N.data()[3 * k + 1], r_N.data()[3 * k + 2]);
      const nav::RangePrediction p =
          nav::predictRange(dcm * r, filter_.params().shapeVertices_B, filter_.params().shapeFaces);
      const Eigen::RowVector3d g = p.dRange_dr_B * dcm;
      const auto kk = static_cast<py::ssize_t>(k);
      range.mutable_at(kk) = p.hit ? p.range : std::numeric_limits<double>::quiet_NaN();
      for (py::ssize_t j = 0; j < 3; ++j)
        grad.mutable_at(kk, j) = p.hit ? g[j] : std::numeric_limits<double>::quiet_NaN();
    }
    py::dict d;
    d["range_m"] = range;
    d["gradient"] = grad;
    return d;
  }

  Array landmarks() const {
    const auto& cat = filter_.params().landmarks_B;
    Array out = newArray(cat.size(), 3);
    for (std::size_t k = 0; k < cat.size(); ++k)
      for (py::ssize_t j = 0; j < 3; ++j) out.mutable_at(static_cast<py::ssize_t>(k), j) = cat[k][j];
    return out;
  }

 private:
  std::unique_ptr<io::Scenario> sc_;
  std::unique_ptr<sim::TruthDynamics> dynamics_;
  std::unique_ptr<sim::Navigation> navigation_;  //!< owns the catalogue and the mesh the filter views
  nav::NavFilter filter_;
  frames::BodyFixedFrame spin_;

  Mat3 dcmAt(double t) const {
    if (!std::isfinite(t)) throw py::value_error("t: must be finite (s since the epoch)");
    return spin_.dcm_ACAF_N(sc_->config.epoch.plusSeconds(t));
  }
  static py::dict estimateDict(const nav::Estimate& e) {
    py::dict d;
    d["t_s"] = e.t;
    py::array_t<double> x = newVector(nav::kNavStates);
    py::array_t<double> p({nav::kNavStates, nav::kNavStates});
    for (int i = 0; i < nav::kNavStates; ++i) {
      x.mutable_at(i) = e.x[i];
      for (int j = 0; j < nav::kNavStates; ++j) p.mutable_at(i, j) = e.P(i, j);
    }
    d["x"] = x;
    d["P"] = p;
    d["r_N_m"] = vec3(e.position());
    d["v_N_mps"] = vec3(e.velocity());
    d["srp_scale"] = e.srpScale();
    d["status"] = toString(e.status);
    d["accepted"] = e.accepted;
    d["rejected"] = e.rejected;
    d["singular"] = e.singular;
    d["nis"] = e.nis;
    d["nis_dof"] = e.nisDof;
    return d;
  }
};

//! --- frozen terminator orbit ---------------------------------------------------------------
py::dict frozenTerminatorOrbit(const std::string& pathOrText, bool isText, const std::string& baseDir) {
  const io::Scenario sc = scenarioOf(pathOrText, isText, baseDir);
  py::dict d = elementsDict(sc.config.controller.reference);
  d["x_offset_m"] = sc.config.controller.xOffset;
  d["e_eq21"] = sc.referenceEq21E;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "srpgnc C++ core (use the srpgnc package, not this module)";
  m.attr("__version__") = kVersionString;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const sim::ConfigError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const io::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const sim::NumericalError& e) {
      PyErr_SetString(PyExc_ArithmeticError, e.what());
    }
  });
  m.def("run_scenario", &runScenario, py::arg("scenario"), py::arg("is_text"), py::arg("base_dir"));
  m.def("run_campaign", &runCampaign, py::arg("file"), py::arg("cases"), py::arg("jobs"));
  m.def("elements_from_cartesian", &elementsFromCartesian, py::arg("states"), py::arg("mu"));
  m.def("cartesian_from_elements", &cartesianFromElements, py::arg("elements"), py::arg("mu"));
  m.def("stark_confinement", &starkConfinement, py::arg("states"), py::arg("mu"), py::arg("force"));
  m.def("energy_removal_per_orbit", &energyRemovalPerOrbit, py::arg("elements"), py::arg("mu"), py::arg("params"),
        py::arg("alpha_max"), py::arg("g0"));
  m.def("optical_srp_acceleration", &opticalSrpAcceleration, py::arg("alpha"), py::arg("beta"), py::arg("d"),
        py::arg("params"));
  m.def("frozen_terminator_orbit", &frozenTerminatorOrbit, py::arg("scenario"), py::arg("is_text"),
        py::arg("base_dir"));
  m.def("true_anomaly_from_mean", &trueAnomalyFromMean, py::arg("mean_anomaly"), py::arg("e"));
  m.def(
      "solar_pressure", [](double d) { return srp::solarPressure(checked("d", d, io::bounds::kSunDistance_m, "m")); },
      py::arg("d"));
  py::class_<PyShGravity>(m, "ShGravity")
      .def(py::init<const std::string&, int>(), py::arg("path"), py::arg("degree"))
      .def("acceleration", &PyShGravity::acceleration, py::arg("r"))
      .def("potential", &PyShGravity::potential, py::arg("r"))
      .def_property_readonly("degree", &PyShGravity::degree)
      .def_property_readonly("radius", &PyShGravity::radius)
      .def_property_readonly("mu", &PyShGravity::mu);
  py::class_<PyPolyhedronGravity>(m, "PolyhedronGravity")
      .def(py::init<const std::string&, double>(), py::arg("path"), py::arg("mu"))
      .def("evaluate", &PyPolyhedronGravity::evaluate, py::arg("r"))
      .def_property_readonly("volume", &PyPolyhedronGravity::volume)
      .def_property_readonly("faces", &PyPolyhedronGravity::faces);
  py::class_<PyNavigation>(m, "NavigationFilter")
      .def(py::init<const std::string&, bool, const std::string&>(), py::arg("scenario"), py::arg("is_text"),
           py::arg("base_dir"))
      .def("step", &PyNavigation::step, py::arg("t"), py::arg("alpha"), py::arg("beta"), py::arg("bearings"),
           py::arg("ranges"), py::arg("positions"))
      .def("estimate", &PyNavigation::estimate)
      .def("predict_bearings", &PyNavigation::predictBearings, py::arg("t"), py::arg("r_N"), py::arg("landmark"))
      .def("predict_ranges", &PyNavigation::predictRanges, py::arg("t"), py::arg("r_N"))
      .def_property_readonly("landmarks_B", &PyNavigation::landmarks);
  py::class_<PyController>(m, "OrbitController")
      .def(py::init<const std::string&, bool, const std::string&>(), py::arg("scenario"), py::arg("is_text"),
           py::arg("base_dir"))
      .def("step", &PyController::step, py::arg("t"), py::arg("r_N"), py::arg("v_N"), py::arg("sun") = py::none())
      .def("sun_state", &PyController::sunState, py::arg("t"))
      .def("initial_state", &PyController::initialState)
      .def_property_readonly("mu", &PyController::mu)
      .def_property_readonly("reference", &PyController::reference);
}
