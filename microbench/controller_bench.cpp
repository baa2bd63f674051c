// Microbenchmarks of Controller::step for every registered controller, on inputs replayed from
// a recorded closed-loop run of li2014, and of the whole closed loop.
#include <benchmark/benchmark.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "bench/builtins.hpp"
#include "controllers/fixed_power.hpp"
#include "controllers/terminal_powers.hpp"
#include "controllers/tsm_smdo.hpp"
#include "core/exception_text.hpp"
#include "sim/simulate.hpp"

namespace {

using namespace ctrlbench;

constexpr double kTs = 1e-8;
constexpr std::size_t kSamples = 1 << 16;

// Why a closed loop is no benchmark: its run stopped where it diverged.
std::string diverged(const Trace& tr) {
  return "the closed loop on li2014 diverged at t = " + format_value(tr.diverged_at_s) + " s (" + tr.cause + ")";
}

// The controller's own closed loop on li2014, 1 µm step, 5 ms at the paper's period, and the
// inputs it saw (as record_inputs keeps them). Throws for a loop that diverged: inputs of a run
// cut short are not the controller's work.
std::vector<Sample> recorded(const Registries& reg, const std::string& controller) {
  auto plant = reg.plants.create("li2014", nullptr);
  auto c = reg.controllers.create(controller, nullptr);
  auto ref = reg.references.create("step_1um", nullptr);
  SimConfig sim;
  sim.dt_s = kTs;
  sim.input_samples = kSamples;
  sim.decimation = 1'000'000'000;  // no trace rows needed
  const Trace tr = simulate(*plant, *c, *ref, sim);
  if (tr.diverged) throw std::runtime_error(diverged(tr));
  return tr.inputs;
}

// Runs `body`, the benchmark's set-up; a throw skips the benchmark with the reason. A plugin's
// constructor or reset may throw anything, and Google Benchmark catches nothing: an escaped
// exception would abort the benchmarks after it too.
template <class SetUp>
bool set_up(benchmark::State& state, SetUp&& body) {
  try {
    body();
    return true;
  } catch (...) {
    state.SkipWithError(("set-up: " + current_exception_text()).c_str());
    return false;
  }
}

// Throughput: the inputs are known in advance, so successive steps overlap in the core.
// Latency (`latency`): each input's y depends on the last output (y + 0·u, the same value for
// a finite u), so step k + 1 cannot start before step k ends, as in the closed loop. The
// dependency itself adds a multiply and an add (≈ 2 ns) to each step.
void BM_ControllerStep(benchmark::State& state, const Registries& reg, const std::string& name, bool latency) {
  std::vector<Sample> inputs;
  std::unique_ptr<Controller> c;
  const bool ready = set_up(state, [&] {
    inputs = recorded(reg, name);
    c = reg.controllers.create(name, nullptr);
    c->reset(reg.plants.create("li2014", nullptr)->nominal(), kTs);
  });
  if (!ready) return;
  std::size_t i = 0;
  double u = 0.0;
  for (auto _ : state) {
    if (latency) {
      Sample x = inputs[i];
      x.y += 0.0 * u;
      u = c->step(x);
    } else {
      u = c->step(inputs[i]);
    }
    benchmark::DoNotOptimize(u);
    if (++i == inputs.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ClosedLoop(benchmark::State& state, const Registries& reg, const std::string& controller) {
  std::unique_ptr<SampledPlant> plant;
  std::unique_ptr<Controller> c;
  std::unique_ptr<Reference> ref;
  const bool ready = set_up(state, [&] {
    plant = reg.plants.create("li2014", nullptr);
    c = reg.controllers.create(controller, nullptr);
    ref = reg.references.create("step_1um", {{"duration_s", 1e-2}});  // 1e6 steps a run
  });
  if (!ready) return;
  SimConfig sim;
  sim.dt_s = kTs;
  sim.decimation = 1'000'000;
  long long steps = 0;
  try {  // each run resets the controller: a plugin's reset may throw on any of them
    for (auto _ : state) {
      const Trace tr = simulate(*plant, *c, *ref, sim);
      if (tr.diverged) {
        state.SkipWithError(diverged(tr).c_str());
        break;
      }
      steps += tr.steps;
    }
  } catch (...) {
    state.SkipWithError(("closed loop: " + current_exception_text()).c_str());
  }
  state.SetItemsProcessed(steps);
}

// The three fractional powers of one TSM step, eq. (10), (11) and (14): written plainly with
// three std::pow calls, and as tsm_smdo computes them (one pow, a division, a square root).
// Inputs: e and s of tsm_smdo's own recorded closed loop.
struct PowerInputs {
  std::vector<double> e, s;
};
PowerInputs power_inputs(const Registries& reg) {
  PowerInputs in;
  const TsmSmdoParams p;
  double integral = 0.0;
  for (const Sample& x : recorded(reg, "tsm_smdo")) {
    const double e0 = x.y - x.r;
    integral += kTs * e0;
    const double e = e0 + p.k0 * integral;
    in.e.push_back(e);
    in.s.push_back(x.ydot - x.rdot + p.k0 * e0 + p.mu * sig(e, p.lambda));
  }
  return in;
}

void BM_TsmPowers(benchmark::State& state, const Registries& reg, bool shared) {
  const PowerInputs in = power_inputs(reg);
  const TsmSmdoParams p;
  const double delta_pow = std::pow(p.delta, p.lambda - 1);
  const FixedPower pow_lambda(p.lambda);
  std::size_t i = 0;
  for (auto _ : state) {
    const double e = in.e[i], s = in.s[i];
    if (shared) {
      const TerminalPowers tp = terminal_powers(std::abs(e), pow_lambda, p.delta, delta_pow);
      benchmark::DoNotOptimize(tp.abs_pow_lambda + tp.guarded_pow_lambda_m1 + reaching_power(s, nullptr));
    } else {
      benchmark::DoNotOptimize(sig(e, p.lambda) + std::pow(std::max(std::abs(e), p.delta), p.lambda - 1) +
                               sig(s, p.rho));
    }
    if (++i == in.e.size()) i = 0;
  }
}

// |e|^λ alone, by std::pow and by FixedPower, on tsm_smdo's recorded e: in throughput mode,
// and in latency mode, where each input waits for the last output (+ 0·y, which the compiler
// may not drop: 0·y is NaN for an infinite y), as in the closed loop.
template <bool Fixed, bool Latency>
void BM_Power(benchmark::State& state, const Registries& reg) {
  const PowerInputs in = power_inputs(reg);
  const double lambda = TsmSmdoParams{}.lambda;
  const FixedPower pow_lambda(lambda);
  std::size_t i = 0;
  double y = 0.0;
  for (auto _ : state) {
    const double x = Latency ? std::abs(in.e[i]) + 0.0 * y : std::abs(in.e[i]);
    y = Fixed ? pow_lambda(x) : std::pow(x, lambda);
    benchmark::DoNotOptimize(y);
    if (++i == in.e.size()) i = 0;
  }
}

// Building the tables, once per controller instance (a tuner builds one per evaluated case).
void BM_FixedPowerConstruction(benchmark::State& state) {
  for (auto _ : state) {
    const FixedPower power(TsmSmdoParams{}.lambda);
    benchmark::DoNotOptimize(&power);
  }
}

}  // namespace

namespace ctrlbench {

// Per registered controller (built-ins and loaded plugins): step() in throughput and in
// latency mode, and the closed loop on li2014.
void register_controller_benchmarks(const Registries& reg) {
  for (const auto& e : reg.controllers.entries()) {
    for (const bool latency : {false, true}) {
      benchmark::RegisterBenchmark(("BM_ControllerStep/" + e.name + (latency ? "/latency" : "")).c_str(),
                                   [&reg, name = e.name, latency](benchmark::State& s) {
                                     BM_ControllerStep(s, reg, name, latency);
                                   });
    }
  }
  benchmark::RegisterBenchmark("BM_TsmPowers/straightforward_three_pow",
                               [&reg](benchmark::State& s) { BM_TsmPowers(s, reg, false); });
  benchmark::RegisterBenchmark("BM_TsmPowers/shared", [&reg](benchmark::State& s) { BM_TsmPowers(s, reg, true); });
  benchmark::RegisterBenchmark("BM_Power/std_pow", [&reg](benchmark::State& s) { BM_Power<false, false>(s, reg); });
  benchmark::RegisterBenchmark("BM_Power/std_pow/latency",
                               [&reg](benchmark::State& s) { BM_Power<false, true>(s, reg); });
  benchmark::RegisterBenchmark("BM_FixedPowerConstruction", BM_FixedPowerConstruction)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_Power/fixed", [&reg](benchmark::State& s) { BM_Power<true, false>(s, reg); });
  benchmark::RegisterBenchmark("BM_Power/fixed/latency", [&reg](benchmark::State& s) { BM_Power<true, true>(s, reg); });
  for (const auto& e : reg.controllers.entries()) {
    benchmark::RegisterBenchmark(("BM_ClosedLoop/" + e.name + "/li2014").c_str(),
                                 [&reg, name = e.name](benchmark::State& s) { BM_ClosedLoop(s, reg, name); })
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace ctrlbench
