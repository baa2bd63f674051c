#include "sim/timing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#if defined(__x86_64__)
#include <x86intrin.h>
#endif

namespace ctrlbench {
namespace {

using Steady = std::chrono::steady_clock;

// Keeps the compiler from discarding the controller's output.
volatile double g_sink = 0.0;

}  // namespace

std::uint64_t StepClock::start() const noexcept {
#if defined(__x86_64__)
  _mm_lfence();  // earlier instructions finish before the stamp
  const std::uint64_t t = __rdtsc();
  _mm_lfence();  // and later ones do not start before it
  return t;
#else
  return static_cast<std::uint64_t>(Steady::now().time_since_epoch().count());
#endif
}

std::uint64_t StepClock::stop() const noexcept {
#if defined(__x86_64__)
  unsigned aux = 0;
  const std::uint64_t t = __rdtscp(&aux);  // waits for the timed code to finish
  _mm_lfence();
  return t;
#else
  return static_cast<std::uint64_t>(Steady::now().time_since_epoch().count());
#endif
}

StepClock StepClock::calibrate() {
  StepClock c;
  const auto t0 = Steady::now();
  const std::uint64_t k0 = c.start();
  while (Steady::now() - t0 < std::chrono::milliseconds(20)) {
  }
  const std::uint64_t k1 = c.stop();
  const double ns = std::chrono::duration<double, std::nano>(Steady::now() - t0).count();
  c.ns_per_tick_ = ns / static_cast<double>(k1 - k0);
  // The clock's own cost: the median of back-to-back start/stop pairs.
  std::vector<double> pairs(2001);
  for (double& p : pairs) {
    const std::uint64_t a = c.start();
    const std::uint64_t b = c.stop();
    p = static_cast<double>(b - a);
  }
  double finest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t a = c.start();
    std::uint64_t b = c.start();
    while (b == a) b = c.start();
    finest = std::min(finest, static_cast<double>(b - a));
  }
  c.resolution_ns_ = finest * c.ns_per_tick_;
  std::nth_element(pairs.begin(), pairs.begin() + 1000, pairs.end());
  c.overhead_ticks_ = pairs[1000];
  return c;
}

double calibration_kernel_ns(const StepClock& clock) {
  double best = std::numeric_limits<double>::infinity();
  for (int rep = 0; rep < 5; ++rep) {
    double x = 1.0 + 1e-3 * rep;
    const std::uint64_t a = clock.start();
    for (int i = 0; i < 4096; ++i) {
      x = x * 0.9999999 + 1e-7;
      if ((i & 7) == 0) x = std::sqrt(x);
    }
    const std::uint64_t b = clock.stop();
    g_sink = x;
    best = std::min(best, clock.ns(b - a));
  }
  return best;
}

double quantile(const std::vector<double>& sorted, double q) noexcept {
  if (sorted.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
}

Timing time_steps(Controller& controller, const NominalModel& model, double Ts,
                        const std::vector<Sample>& inputs, const TimingConfig& config,
                        const Budget& budget, const StepClock& clock) {
  Timing r;
  r.budget_ns = budget.ns();
  r.clock_overhead_ns = clock.ns(static_cast<std::uint64_t>(clock.overhead_ticks()));
  r.clock_resolution_ns = clock.resolution_ns();
  if (inputs.empty()) return r;
  const std::size_t n = std::min(config.samples, inputs.size());

  // Warm-up: caches and branch predictors, then back to the recorded run's initial state.
  controller.reset(model, Ts);
  double sink = 0.0;
  for (std::size_t i = 0; i < std::min(config.warmup, inputs.size()); ++i) sink += controller.step(inputs[i]);

  std::vector<double> best, ns(n);
  r.batch_mean_ns = std::numeric_limits<double>::infinity();
  const std::size_t reps = std::max<std::size_t>(1, config.repetitions);
  for (std::size_t rep = 0; rep < reps; ++rep) {
    controller.reset(model, Ts);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t a = clock.start();
      sink += controller.step(inputs[i]);
      const std::uint64_t b = clock.stop();
      ns[i] = clock.ns(static_cast<std::uint64_t>(
          std::max(0.0, static_cast<double>(b - a) - clock.overhead_ticks())));
    }
    std::sort(ns.begin(), ns.end());
    const double p999 = quantile(ns, 0.999);
    r.p999_ns_worst_repetition = std::max(r.p999_ns_worst_repetition, p999);
    if (best.empty() || p999 < quantile(best, 0.999)) best = ns;

    // The batch replay in blocks: their sum is the batch mean, their spread the sketch.
    const std::size_t blocks = std::min(kSketchSize, n);
    const std::size_t per_block = n / blocks;
    std::vector<double> block_ns(blocks);
    double total = 0.0;
    controller.reset(model, Ts);
    for (std::size_t k = 0; k < blocks; ++k) {
      const std::uint64_t a = clock.start();
      for (std::size_t i = k * per_block; i < (k + 1) * per_block; ++i) sink += controller.step(inputs[i]);
      const std::uint64_t b = clock.stop();
      const double ns_block = std::max(0.0, clock.ns(b - a) - r.clock_overhead_ns);
      block_ns[k] = ns_block / static_cast<double>(per_block);
      total += ns_block;
    }
    const double batch_mean = total / static_cast<double>(blocks * per_block);
    if (batch_mean < r.batch_mean_ns) {
      r.batch_mean_ns = batch_mean;
      r.sketch_ns = block_ns;
    }
  }
  g_sink = sink;

  r.samples = n;
  r.repetitions = reps;
  r.mean_ns = std::accumulate(best.begin(), best.end(), 0.0) / static_cast<double>(n);
  r.min_ns = best.front();
  r.p50_ns = quantile(best, 0.5);
  r.p90_ns = quantile(best, 0.9);
  r.p99_ns = quantile(best, 0.99);
  r.p999_ns = quantile(best, 0.999);
  r.max_ns = best.back();
  for (double ns : best) r.histogram.add(ns);
  r.meets_budget = r.p999_ns <= r.budget_ns;
  // The p99.9 fills the budget's fraction of a period at this rate; a step timed as 0 (below
  // the clock's resolution) is counted as 1 ns.
  r.max_rate_hz = budget.fraction / (std::max(r.p999_ns, 1.0) * 1e-9);
  return r;
}

}  // namespace ctrlbench
