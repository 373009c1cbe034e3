// Whole-scenario cost: S2 for 35 days with the 16x16 field, tide and SRP, and the same
// with point-mass gravity (the difference is the spherical-harmonic share). Counters: RHS
// evaluations, steps, control updates and the wall time per RHS evaluation.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/dormand_prince.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/frames/body_fixed_frame.hpp"
#include "srpgnc/sim/truth_dynamics.hpp"
#include "srpgnc/sim/zero_order_hold.hpp"

using namespace srpgnc;

static void runScenario(benchmark::State& state, const char* file) {
  const io::Scenario sc = io::loadScenario(std::string(SRPGNC_SOURCE_DIR) + "/scenarios/paper/" + file);
  sim::SimResult r;
  for (auto _ : state) {
    r = sim::simulate(sc.config);
    benchmark::DoNotOptimize(r.samples.data());
  }
  state.counters["rhs_evals"] = static_cast<double>(r.solver.rhsEvals);
  state.counters["steps"] = static_cast<double>(r.solver.steps);
  state.counters["control_updates"] = static_cast<double>(r.control.updates);
  state.counters["ns_per_rhs"] = 1e9 * r.wallSeconds / static_cast<double>(r.solver.rhsEvals);
}

static void BM_S2_35day_16x16(benchmark::State& state) { runScenario(state, "s2_stationkeeping_qlaw.yaml"); }
BENCHMARK(BM_S2_35day_16x16)->Unit(benchmark::kMillisecond)->Iterations(5);
static void BM_S2_35day_point_mass(benchmark::State& state) { runScenario(state, "s2_point_mass.yaml"); }
BENCHMARK(BM_S2_35day_point_mass)->Unit(benchmark::kMillisecond)->Iterations(5);

// Baseline (docs/runner.md): the same closed loop as BM_S2_35day_16x16 without SUNDIALS and
// without outputs: the project's own right-hand side (sim::TruthDynamics: 16x16 field, tide,
// SRP) and controller (sim::ZeroOrderHold), one fixed Dormand-Prince 5(4) step of 300 s per
// control period written here. The ratio of the two in one run is the loop's overhead; the
// counter final_m is the distance of its final state from simulate()'s.
namespace {
using State6 = sim::State6;
// The Dormand & Prince (1980) table (its last stage is the new solution: FSAL).
using sim::dormand_prince::kA;
using sim::dormand_prince::kC;

State6 plainLoop(const sim::SimConfig& c, long& rhsEvals) {
  sim::TruthDynamics dynamics(c);
  sim::ZeroOrderHold hold(c, dynamics);
  const Mat3 dcm_N_ACH = dynamics.at(0.0).dcm_ACH_N.transpose();
  const Vec3 r = dcm_N_ACH * c.r0_ACH, v = dcm_N_ACH * c.v0_ACH;
  State6 y{r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
  double t = 0.0;
  (void)hold.update(t, y);
  std::array<State6, 7> k{};
  for (long tick = 1; t < c.duration; ++tick) {
    const double tTick = std::min(static_cast<double>(tick) * c.controlPeriod, c.duration), h = tTick - t;
    dynamics.beginSegment(t, tTick);
    (void)dynamics.rhs(t, y, k[0]);
    for (int s = 1; s < 7; ++s) {
      State6 ys = y;
      for (int j = 0; j < s; ++j) {
        for (std::size_t i = 0; i < 6; ++i) ys[i] += h * kA[s][j] * k[static_cast<std::size_t>(j)][i];
      }
      (void)dynamics.rhs(t + kC[s] * h, ys, k[static_cast<std::size_t>(s)]);
      if (s == 6) y = ys;  // the 7th stage's argument is the 5th-order solution
    }
    rhsEvals += 7;
    t = tTick;
    (void)hold.update(t, y);
  }
  return y;
}
}  // namespace

static void BM_S2_35day_16x16_plain_loop(benchmark::State& state) {
  const io::Scenario sc =
      io::loadScenario(std::string(SRPGNC_SOURCE_DIR) + "/scenarios/paper/s2_stationkeeping_qlaw.yaml");
  sim::SimConfig reference = sc.config;
  reference.keepSamples = true;
  const sim::SimResult r = sim::simulate(reference);
  State6 y{};
  long evals = 0;
  for (auto _ : state) {
    evals = 0;
    y = plainLoop(sc.config, evals);
    benchmark::DoNotOptimize(y);
  }
  // The loop's final state in ACH against simulate()'s last sample.
  sim::TruthDynamics dynamics(sc.config);
  dynamics.beginSegment(sc.config.duration - sc.config.controlPeriod, sc.config.duration);
  const Vec3 rEnd = dynamics.at(sc.config.duration).dcm_ACH_N * Vec3(y[0], y[1], y[2]);
  state.counters["rhs_evals"] = static_cast<double>(evals);
  state.counters["final_m"] = (rEnd - r.samples.back().r_SA_ACH).norm();
}
BENCHMARK(BM_S2_35day_16x16_plain_loop)->Unit(benchmark::kMillisecond)->Iterations(5);

// Pieces of the right-hand side other than gravity.
static void BM_HeliocentricEvaluate(benchmark::State& state) {
  const io::Scenario sc = io::loadScenario(std::string(SRPGNC_SOURCE_DIR) + "/scenarios/paper/s2_point_mass.yaml");
  ephemeris::HeliocentricOrbit orbit;
  (void)orbit.configure(sc.body.orbit);
  ephemeris::HeliocentricState s;
  double t = 0.0;
  for (auto _ : state) {
    orbit.evaluate(sc.config.epoch.plusSeconds(t), s);
    benchmark::DoNotOptimize(s);
    t += 10.0;
  }
}
BENCHMARK(BM_HeliocentricEvaluate);

static void BM_BodyFrame(benchmark::State& state) {
  const io::Scenario sc = io::loadScenario(std::string(SRPGNC_SOURCE_DIR) + "/scenarios/paper/s2_point_mass.yaml");
  frames::BodyFixedFrame f;
  (void)f.configure(sc.body.rotation);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.dcm_ACAF_N(sc.config.epoch.plusSeconds(t)));
    t += 10.0;
  }
}
BENCHMARK(BM_BodyFrame);

// The truth right-hand side of S2 (16x16 field, tide, SRP) per evaluation with each truth model
// of docs/dynamics.md added: the ratio to `plate` is the model's cost (docs/dynamics.md, the
// targets). As in a run: inside one control segment (the Sun from its Hermite interpolant),
// a new t at every call (the time-only terms recomputed, as at each stage).
namespace {
const char* const kTruthVariants[] = {
    "",                                          // 0: plate
    "truth:\n  shadow: sphere\n",                // 1
    "truth:\n  mass_kg: 1115.4464\n  facets:\n"  // 2: the box-wing (7 facets)
    "    - {area_m2: 9.12, normal: [0, 0, 1], rho: 0.25, s: 0.8, eps_front: 0.85, eps_back: 0.8, two_sided: true}\n"
    "    - {area_m2: 5.9536, normal: [0, 0, 1], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}\n"
    "    - {area_m2: 5.9536, normal: [0, 0, -1], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}\n"
    "    - {area_m2: 7.686, normal: [1, 0, 0], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}\n"
    "    - {area_m2: 7.686, normal: [-1, 0, 0], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}\n"
    "    - {area_m2: 7.686, normal: [0, 1, 0], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}\n"
    "    - {area_m2: 7.686, normal: [0, -1, 0], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}\n",
    "truth:\n  body_light: point\n  bond_albedo: 0.016\n",  // 3
};
}  // namespace

static void BM_TruthRhs(benchmark::State& state) {
  const std::string dir = std::string(SRPGNC_SOURCE_DIR) + "/scenarios/paper";
  std::ifstream in(dir + "/s2_stationkeeping_qlaw.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const io::Scenario sc =
      io::parseScenario(text.str() + kTruthVariants[state.range(0)], "s2_stationkeeping_qlaw.yaml", dir);
  sim::TruthDynamics dynamics(sc.config);
  dynamics.hold(0.0, 0.2, 1.1);
  dynamics.beginSegment(0.0, 300.0);
  sim::State6 y{1200.0, -500.0, 1500.0, 0.01, 0.03, -0.02}, dy{};
  long k = 0;
  for (auto _ : state) {
    const double t = 300.0 * static_cast<double>(++k % 1000) / 1000.0;
    (void)dynamics.rhs(t, y, dy);
    benchmark::DoNotOptimize(dy);
  }
}
BENCHMARK(BM_TruthRhs)->ArgName("model")->DenseRange(0, 3);

BENCHMARK_MAIN();
