// Microbenchmarks of one plant step (exact linear step + Bouc-Wen update).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "bench/builtins.hpp"
#include "sim/simulate.hpp"

namespace {

using namespace ctrlbench;

// One period of li2014 (or another plant) under a 1 kHz sine of 5 V: every step moves u, so
// the Bouc-Wen jump is taken each time, on both branches.
void BM_PlantStep(benchmark::State& state, const char* name, const char* integrator) {
  const Registries reg = builtin_registries();
  auto plant = reg.plants.create(name, {{"integrator", integrator}});
  const double dt = 1e-8;
  plant->reset(dt, 0);
  long long k = 0;
  const int n = 1 << 16;
  std::vector<double> u(n);
  for (int i = 0; i < n; ++i) u[i] = 5.0 * std::sin(2 * std::numbers::pi * i / n);
  for (auto _ : state) {
    plant->apply(u[k++ & (n - 1)]);
    benchmark::DoNotOptimize(plant->plant().position());
  }
  state.SetItemsProcessed(state.iterations());
}

// The same plant under the commands TSM+SMDO gave it in its own closed loop (1 µm step, the
// first 2^16 periods): the sampled sliding mode flips u by about a megavolt every period, so
// h crosses zero every step and both branches of the Bouc-Wen closed form run, with the
// crossing's logarithm. This is what the plant costs inside that loop.
void BM_PlantStepRecorded(benchmark::State& state, const char* name, const char* controller) {
  const Registries reg = builtin_registries();
  const double dt = 1e-8;
  const int n = 1 << 16;
  std::vector<double> u;
  {
    auto plant = reg.plants.create(name, nullptr);
    auto c = reg.controllers.create(controller, nullptr);
    auto ref = reg.references.create("step_1um", nullptr);
    SimConfig sim;
    sim.dt_s = dt;
    sim.duration_s = n * dt;
    u = simulate(*plant, *c, *ref, sim).u;
  }
  auto plant = reg.plants.create(name, nullptr);
  plant->reset(dt, 0);
  std::size_t k = 0;
  for (auto _ : state) {
    plant->apply(u[k]);
    benchmark::DoNotOptimize(plant->plant().position());
    if (++k == u.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK_CAPTURE(BM_PlantStepRecorded, li2014_exact_tsm_smdo_commands, "li2014", "tsm_smdo");
BENCHMARK_CAPTURE(BM_PlantStepRecorded, li2014_exact_pid_commands, "li2014", "pid");
BENCHMARK_CAPTURE(BM_PlantStep, li2014_exact, "li2014", "exact");
BENCHMARK_CAPTURE(BM_PlantStep, li2014_literal_exact, "li2014_literal", "exact");
BENCHMARK_CAPTURE(BM_PlantStep, linear2_exact, "linear2", "exact");
BENCHMARK_CAPTURE(BM_PlantStep, li2014_odeint_dopri5, "li2014", "odeint_dopri5");
BENCHMARK_CAPTURE(BM_PlantStep, li2014_literal_odeint_rosenbrock4, "li2014_literal",
                  "odeint_rosenbrock4");
