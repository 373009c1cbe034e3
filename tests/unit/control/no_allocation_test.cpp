// Oracle: a counting global operator new. The counter is first shown to catch a deliberate
// allocation; then configure() followed by many step() calls must allocate nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "controller_fixture.hpp"

namespace {
std::atomic<long> gAllocations{0};
}

void* operator new(std::size_t size) {
  gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  gAllocations.fetch_add(1, std::memory_order_relaxed);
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

using namespace srpgnc;

TEST(NoAllocation, CounterCatchesADeliberateAllocation) {
  const long before = gAllocations.load();
  std::vector<double>* v = new std::vector<double>(16, 1.0);
  const long after = gAllocations.load();
  delete v;
  EXPECT_GE(after - before, 2);  // the vector object and its buffer
}

TEST(NoAllocation, ConfigureThenManyStepsAllocateNothing) {
  const control::ControllerParams params = test::stationkeepingParams();
  const control::ControllerInput base = test::stationkeepingInput();
  control::ControllerParams constantParams = params;
  constantParams.gain = control::GainKind::kConstant;
  const long before = gAllocations.load();
  control::OrbitController ctrl, ctrlConstant;
  ASSERT_TRUE(ctrl.configure(params).ok());
  ASSERT_TRUE(ctrlConstant.configure(constantParams).ok());
  control::ControllerOutput out;
  double sum = 0.0;
  for (int k = 0; k < 10000; ++k) {
    control::ControllerInput in = base;
    in.v_SA_N *= 1.0 + 1e-5 * k;
    (void)ctrl.step(in, out);
    sum += out.alpha;
    (void)ctrlConstant.step(in, out);
    sum += out.alpha;
  }
  const long after = gAllocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}
