#include "simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "input_error.hpp"
#include "mesh_file.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/frames/body_fixed_frame.hpp"
#include "srpgnc/gravity/point_mass.hpp"
#include "srpgnc/gravity/polyhedron_gravity.hpp"
#include "srpgnc/gravity/shape_harmonics.hpp"
#include "srpgnc/gravity/solar_tide.hpp"
#include "srpgnc/gravity/sh_gravity.hpp"

namespace srpgnc::app {

namespace {

struct ResolvedOrbit {
  orbit::OrbitalElements elements;  //!< about its origin (ACH axes)
  double xOffset = 0.0;
  double eq21E = 0.0;
};

ResolvedOrbit resolveOrbit(const OrbitSpec& spec, const Scenario& sc, const srp::OpticalSrp& srp, double d0,
                           const std::string& what) {
  ResolvedOrbit out;
  if (!spec.frozen) {
    out.elements = spec.elements;
    out.xOffset = spec.xOffset;
    return out;
  }
  control::FrozenOrbitParams p;
  p.a = spec.a;
  p.g0 = srp.g0(d0);
  p.sunDistance = d0;
  p.coefficientSum = srp.coefficients().sum();
  p.mu = sc.body.mu;
  p.aSb = sc.body.orbit.a;
  p.eSb = sc.body.orbit.e;
  p.form = spec.form;
  control::FrozenOrbitDesign design;
  if (const ParamStatus st = control::FrozenTerminatorOrbit::design(p, design); !st.ok()) {
    throw InputError(sc.file + ": " + what + ": frozen orbit design failed: " + st.field + " " + st.rule);
  }
  out.eq21E = design.elements.e;
  const double e = spec.eccentricity.value_or(design.elements.e);
  out.elements = control::FrozenTerminatorOrbit::terminatorElements(spec.a, e);
  out.xOffset = control::FrozenTerminatorOrbit::xOffset(spec.a, e, p.g0, p.coefficientSum, sc.body.mu);
  return out;
}

//! Everything the right-hand side needs, evaluated without allocation.
struct Dynamics {
  const Scenario* sc = nullptr;
  ephemeris::HeliocentricOrbit helio;
  frames::BodyFixedFrame spin;
  srp::OpticalSrp srp;
  gravity::ShGravity<kMaxGravityDegree> sh;
  gravity::PolyhedronGravity poly;
  double alpha = 0.0, beta = 0.0;  //!< command held (zero-order hold)

  [[nodiscard]] time::Epoch epochAt(double t) const { return sc->epoch.plusSeconds(t); }

  //! Time-only quantities, cached for the last t: CVODE's corrector evaluates the right-hand
  //! side several times at the same t, and the Sun and the body spin depend on t only.
  struct TimeCache {
    double t = std::numeric_limits<double>::quiet_NaN();
    ephemeris::HeliocentricState sun;
    Mat3 dcm_ACH_N = Mat3::Identity();
    Mat3 dcm_ACAF_N = Mat3::Identity();
  };
  mutable TimeCache cache;

  const TimeCache& at(double t) const {
    if (t != cache.t) {
      const time::Epoch epoch = epochAt(t);
      helio.evaluate(epoch, cache.sun);
      cache.dcm_ACH_N = frames::AchFrame::fromHeliocentricState(cache.sun).dcm_ACH_N;
      if (sc->gravity != GravityModel::kPointMass) cache.dcm_ACAF_N = spin.dcm_ACAF_N(epoch);
      cache.t = t;
    }
    return cache;
  }

  void acceleration(double t, const Vec3& r_N, Vec3& a_N) const {
    const TimeCache& c = at(t);
    // Gravity of the body in ACAF.
    switch (sc->gravity) {
      case GravityModel::kPointMass:
        a_N = gravity::pointMassAcceleration(sc->body.mu, r_N);
        break;
      case GravityModel::kSphericalHarmonics: {
        Vec3 a = Vec3::Zero();
        (void)sh.acceleration(c.dcm_ACAF_N * r_N, a);  // inside the reference sphere: impact event first
        a_N = c.dcm_ACAF_N.transpose() * a;
        break;
      }
      case GravityModel::kPolyhedron:
        a_N = c.dcm_ACAF_N.transpose() * poly.acceleration(c.dcm_ACAF_N * r_N);
        break;
    }
    if (sc->solarTide) a_N += gravity::solarTidalAcceleration(helio.elements().muSun, r_N, c.sun.r_AO_N);
    if (sc->srpEnabled) a_N += c.dcm_ACH_N.transpose() * srp.accelerationACH(alpha, beta, c.sun.d);
  }
};

}  // namespace

Convergence analyseConvergence(const std::vector<Sample>& samples, double aRef, double eRef, double period, double tolA,
                               double tolE, double strictTolA, double strictTolE) {
  Convergence c;
  c.period = period;
  if (samples.size() < 3) return c;
  const double dt = samples[1].t - samples[0].t;
  const std::size_t w = static_cast<std::size_t>(std::llround(period / dt));
  if (w < 1 || samples.size() <= w) return c;
  // Trailing means over (j - w, j] for j >= w.
  std::vector<double> meanA(samples.size(), 0.0), meanE(samples.size(), 0.0);
  double sa = 0.0, se = 0.0;
  for (std::size_t j = 0; j < samples.size(); ++j) {
    sa += samples[j].elements.a;
    se += samples[j].elements.e;
    if (j >= w) {
      sa -= samples[j - w].elements.a;
      se -= samples[j - w].elements.e;
      meanA[j] = sa / static_cast<double>(w);
      meanE[j] = se / static_cast<double>(w);
    }
  }
  const auto first = [&](double ta, double te, bool& ok, double& t) {
    std::size_t run = 0;
    for (std::size_t j = w; j < samples.size(); ++j) {
      const bool inside = std::abs(meanA[j] - aRef) < ta && std::abs(meanE[j] - eRef) < te;
      run = inside ? run + 1 : 0;
      if (run == w + 1) {  // held from j - w to j: one more orbit
        ok = true;
        t = samples[j - w].t - period;  // the first window's start
        return;
      }
    }
  };
  first(tolA, tolE, c.converged, c.tConverged);
  c.tConfirmed = c.tConverged + 2.0 * period;
  first(strictTolA, strictTolE, c.strictConverged, c.tStrictConverged);
  c.finalMeanAvailable = true;
  c.finalMeanDa = meanA.back() - aRef;
  c.finalMeanDe = meanE.back() - eRef;
  return c;
}

SimulationResult simulate(const Scenario& sc, const Progress& progress) {
  const auto wallStart = std::chrono::steady_clock::now();
  SimulationResult res;
  Dynamics dyn;
  dyn.sc = &sc;
  if (const ParamStatus st = dyn.helio.configure(sc.body.orbit); !st.ok()) {
    throw InputError(sc.body.file + ": heliocentric_orbit." + st.field + " " + st.rule);
  }
  if (const ParamStatus st = dyn.spin.configure(sc.body.rotation); !st.ok()) {
    throw InputError(sc.body.file + ": pole." + st.field + " " + st.rule);
  }
  if (const ParamStatus st = dyn.srp.configure(sc.srp); !st.ok()) {
    throw InputError(sc.file + ": spacecraft." + st.field + " " + st.rule);
  }
  if (sc.gravity == GravityModel::kSphericalHarmonics) {
    if (const ParamStatus st = dyn.sh.configure(sc.shField->coefficients); !st.ok()) {
      throw InputError(sc.gravityFile + ": " + st.field + " " + st.rule);
    }
  } else if (sc.gravity == GravityModel::kPolyhedron) {
    Mesh mesh = loadMesh(sc.gravityFile);
    // The dynamics are centred on the centre of mass (as the coefficient files are): move the
    // mesh origin there.
    const Vec3 centroid = gravity::massProperties(mesh.vertices, mesh.faces).centroid;
    for (Vec3& v : mesh.vertices) v -= centroid;
    const gravity::MeshCheck check = dyn.poly.build(mesh.vertices, mesh.faces, sc.body.mu);
    if (check.status != Status::kOk) throw InputError(sc.gravityFile + ": " + check.problem);
  }

  ephemeris::HeliocentricState s0;
  dyn.helio.evaluate(sc.epoch, s0);
  res.dEpoch = s0.d;
  res.g0Epoch = dyn.srp.g0(s0.d);
  const frames::AchFrame ach0 = frames::AchFrame::fromHeliocentricState(s0);

  const ResolvedOrbit ref = resolveOrbit(sc.reference, sc, dyn.srp, s0.d, "reference");
  res.reference = ref.elements;
  res.referenceXOffset = ref.xOffset;
  res.referenceEq21E = ref.eq21E;

  // Initial state in ACH, then N.
  Vec3 r0 = sc.r0_ACH, v0 = sc.v0_ACH;
  if (sc.initialKind != Scenario::InitialKind::kCartesian) {
    const ResolvedOrbit init = resolveOrbit(sc.initialOrbit, sc, dyn.srp, s0.d, "initial_state.orbit");
    orbit::OrbitalElements el = init.elements;
    if (sc.initialKind == Scenario::InitialKind::kFrozenPeriapsisPlusDv) el.f = 0.0;
    if (orbit::cartesianFromElements(el, sc.body.mu, r0, v0) != Status::kOk) {
      throw InputError(sc.file + ": initial_state: the elements do not give a valid state");
    }
    r0 += Vec3(init.xOffset, 0.0, 0.0);
  }
  v0 += sc.dv_ACH;
  (void)orbit::elementsFromCartesian(r0, v0, sc.body.mu, res.initialCentre);

  control::ControllerParams cp = sc.controllerParams;
  cp.mu = sc.body.mu;
  cp.srp = sc.srp;
  cp.alphaMax = sc.alphaMax;
  cp.reference = ref.elements;
  cp.xOffset = ref.xOffset;
  control::OrbitController ctrl;
  if (const ParamStatus st = ctrl.configure(cp); !st.ok()) {
    throw InputError(sc.file + ": controller/reference: " + st.field + " " + st.rule);
  }
  {
    const Vec3 origin = cp.origin == control::ElementOrigin::kShifted ? Vec3(ref.xOffset, 0, 0) : Vec3::Zero();
    (void)orbit::elementsFromCartesian(r0 - origin, v0, sc.body.mu, res.initialController);
  }
  res.rImpact = sc.impactRadius == ImpactRadius::kMean ? sc.body.radiusMean : sc.body.radiusCircumscribing;
  if (r0.norm() <= res.rImpact) throw InputError(sc.file + ": initial_state: the spacecraft starts inside the body");

  State6 y{};
  {
    const Vec3 rN = ach0.dcm_ACH_N.transpose() * r0, vN = ach0.dcm_ACH_N.transpose() * v0;
    for (int k = 0; k < 3; ++k) {
      y[static_cast<std::size_t>(k)] = rN(k);
      y[static_cast<std::size_t>(k + 3)] = vN(k);
    }
  }

  const double mu = sc.body.mu;
  const auto rhs = [&dyn](double t, const State6& x, State6& dx) {
    const Vec3 r(x[0], x[1], x[2]);
    Vec3 a = Vec3::Zero();
    dyn.acceleration(t, r, a);
    dx = {x[3], x[4], x[5], a.x(), a.y(), a.z()};
    return 0;
  };
  const int nRoots = sc.escapeOnPositiveEnergy ? 3 : 2;
  const double rImpact = res.rImpact, rEscape = sc.escapeRadius;
  const auto roots = [mu, rImpact, rEscape, nRoots](double, const State6& x, double* g) {
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    g[0] = r - rImpact;
    g[1] = rEscape - r;
    if (nRoots > 2) g[2] = -(0.5 * (x[3] * x[3] + x[4] * x[4] + x[5] * x[5]) - mu / r);
  };
  CvodeIntegrator integrator(sc.integrator, rhs, nRoots, roots);

  control::ControllerOutput held;  // the command in force and the chi it came from
  const auto controllerInput = [&](double t, const State6& x) {
    control::ControllerInput in;
    in.t = sc.epoch.plusSeconds(t);
    dyn.helio.evaluate(in.t, in.sun);
    in.r_SA_N = Vec3(x[0], x[1], x[2]);
    in.v_SA_N = Vec3(x[3], x[4], x[5]);
    return in;
  };
  const auto update = [&](double t, const State6& x) {
    const Status st = ctrl.step(controllerInput(t, x), held);
    ++res.controlUpdates;
    const std::size_t k = st == Status::kOk ? 0 : st == Status::kNoControlAuthority ? 1 : st == Status::kSingularElements ? 2 : 3;
    ++res.controllerStatusCounts[k];
    if (sc.controller != Scenario::ControllerKind::kNone && held.alpha >= sc.alphaMax * (1.0 - 1e-12)) ++res.alphaAtLimit;
    dyn.alpha = held.alpha;
    dyn.beta = held.beta;
  };
  const auto sample = [&](double t, const State6& x) {
    const control::ControllerInput in = controllerInput(t, x);
    control::ControllerOutput now;
    const Status st = ctrl.step(in, now);
    Sample s;
    s.t = t;
    s.r_ACH = now.r_SA_ACH;
    s.v_ACH = now.v_SA_ACH;
    s.elements = now.elements;
    s.elementsStatus = now.elementsStatus;
    s.alpha = held.alpha;
    s.beta = held.beta;
    s.chi = held.chi_ACH;
    s.V = (st == Status::kOk || st == Status::kNoControlAuthority) ? now.V : 0.0;
    // Control part of dV/dt at this state under the command in force.
    s.vDotControl = -now.chi_ACH.dot(dyn.srp.accelerationACH(held.alpha, held.beta, in.sun.d));
    s.dSun = in.sun.d;
    s.g0 = now.g0;
    s.energy = 0.5 * s.v_ACH.squaredNorm() - mu / s.r_ACH.norm();
    res.samples.push_back(s);
  };

  // Main loop: control ticks with zero-order hold; outputs at the cadence in between.
  double t = 0.0;
  integrator.reset(t, y);
  update(t, y);
  sample(t, y);
  long tick = 0;
  long nextOutput = 1;
  bool stopped = false;
  try {
    while (!stopped && t < sc.duration) {
      const double tTick = std::min(static_cast<double>(tick + 1) * sc.controlPeriod, sc.duration);
      while (!stopped) {
        const double tOut = static_cast<double>(nextOutput) * sc.outputCadence;
        const double target = std::min(tOut, tTick);
        double tr = 0.0;
        const CvodeIntegrator::Outcome outcome = integrator.advance(target, tTick, tr, y);
        t = tr;
        if (outcome == CvodeIntegrator::Outcome::kRoot) {
          const auto& found = integrator.rootsFound();
          const char* names[3] = {"impact", "escape_radius", "escape_energy"};
          for (int k = 0; k < nRoots; ++k) {
            if (found[static_cast<std::size_t>(k)] != 0) res.events.push_back({names[k], t, ""});
          }
          sample(t, y);
          stopped = true;
          break;
        }
        if (std::abs(t - tOut) <= 1e-9 * std::max(1.0, tOut)) {
          sample(t, y);
          ++nextOutput;
        }
        if (std::abs(t - tTick) <= 1e-9 * std::max(1.0, tTick)) break;
      }
      if (stopped || t >= sc.duration * (1.0 - 1e-15)) break;
      ++tick;
      update(t, y);
      integrator.reset(t, y);  // the right-hand side jumps: restart the multistep history
      if (progress) progress(t);
    }
    if (!stopped && (res.samples.empty() || res.samples.back().t < t - 1e-9)) sample(t, y);  // final state
  } catch (const NumericalError& ex) {
    res.numericalError = ex.what();
    res.events.push_back({"numerical_failure", t, ex.what()});
  }
  res.stats = integrator.stats();
  res.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return res;
}

}  // namespace srpgnc::app
