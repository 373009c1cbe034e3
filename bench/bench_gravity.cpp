// Gravity kernels: degree-16 spherical harmonics (acceleration, with gradient) and
// the polyhedron model, whose cost grows linearly with the number of faces.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "srpgnc/ground/polyhedron_model.hpp"
#include "srpgnc/io/sh_file.hpp"
#include "srpgnc/gravity/polyhedron_gravity.hpp"
#include "srpgnc/gravity/sh_gravity.hpp"
#include "test_meshes.hpp"

using namespace srpgnc;

namespace {
gravity::ShGravity<16> bennuField(int degree) {
  const io::ShFile f = io::readShFile(std::string(SRPGNC_SOURCE_DIR) + "/data/bennu/bennu_radar_16x16.csv", degree);
  gravity::ShGravity<16> g;
  (void)g.configure(f.coefficients);
  return g;
}
}  // namespace

static void BM_ShAcceleration(benchmark::State& state) {
  const gravity::ShGravity<16> g = bennuField(static_cast<int>(state.range(0)));
  Vec3 r(1200.0, -800.0, 1500.0), a;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(g.acceleration(r, a));
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_ShAcceleration)->Arg(4)->Arg(8)->Arg(16);

// The kernel on Eigen's packets at the target's baseline instruction set (x86-64: SSE2),
// skipping the AVX2 dispatch: what the portable build (SRPGNC_PORTABLE) and a target without
// AVX2 run.
static void BM_ShAccelerationBaselineKernel(benchmark::State& state) {
  const gravity::ShGravity<16> g = bennuField(16);
  Vec3 r(1200.0, -800.0, 1500.0), a;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(gravity::ShGravity<16>::kernelFull(g, r, a));
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_ShAccelerationBaselineKernel);

static void BM_ShAccelerationAndGradient(benchmark::State& state) {
  const gravity::ShGravity<16> g = bennuField(16);
  Vec3 r(1200.0, -800.0, 1500.0), a;
  Mat3 G;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(g.accelerationAndGradient(r, a, G));
    benchmark::DoNotOptimize(G);
  }
}
BENCHMARK(BM_ShAccelerationAndGradient);

static void BM_Polyhedron(benchmark::State& state) {
  const test::TestMesh m = test::ellipsoid(280.0, 270.0, 250.0, static_cast<int>(state.range(0)));
  ground::PolyhedronModel model;
  (void)model.build(m.vertices, m.faces, 4.0);
  const gravity::PolyhedronGravity& poly = model.gravity();
  Vec3 r(1200.0, -800.0, 1500.0), a;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(poly.acceleration(r, a));
    benchmark::DoNotOptimize(a);
  }
  state.counters["faces"] = static_cast<double>(m.faces.size());
  state.counters["ns_per_face"] = benchmark::Counter(
      static_cast<double>(m.faces.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Polyhedron)->Arg(2)->Arg(3)->Arg(4)->Arg(5)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
