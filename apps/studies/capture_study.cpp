//! Capture study of the controller variants (docs/control.md): S2's base, insertion errors of a
//! fixed size in N isotropic directions at the reference periapsis, 35 days, 16x16 field; for
//! each variant (angle derivative x element origin) the number captured (bound and converged,
//! judged about the reference origin) and the median convergence time (window start).
//! usage: capture_study [SCENARIO.yaml] [--cases N] [--seed S] [--dv-mmps A,B,...] [--threads T]
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "srpgnc/core/units.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"

using namespace srpgnc;

namespace {
struct Variant {
  control::AngleDistanceDerivative derivative;
  control::ElementOrigin origin;
};
struct Outcome {
  bool captured = false;
  bool escaped = false;
  double tConverged = 0.0;
};

//! Isotropic unit vectors: z uniform in [-1, 1], azimuth uniform (Archimedes).
std::vector<Vec3> isotropicDirections(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> out;
  for (int k = 0; k < n; ++k) {
    const double z = 2.0 * u(rng) - 1.0, phi = kTwoPi * u(rng), s = std::sqrt(1.0 - z * z);
    out.emplace_back(s * std::cos(phi), s * std::sin(phi), z);
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  std::string file = "scenarios/paper/s2_stationkeeping_qlaw.yaml";
  int cases = 40;
  unsigned seed = 1;
  std::vector<double> dvs = {5.0, 8.0};
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--cases" && k + 1 < argc)
      cases = std::atoi(argv[++k]);
    else if (a == "--seed" && k + 1 < argc)
      seed = static_cast<unsigned>(std::atoi(argv[++k]));
    else if (a == "--threads" && k + 1 < argc)
      threads = static_cast<unsigned>(std::atoi(argv[++k]));
    else if (a == "--dv-mmps" && k + 1 < argc) {
      dvs.clear();
      std::stringstream ss(argv[++k]);
      for (std::string v; std::getline(ss, v, ',');) dvs.push_back(std::stod(v));
    } else
      file = a;
  }
  const io::Scenario base = io::loadScenario(file);
  const std::vector<Vec3> dirs = isotropicDirections(cases, seed);
  const Variant variants[] = {{control::AngleDistanceDerivative::kExact, control::ElementOrigin::kCentre},
                              {control::AngleDistanceDerivative::kPaper, control::ElementOrigin::kCentre},
                              {control::AngleDistanceDerivative::kExact, control::ElementOrigin::kShifted},
                              {control::AngleDistanceDerivative::kPaper, control::ElementOrigin::kShifted}};
  // The initial state without the scenario's own insertion error.
  const Vec3 dvBase = base.config.v0_ACH;
  std::printf("%s, %d isotropic directions (seed %u), %.0f d, %u threads\n", file.c_str(), cases, seed,
              secondsToDays(base.config.duration), threads);
  std::printf(
      "| derivative | origin | dv [mm/s] | captured | escaped | median t_conv [d] |\n|---|---|---|---|---|---|\n");
  for (const Variant& v : variants) {
    for (const double dv : dvs) {
      std::vector<Outcome> out(static_cast<std::size_t>(cases));
      std::atomic<int> next{0};
      const auto worker = [&] {
        for (int k; (k = next++) < cases;) {
          sim::SimConfig c = base.config;
          c.keepSamples = false;
          c.controller.qlaw.angleDerivative = v.derivative;
          c.controller.origin = v.origin;
          // Replace the scenario's +y insertion error by dv along the k-th direction.
          const Vec3 nominal = dvBase - Vec3(0.0, 0.005, 0.0);
          c.v0_ACH = nominal + mmpsToMps(dv) * dirs[static_cast<std::size_t>(k)];
          const sim::SimResult r = sim::simulate(c);
          Outcome& o = out[static_cast<std::size_t>(k)];
          o.escaped = !r.events.empty();
          o.captured = r.events.empty() && r.convergence.converged;
          o.tConverged = r.convergence.tConverged;
        }
      };
      std::vector<std::thread> pool;
      for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
      for (std::thread& t : pool) t.join();
      std::vector<double> times;
      int esc = 0;
      for (const Outcome& o : out) {
        if (o.captured) times.push_back(secondsToDays(o.tConverged));
        if (o.escaped) ++esc;
      }
      std::sort(times.begin(), times.end());
      const double median = times.empty()
                                ? NAN
                                : (times.size() % 2 ? times[times.size() / 2]
                                                    : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]));
      std::printf("| %s | %s | %.0f | %zu/%d | %d | %.1f |\n",
                  nameOf(control::kAngleDistanceDerivativeNames, v.derivative),
                  nameOf(control::kElementOriginNames, v.origin), dv, times.size(), cases, esc, median);
      std::fflush(stdout);
    }
  }
  return 0;
}
