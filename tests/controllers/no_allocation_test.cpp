// Controller::step() must not allocate: a counting global operator new.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "bench/builtins.hpp"
#include "registry_names.hpp"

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

// Runs 20 000 closed-loop periods and counts the allocations of the hot loop alone.
long allocations_in_loop(const std::string& controller, const std::string& plant, const std::string& reference) {
  const Registries reg = builtin_registries();
  auto c = reg.controllers.create(controller, nullptr);
  auto p = reg.plants.create(plant, nullptr);
  auto ref = reg.references.create(reference, nullptr);
  p->reset(1e-8, 0);
  c->reset(p->nominal(), 1e-8);
  std::vector<double> probes(c->probe_names().size());
  const long before = g_allocations.load();
  for (int k = 0; k < 20000; ++k) {
    const RefPoint r = ref->at(k * 1e-8);
    const Measurement m = p->measure();
    p->apply(c->step({k * 1e-8, m.y, m.ydot, r.r, r.rdot, r.rddot}));
    c->probes(probes);
  }
  return g_allocations.load() - before;
}

// Every registered controller, taken from the registry: a new one is covered by itself.
class NoAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(NoAllocation, StepAndProbesDoNotAllocate) {
  EXPECT_EQ(allocations_in_loop(GetParam(), "li2014", "sine_100hz"), 0) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Builtins, NoAllocation, ::testing::ValuesIn(testing::builtin_controller_names()),
                         testing::param_name);

// Every registered plant and reference, with the PID: measure(), apply() and at() are on the
// hot path too.
class PlantNoAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(PlantNoAllocation, MeasureAndApplyDoNotAllocate) {
  EXPECT_EQ(allocations_in_loop("pid", GetParam(), "sine_100hz"), 0) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Builtins, PlantNoAllocation, ::testing::ValuesIn(testing::builtin_plant_names()),
                         testing::param_name);

class ReferenceNoAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceNoAllocation, AtDoesNotAllocate) {
  EXPECT_EQ(allocations_in_loop("pid", "li2014", GetParam()), 0) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Builtins, ReferenceNoAllocation, ::testing::ValuesIn(testing::builtin_reference_names()),
                         testing::param_name);

TEST(NoAllocationCounter, CountsAnAllocation) {
  const long before = g_allocations.load();
  static double* volatile escape;  // keeps the compiler from eliding the pair
  escape = new double(1.0);
  delete escape;
  EXPECT_EQ(g_allocations.load() - before, 1);
}

}  // namespace
}  // namespace ctrlbench
