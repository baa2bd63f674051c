// Controller::step() must not allocate: a counting global operator new.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "bench/builtins.hpp"

// The replacements below pair malloc with free by design; GCC cannot see that.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace ctrlbench {
namespace {

class NoAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(NoAllocation, StepAndProbesDoNotAllocate) {
  const Registries reg = builtin_registries();
  auto c = reg.controllers.create(GetParam(), nullptr);
  auto plant = reg.plants.create("li2014", nullptr);
  auto ref = reg.references.create("sine_100hz", nullptr);
  plant->reset(1e-8, 0);
  c->reset(plant->nominal(), 1e-8);
  std::vector<double> probes(c->probe_names().size());
  const long before = g_allocations.load();
  for (int k = 0; k < 20000; ++k) {
    const RefPoint r = ref->at(k * 1e-8);
    const Measurement m = plant->measure();
    plant->apply(c->step({k * 1e-8, m.y, m.ydot, r.r, r.rdot, r.rddot}));
    c->probes(probes);
  }
  EXPECT_EQ(g_allocations.load() - before, 0) << GetParam();
}

TEST(NoAllocationCounter, CountsAnAllocation) {
  const long before = g_allocations.load();
  static double* volatile escape;  // keeps the compiler from eliding the pair
  escape = new double(1.0);
  delete escape;
  EXPECT_EQ(g_allocations.load() - before, 1);
}

INSTANTIATE_TEST_SUITE_P(Builtins, NoAllocation, ::testing::Values("tsm_smdo", "tsm", "bl_smc", "pid"));

}  // namespace
}  // namespace ctrlbench
