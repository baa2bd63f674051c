// Microbenchmarks of Controller::step for every registered controller, on inputs replayed from
// a recorded closed-loop run of li2014, and of the whole closed loop.
#include <benchmark/benchmark.h>

#include "bench/builtins.hpp"
#include "bench/recorded_inputs.hpp"

namespace {

using namespace ctrlbench;

constexpr double kTs = 1e-8;
constexpr std::size_t kSamples = 1 << 16;

// The controller's own closed loop on li2014, 1 µm step, 5 ms at the paper's period.
std::vector<Sample> recorded(const Registries& reg, const std::string& controller) {
  auto plant = reg.plants.create("li2014", nullptr);
  auto c = reg.controllers.create(controller, nullptr);
  auto ref = reg.references.create("step_1um", nullptr);
  SimConfig sim;
  sim.dt_s = kTs;
  return record_inputs(*plant, *c, *ref, sim, kSamples);
}

void BM_ControllerStep(benchmark::State& state, const Registries& reg, const std::string& name) {
  const std::vector<Sample> inputs = recorded(reg, name);
  auto c = reg.controllers.create(name, nullptr);
  auto plant = reg.plants.create("li2014", nullptr);
  c->reset(plant->nominal(), kTs);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c->step(inputs[i]));
    if (++i == inputs.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ClosedLoop(benchmark::State& state, const Registries& reg, const std::string& controller) {
  auto plant = reg.plants.create("li2014", nullptr);
  auto c = reg.controllers.create(controller, nullptr);
  auto ref = reg.references.create("step_1um", {{"duration_s", 1e-2}});  // 1e6 steps a run
  SimConfig sim;
  sim.dt_s = kTs;
  sim.decimation = 1'000'000;
  long long steps = 0;
  for (auto _ : state) {
    const Trace tr = simulate(*plant, *c, *ref, sim);
    steps += tr.steps;
  }
  state.SetItemsProcessed(steps);
}

}  // namespace

namespace ctrlbench {

// One benchmark per registered controller (built-ins and loaded plugins), and the closed
// loop of the paper's controller and of the cheapest baseline.
void register_controller_benchmarks(const Registries& reg) {
  for (const auto& e : reg.controllers.entries()) {
    benchmark::RegisterBenchmark(("BM_ControllerStep/" + e.name).c_str(),
                                 [&reg, name = e.name](benchmark::State& s) { BM_ControllerStep(s, reg, name); });
  }
  for (const char* c : {"tsm_smdo", "pid"}) {
    benchmark::RegisterBenchmark((std::string("BM_ClosedLoop/") + c + "/li2014").c_str(),
                                 [&reg, name = std::string(c)](benchmark::State& s) { BM_ClosedLoop(s, reg, name); })
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace ctrlbench
