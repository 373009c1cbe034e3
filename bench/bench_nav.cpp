// The navigation filter's step per image (docs/navigation.md): the S2 example's filter
// (scenarios/examples/s2_navigation.yaml: degree-8 field, tide, SRP, one 300 s RK4 step), from
// its state after configure(), stepped 300 s at a time on K bearings (the first K landmarks of
// its catalogue) and, with the second argument 1, one altimeter range cast on the 2692 faces of
// the radar shape. The measurements are those of the filter's own predicted state (the cost of
// the iterated update does not depend on the residual's size once it has settled).
#include <benchmark/benchmark.h>

#include <vector>

#include "srpgnc/io/scenario.hpp"
#include "srpgnc/nav/measurement_models.hpp"
#include "srpgnc/sim/navigation.hpp"

using namespace srpgnc;

static void BM_NavFilterImage(benchmark::State& state) {
  const io::Scenario sc = io::loadScenario(std::string(SRPGNC_SOURCE_DIR) + "/scenarios/examples/s2_navigation.yaml");
  sim::TruthDynamics dynamics(sc.config);
  const sim::Navigation navigation(sc.config, dynamics);
  nav::NavFilter filter = navigation.filter();
  frames::BodyFixedFrame spin;
  (void)spin.configure(sc.config.body.rotation);
  const auto landmarks = static_cast<std::size_t>(state.range(0));
  const bool range = state.range(1) != 0;
  std::vector<nav::Measurement> ms(landmarks + (range ? 1 : 0));
  nav::Estimate e = filter.estimate();
  double t = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    t += 300.0;
    const Mat3 dcm = spin.dcm_ACAF_N(sc.config.epoch.plusSeconds(t));
    const Vec3 r = e.position();  // the measurements of about the state the filter will predict
    for (std::size_t k = 0; k < landmarks; ++k) {
      ms[k].kind = nav::MeasurementKind::kBearing;
      ms[k].landmark = static_cast<int>(k);
      ms[k].sigma = 1e-4;
      ms[k].value = (dcm.transpose() * navigation.landmarksTruth()[k] - r).normalized();
    }
    if (range) {
      nav::Measurement& m = ms.back();
      m.kind = nav::MeasurementKind::kRange;
      m.sigma = 0.5;
      const auto& faces = filter.params().shapeFaces;
      m.range = nav::predictRange(dcm * r, filter.params().shapeVertices_B, faces).range;
    }
    state.ResumeTiming();
    benchmark::DoNotOptimize(filter.step({t, 0.1, 0.2, ms}, e));
    benchmark::DoNotOptimize(e);
  }
  state.SetLabel(std::to_string(landmarks) + " bearings" + (range ? " + 1 range" : ""));
}
BENCHMARK(BM_NavFilterImage)->Args({0, 0})->Args({20, 0})->Args({20, 1})->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
