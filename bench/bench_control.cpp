// Controller kernels: the attitude law alone and a full step() with each gain.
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

//! step() with each controller option: 0 the paper's Q-law, 1 SRP-aware rates, 2 the escape
//! guard in force (8 mm/s: apoapsis above 4 km). The deadband lives in the caller (ZeroOrderHold).
static void BM_ControllerStepOptions(benchmark::State& state) {
  control::ControllerParams p = test::stationkeepingParams();
  control::ControllerInput in = test::stationkeepingInput();
  const char* label = "paper q-law";
  if (state.range(0) == 1) {
    p.qlaw.bestRates = control::BestCaseRates::kSrpAware;
    label = "srp-aware rates";
  } else if (state.range(0) == 2) {
    p.escapeGuardApoapsis = 4000.0;
    in = test::stationkeepingInput(0.008);
    label = "escape guard active";
  }
  control::OrbitController ctrl;
  (void)ctrl.configure(p);
  control::ControllerOutput out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in);
    benchmark::DoNotOptimize(ctrl.step(in, out));
    benchmark::DoNotOptimize(out);
  }
  state.SetLabel(label);
}
BENCHMARK(BM_ControllerStepOptions)->Arg(0)->Arg(1)->Arg(2);

BENCHMARK_MAIN();
