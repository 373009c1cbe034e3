// Dynamics kernels per call: tide, SRP force, elements from Cartesian, B matrix, the Stark margin
// and its gradient.
#include <benchmark/benchmark.h>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/gravity/solar_tide.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/orbit/gauss_equations.hpp"
#include "srpgnc/orbit/stark.hpp"
#include "srpgnc/srp/optical_srp.hpp"

using namespace srpgnc;

static void BM_SolarTide(benchmark::State& state) {
  Vec3 r(1200.0, -500.0, 900.0);
  const Vec3 sun(0.8971 * kAstronomicalUnit, 1e9, 0.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(gravity::solarTidalAcceleration(kMuSun, r, sun));
  }
}
BENCHMARK(BM_SolarTide);

static void BM_SrpForce(benchmark::State& state) {
  srp::OpticalSrp srp;
  (void)srp.configure({1.0 / 74.0, 0.5, 2.0 / 3.0, 0.8, 0.8, kLambertianCoefficient});
  double alpha = 0.2, beta = 1.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(alpha);
    benchmark::DoNotOptimize(beta);
    benchmark::DoNotOptimize(srp.accelerationACH(alpha, beta, 1.34e11));
  }
}
BENCHMARK(BM_SrpForce);

static void BM_ElementsFromCartesian(benchmark::State& state) {
  Vec3 r(167.8, 0.0, -1858.6), v(0.0, 0.053, 0.0);
  orbit::OrbitalElements el;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(orbit::elementsFromCartesian(r, v, 4.0, el));
    benchmark::DoNotOptimize(el);
  }
}
BENCHMARK(BM_ElementsFromCartesian);

static void BM_GaussMatrixAch(benchmark::State& state) {
  orbit::OrbitalElements el{2707.0, 0.31, 1.48, -1.57, 1.57, 0.4, 0.0};
  Mat53 B;
  for (auto _ : state) {
    benchmark::DoNotOptimize(el);
    benchmark::DoNotOptimize(orbit::gaussMatrixAch(el, 4.0, B));
    benchmark::DoNotOptimize(B);
  }
}
BENCHMARK(BM_GaussMatrixAch);

static void BM_StarkConfinement(benchmark::State& state) {
  Vec3 r(167.8, 300.0, -1858.6), v(0.001, 0.047, 0.002);  // confined (margin > 0): the full path
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    const orbit::StarkConfinement c = orbit::starkConfinement(r, v, 4.0, 1.1e-7, Vec3::UnitX());
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(orbit::starkMarginGradientV(r, v, Vec3::UnitX(), c));
  }
}
BENCHMARK(BM_StarkConfinement);

BENCHMARK_MAIN();
