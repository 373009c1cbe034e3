// Controller kernels (issue 4): the attitude law alone and a full step() with each gain.
#include <benchmark/benchmark.h>

#include "controller_fixture.hpp"

using namespace srpgnc;

static void BM_AttitudeLaw(benchmark::State& state) {
  control::OrbitController ctrl;
  (void)ctrl.configure(test::stationkeepingParams());
  Vec3 chi(0.3, -1.2, 0.8);
  control::AttitudeCommand cmd;
  for (auto _ : state) {
    benchmark::DoNotOptimize(chi);
    benchmark::DoNotOptimize(ctrl.attitudeLaw().solve(chi, cmd));
    benchmark::DoNotOptimize(cmd);
    chi.x() = -chi.x();  // alternate between the two branches of the law
  }
}
BENCHMARK(BM_AttitudeLaw);

static void BM_ControllerStep(benchmark::State& state) {
  control::ControllerParams p = test::stationkeepingParams();
  p.gain = state.range(0) == 0 ? control::GainKind::kQlaw : control::GainKind::kConstant;
  control::OrbitController ctrl;
  (void)ctrl.configure(p);
  control::ControllerInput in = test::stationkeepingInput();
  control::ControllerOutput out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    benchmark::DoNotOptimize(ctrl.step(in, out));
    benchmark::DoNotOptimize(out);
  }
  state.SetLabel(state.range(0) == 0 ? "qlaw" : "constant");
}
BENCHMARK(BM_ControllerStep)->Arg(0)->Arg(1);

BENCHMARK_MAIN();
