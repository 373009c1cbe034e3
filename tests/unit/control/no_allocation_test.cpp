// Oracle: counting allocators. Every C++ allocation (global operator new) and, outside the
// sanitizer builds, every C allocation (malloc, calloc, realloc, posix_memalign, aligned_alloc,
// memalign: Eigen's dynamic matrices go through std::malloc) is counted. The counters are first
// shown to catch deliberate allocations (a std::vector, an Eigen::MatrixXd); then configure()
// and many step() calls over every path of step() must allocate nothing: both element origins,
// both angle derivatives, the constant gain, the penalty (W_p > 0), control disabled, no control
// authority, singular elements, non-finite input and an unconfigured controller.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "controller_fixture.hpp"
#include "srpgnc/nav/nav_filter.hpp"
#include "test_meshes.hpp"

namespace {
std::atomic<long> gNew{0};
std::atomic<long> gMalloc{0};
}  // namespace

// GCC 12 at -O1 with the sanitizers sees the replaced new and delete as a mismatched pair
// (-Wmismatched-new-delete): both sides are this file's, malloc and free.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
  gNew.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  gNew.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCountsMalloc = false;  // AddressSanitizer owns malloc
#else
constexpr bool kCountsMalloc = true;
// glibc's own entry points, to which the counting versions forward.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t n) {
  gMalloc.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  gMalloc.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  gMalloc.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* memalign(std::size_t align, std::size_t n) {
  gMalloc.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(align, n);
}
void* aligned_alloc(std::size_t align, std::size_t n) {
  gMalloc.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(align, n);
}
int posix_memalign(void** out, std::size_t align, std::size_t n) {
  gMalloc.fetch_add(1, std::memory_order_relaxed);
  *out = __libc_memalign(align, n);
  return *out != nullptr ? 0 : 12;  // ENOMEM
}
}
#endif

using namespace srpgnc;

namespace {
long allocations() { return gNew.load() + gMalloc.load(); }
}  // namespace

TEST(NoAllocation, CountersCatchDeliberateAllocations) {
  long before = gNew.load();
  std::vector<double>* v = new std::vector<double>(16, 1.0);
  EXPECT_GE(gNew.load() - before, 2);  // the vector object and its buffer
  delete v;
  if (!kCountsMalloc) GTEST_SKIP() << "malloc is not counted under AddressSanitizer";
  before = gMalloc.load();
  {
    Eigen::MatrixXd m = Eigen::MatrixXd::Random(12, 12);  // Eigen's heap goes through std::malloc
    EXPECT_GT(m.norm(), 0.0);
  }
  EXPECT_GE(gMalloc.load() - before, 1);
  before = gMalloc.load();
  void* p = std::malloc(64);
  std::free(p);
  EXPECT_EQ(gMalloc.load() - before, 1);
}

TEST(NoAllocation, EveryPathOfStepAllocatesNothing) {
  using namespace control;
  const ControllerParams base = test::stationkeepingParams();
  std::vector<ControllerParams> variants;
  for (const ElementOrigin origin : {ElementOrigin::kCentre, ElementOrigin::kShifted}) {
    for (const AngleDistanceDerivative d : {AngleDistanceDerivative::kPaper, AngleDistanceDerivative::kExact}) {
      ControllerParams p = base;
      p.origin = origin;
      p.qlaw.angleDerivative = d;
      variants.push_back(p);
    }
  }
  ControllerParams constant = base;
  constant.gain = GainKind::kConstant;
  variants.push_back(constant);
  ControllerParams penalty = base;
  penalty.qlaw.wp = 1.0;
  penalty.qlaw.rpMin = 1500.0;
  variants.push_back(penalty);
  ControllerParams disabled = base;
  disabled.controlEnabled = false;
  variants.push_back(disabled);
  // The escape guard (its attitude of fastest energy loss), low enough to engage on the rotated
  // and sped-up states below, and the SRP-aware best-case rates (a grid over the cone).
  ControllerParams guard = base;
  guard.escapeGuardApoapsis = 1.02 * base.reference.a * (1.0 + base.reference.e);
  variants.push_back(guard);
  ControllerParams srpAware = base;
  srpAware.qlaw.bestRates = BestCaseRates::kSrpAware;
  variants.push_back(srpAware);
  // Inputs along the orbit (ok and no-authority states), a circular equatorial state
  // (singular), a NaN state (non-finite).
  const ControllerInput nominal = test::stationkeepingInput();
  std::vector<ControllerInput> inputs;
  for (int k = 0; k < 400; ++k) {
    ControllerInput in = nominal;
    const double angle = 0.0157 * k;  // rotate the state about the orbit normal (x_ACH-ish)
    const Eigen::AngleAxisd turn(angle, Vec3(in.r_SA_N.cross(in.v_SA_N)).normalized());
    in.r_SA_N = turn * in.r_SA_N;
    in.v_SA_N = turn * in.v_SA_N * (1.0 + 2e-4 * (k % 7));
    inputs.push_back(in);
  }
  ControllerInput circular = nominal;
  circular.r_SA_N = Vec3(2000.0, 0.0, 0.0);
  circular.v_SA_N = Vec3(0.0, std::sqrt(4.0 / 2000.0), 0.0);
  inputs.push_back(circular);
  ControllerInput bad = nominal;
  bad.r_SA_N.x() = NAN;
  inputs.push_back(bad);

  std::array<long, 16> seen{};
  long guardSteps = 0;
  const long before = allocations();
  OrbitController unconfigured;
  ControllerOutput out;
  double sum = 0.0;
  for (const ControllerParams& p : variants) {
    OrbitController ctrl;
    if (!ctrl.configure(p).ok()) {
      ADD_FAILURE() << "configure failed";
      continue;
    }
    for (int rep = 0; rep < 5; ++rep) {
      for (const ControllerInput& in : inputs) {
        const Status st = ctrl.step(in, out);
        ++seen[static_cast<std::size_t>(st)];
        guardSteps += out.mode == ControlMode::kEscapeGuard ? 1 : 0;
        sum += std::isfinite(out.alpha) ? out.alpha : 1.0;
      }
    }
  }
  ++seen[static_cast<std::size_t>(unconfigured.step(nominal, out))];
  const long after = allocations();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
  EXPECT_GT(guardSteps, 0) << "the escape guard's path was not taken";
  // Every status path was taken.
  for (const Status st : {Status::kOk, Status::kNoControlAuthority, Status::kSingularElements, Status::kNonFinite,
                          Status::kNotConfigured}) {
    EXPECT_GT(seen[static_cast<std::size_t>(st)], 0) << toString(st);
  }
}

TEST(NoAllocation, TheNavigationFiltersConfigureAndStepAllocateNothing) {
  // Every measurement kind, the gate, a singular measurement, the Gauss-Markov state and a
  // degree-8 field; the mesh and the landmarks are the caller's, made before the count.
  using namespace nav;
  const test::TestMesh mesh = test::ellipsoid(290.0, 260.0, 230.0, 2);
  const std::vector<Vec3> landmarks = {mesh.vertices[0], mesh.vertices[5], mesh.vertices[9]};
  NavFilterParams p;
  p.model.epoch = time::Epoch::fromJulianDate(2460676.5);
  p.model.orbit = test::bennuHorizons2011();
  p.model.rotation.spinRate = kTwoPi / 15444.0;
  p.model.mu = 4.0;
  p.model.gravityDegree = 8;
  p.model.field.mu = 4.0;
  p.model.field.radius = 250.0;
  p.model.field.degree = 8;
  p.model.field.c(0, 0) = 1.0;
  p.model.field.c(2, 0) = -0.02;
  p.model.srp = test::stationkeepingParams().srp;
  p.noise.gaussMarkovSigma = 1e-9;
  p.noise.gaussMarkovTau = 3600.0;
  p.noise.accelerationPsd = 1e-18;
  p.landmarks_B = landmarks;
  p.shapeVertices_B = mesh.vertices;
  p.shapeFaces = mesh.faces;
  NavVector x0 = NavVector::Zero();
  x0.segment<3>(kPositionIndex) = Vec3(1200.0, -1500.0, 700.0);
  x0.segment<3>(kVelocityIndex) = Vec3(0.02, 0.025, -0.03);
  x0[kSrpScaleIndex] = 1.0;
  NavMatrix p0 = NavMatrix::Identity() * 1e-6;
  p0.topLeftCorner<3, 3>() *= 1e8;
  std::array<Measurement, 6> ms{};
  for (int k = 0; k < 3; ++k) {
    ms[static_cast<std::size_t>(k)].kind = MeasurementKind::kBearing;
    ms[static_cast<std::size_t>(k)].landmark = k;
    ms[static_cast<std::size_t>(k)].sigma = 1e-4;
    ms[static_cast<std::size_t>(k)].value = (landmarks[static_cast<std::size_t>(k)] - x0.head<3>()).normalized();
  }
  ms[3].kind = MeasurementKind::kRange;
  ms[3].sigma = 1.0;
  ms[3].range = 2000.0;
  ms[4].kind = MeasurementKind::kPosition;
  ms[4].sigma = 1.0;
  ms[4].value = x0.head<3>() + Vec3(1e4, 0.0, 0.0);  // rejected by the gate
  ms[5].kind = MeasurementKind::kBearing;
  ms[5].landmark = 7;  // singular: no such landmark
  ms[5].sigma = 1e-4;
  std::array<long, 16> seen{};
  const long before = allocations();
  NavFilter unconfigured;
  Estimate e;
  ++seen[static_cast<std::size_t>(unconfigured.step({60.0, 0.0, 0.0, {}}, e))];
  NavFilter f;
  ASSERT_TRUE(f.configure(p, 0.0, x0, p0).ok());
  for (int k = 1; k <= 20; ++k) {
    const std::span<const Measurement> use(ms.data(), static_cast<std::size_t>(k % 2 == 0 ? 0 : 6));
    ++seen[static_cast<std::size_t>(f.step({300.0 * k, 0.1, 0.2, use}, e))];
  }
  ++seen[static_cast<std::size_t>(f.step({NAN, 0.0, 0.0, {}}, e))];
  const long after = allocations();
  EXPECT_EQ(after - before, 0);
  for (const Status st : {Status::kOk, Status::kSingularInnovation, Status::kNonFinite, Status::kNotConfigured})
    EXPECT_GT(seen[static_cast<std::size_t>(st)], 0) << toString(st);
}
