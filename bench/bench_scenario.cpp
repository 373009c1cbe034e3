// Whole-scenario cost (issue 5): S2 for 35 days with the 16x16 field, tide and SRP, and the same
// with point-mass gravity (the difference is the spherical-harmonic share). Counters: RHS
// evaluations, steps, control updates and the wall time per RHS evaluation.
#include <benchmark/benchmark.h>

#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/frames/body_fixed_frame.hpp"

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

BENCHMARK_MAIN();
