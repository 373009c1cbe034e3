//! Work-precision study of the integrators (docs/runner.md): S2's own command sequence replayed
//! open loop (so every method integrates the same dynamics), final position against a converged
//! reference (Fehlberg 7(8) at fixed 15 s steps, checked against 7.5 s), right-hand-side
//! evaluations and wall time for each method and tolerance; then the closed loop of each method
//! at its default tolerance against the closed-loop reference, and the control period.
//! usage: work_precision [SCENARIO.yaml] [--csv FILE]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "srpgnc/core/units.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"

using namespace srpgnc;
using Method = sim::IntegratorOptions::Method;

namespace {
class CommandRecorder final : public sim::SimObserver {
 public:
  std::vector<std::array<double, 2>> commands;
  void onControlUpdate(double, const control::ControllerOutput& out) override {
    commands.push_back({out.alpha, out.beta});
  }
};

sim::IntegratorOptions options(Method m, double rtol, double fixedStep = 0.0) {
  sim::IntegratorOptions o;
  o.method = m;
  o.rtol = rtol;
  // Absolute tolerances scaled with rtol as the defaults are (1e-7 m and 1e-12 m/s at 1e-10).
  o.atolPosition = 1e3 * rtol;
  o.atolVelocity = 1e-2 * rtol;
  o.fixedStep = fixedStep;
  o.maxSteps = 10000000;
  return o;
}

struct Run {
  Vec3 r = Vec3::Zero();
  long rhs = 0;
  double wall = 0.0;
  bool ok = false;
  double tConv = NAN;
};

Run run(sim::SimConfig c, const sim::IntegratorOptions& o) {
  c.integrator = o;
  c.keepSamples = true;
  Run out;
  const sim::SimResult res = sim::simulate(c);
  out.ok = !res.failed() && !res.samples.empty();
  if (out.ok) out.r = res.samples.back().r_SA_ACH;
  out.rhs = res.solver.rhsEvals;
  out.wall = res.wallSeconds;
  out.tConv = res.convergence.converged ? secondsToDays(res.convergence.tConverged) : NAN;
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  std::string file = "scenarios/paper/s2_stationkeeping_qlaw.yaml", csvPath = "work_precision.csv";
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--csv" && k + 1 < argc)
      csvPath = argv[++k];
    else
      file = a;
  }
  const io::Scenario sc = io::loadScenario(file);
  sim::SimConfig base = sc.config;
  // 1. S2's command sequence from the closed loop (reference integrator).
  CommandRecorder rec;
  sim::SimConfig closed = base;
  closed.integrator = options(Method::kErkFehlberg78, 1e-10, 15.0);
  (void)sim::simulate(closed, rec);
  sim::SimConfig open = base;
  open.commandSchedule = std::make_shared<const std::vector<std::array<double, 2>>>(rec.commands);
  // 2. Converged open-loop reference, checked by halving its step.
  const Run ref = run(open, options(Method::kErkFehlberg78, 1e-10, 15.0));
  const Run refHalf = run(open, options(Method::kErkFehlberg78, 1e-10, 7.5));
  std::printf("%s: %zu commands; reference fehlberg78 at 15 s vs 7.5 s: %.2e m\n", file.c_str(), rec.commands.size(),
              (ref.r - refHalf.r).norm());
  FILE* csv = std::fopen(csvPath.c_str(), "w");
  if (csv == nullptr) return 2;
  std::fprintf(csv, "method,rtol,fixed_step_s,rhs_evals,wall_s,error_m\n");
  std::printf("\nOpen-loop replay, final position error at %.0f d:\n\n", secondsToDays(base.duration));
  std::printf("| method | rtol / step | RHS evaluations | wall [s] | error [m] |\n|---|---|---|---|---|\n");
  const Method adaptive[] = {Method::kCvodeAdams, Method::kCvodeBdf,    Method::kDp54,
                             Method::kErkDp54,    Method::kErkVerner65, Method::kErkFehlberg78};
  for (const Method m : adaptive) {
    for (const double rtol : {1e-8, 1e-9, 1e-10, 1e-11, 1e-12}) {
      const Run r = run(open, options(m, rtol));
      const double err = r.ok ? (r.r - ref.r).norm() : NAN;
      std::printf("| %s | %.0e | %ld | %.3f | %.2e |\n", nameOf(sim::kIntegratorMethodNames, m), rtol, r.rhs, r.wall,
                  err);
      std::fprintf(csv, "%s,%g,0,%ld,%g,%g\n", nameOf(sim::kIntegratorMethodNames, m), rtol, r.rhs, r.wall, err);
      std::fflush(stdout);
    }
  }
  for (const double h : {150.0, 60.0, 30.0}) {
    const Run r = run(open, options(Method::kRk4, 0.0, h));
    const double err = r.ok ? (r.r - ref.r).norm() : NAN;
    std::printf("| rk4 | %.0f s | %ld | %.3f | %.2e |\n", h, r.rhs, r.wall, err);
    std::fprintf(csv, "rk4,0,%g,%ld,%g,%g\n", h, r.rhs, r.wall, err);
  }
  std::fclose(csv);
  // 3. Closed loop: each method at the default tolerances against the closed-loop reference.
  const Run closedRef = run(base, options(Method::kErkFehlberg78, 1e-10, 15.0));
  std::printf("\nClosed loop at rtol 1e-10 (atol 1e-7 m, 1e-12 m/s) against fehlberg78 at 15 s:\n\n");
  std::printf(
      "| method | RHS evaluations | wall [s] | final position difference [m] | t_conv [d] |\n|---|---|---|---|---|\n");
  for (const Method m : adaptive) {
    const Run r = run(base, options(m, 1e-10));
    std::printf("| %s | %ld | %.3f | %.2e | %.2f |\n", nameOf(sim::kIntegratorMethodNames, m), r.rhs, r.wall,
                (r.r - closedRef.r).norm(), r.tConv);
  }
  // 4. The control period, with the default method.
  std::printf("\nControl period (dp54, rtol 1e-10), closed loop:\n\n");
  std::printf("| control period [s] | RHS evaluations | wall [s] | t_conv [d] |\n|---|---|---|---|\n");
  for (const double period : {60.0, 300.0, 1800.0}) {
    sim::SimConfig c = base;
    c.controlPeriod = period;
    const Run r = run(c, options(Method::kDp54, 1e-10));
    std::printf("| %.0f | %ld | %.3f | %.2f |\n", period, r.rhs, r.wall, r.tConv);
  }
  return 0;
}
