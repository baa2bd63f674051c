#include <chrono>

#include <gtest/gtest.h>

#include "../common/test_controllers.hpp"
#include "sim/timing.hpp"

namespace ctrlbench {
namespace {

// Busy-waits at least `us` microseconds: a step whose time has a floor the machine's noise
// cannot lower (noise only adds time).
void spin_us(double us) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(us);
  while (std::chrono::steady_clock::now() < until) {
  }
}

constexpr double kSpikeUs = 50.0;

// Fast steps, and a spike of kSpikeUs on every 50th recorded input (2 % of the steps): the
// median is far inside a budget that the p99.9 is far beyond.
class SpikyController final : public Controller {
 public:
  void reset(const NominalModel&, double) override {}
  double step(const Sample& s) noexcept override {
    if (static_cast<long>(s.t) % 50 == 0) spin_us(kSpikeUs);
    return s.y;
  }
};

// Slow (kSpikeUs on every 20th step) in one chosen timed replay only: replays are counted by
// resets (the warm-up, then a timed and a batch replay per repetition).
class OneSlowReplayController final : public Controller {
 public:
  explicit OneSlowReplayController(int slow_repetition) : slow_reset_(2 + 2 * slow_repetition) {}
  void reset(const NominalModel&, double) override { ++resets_; }
  double step(const Sample& s) noexcept override {
    if (resets_ == slow_reset_ && static_cast<long>(s.t) % 20 == 0) spin_us(kSpikeUs);
    return s.y;
  }

 private:
  int slow_reset_;
  int resets_ = 0;
};

std::vector<Sample> numbered_inputs(std::size_t n) {
  std::vector<Sample> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i].t = static_cast<double>(i);  // the step's number
  return v;
}

TEST(Timing, NearestRankQuantiles) {
  std::vector<double> v;
  for (int i = 1; i <= 1000; ++i) v.push_back(i);
  EXPECT_EQ(quantile(v, 0.5), 500);
  EXPECT_EQ(quantile(v, 0.99), 990);
  EXPECT_EQ(quantile(v, 0.999), 999);
  EXPECT_EQ(quantile(v, 1.0), 1000);
  EXPECT_EQ(quantile(v, 0.0), 1);
}

TEST(Timing, BudgetIsAFractionOfThePeriod) {
  EXPECT_DOUBLE_EQ((Budget{1e5, 0.2}).ns(), 2000.0);
  EXPECT_DOUBLE_EQ((Budget{1e8, 1.0}).ns(), 10.0);  // the paper's period, all of it
}

TEST(Timing, TheBudgetIsJudgedOnTheP999NotTheMedian) {
  const StepClock clock = StepClock::calibrate();
  SpikyController c;
  const Budget budget{1e4, 0.2};  // 20 µs: the median step is far inside, 2 % of steps far beyond
  const Timing r = time_steps(c, NominalModel{}, 1e-8, numbered_inputs(5000), {5000, 100, 1}, budget, clock);
  ASSERT_LT(r.p50_ns, budget.ns());
  EXPECT_GE(r.p999_ns, 1e3 * kSpikeUs);
  EXPECT_FALSE(r.meets_budget);
  // The rate whose 20 % the p99.9 fills: at most 0.2 / 50 µs.
  EXPECT_LE(r.max_rate_hz, budget.fraction / (kSpikeUs * 1e-6));
  EXPECT_NEAR(r.max_rate_hz, budget.fraction / (r.p999_ns * 1e-9), 1e-9 * r.max_rate_hz);
}

TEST(Timing, QuantilesComeFromTheLeastDisturbedReplay) {
  // Interference only adds time: of three replays, one slowed down, the quantiles are those of
  // a fast one, and the slow one's p99.9 is reported as the worst. The slow replay first or
  // last: neither the first nor the last replay is taken blindly.
  const StepClock clock = StepClock::calibrate();
  for (int slow : {0, 2}) {
    OneSlowReplayController c(slow);
    const Timing r = time_steps(c, NominalModel{}, 1e-8, numbered_inputs(5000), {5000, 100, 3}, Budget{}, clock);
    EXPECT_EQ(r.repetitions, 3u);
    EXPECT_GE(r.p999_ns_worst_repetition, 1e3 * kSpikeUs) << "slow replay " << slow;
    EXPECT_LT(r.p999_ns, 1e3 * kSpikeUs) << "slow replay " << slow;
    EXPECT_LT(r.p99_ns, 1e3 * kSpikeUs) << "slow replay " << slow;
  }
}

TEST(Timing, TheHistogramHoldsEveryTimedStepAndBracketsTheReportedQuantiles) {
  testing::SlowController c;
  const std::vector<Sample> inputs(3000, Sample{0.0, 1e-6, 0.0, 0.0, 0.0, 0.0});
  const Timing r = time_steps(c, NominalModel{}, 1e-5, inputs, TimingConfig{2000, 100, 2}, Budget{}, StepClock::calibrate());
  ASSERT_EQ(r.histogram.total(), r.samples);
  // The quantiles and the histogram come from the same replay: each quantile lies in the bin
  // whose upper edge the histogram gives for it.
  for (auto [q, value] : {std::pair{0.5, r.p50_ns}, {0.99, r.p99_ns}, {0.999, r.p999_ns}, {1.0, r.max_ns}}) {
    const double edge = r.histogram.quantile_upper_edge(q);
    EXPECT_LT(value, edge) << q;
    EXPECT_GE(value, StepHistogram::lower_edge(StepHistogram::bin_of(edge) - 1)) << q;
  }
}

TEST(Timing, ClockIsCalibratedAgainstSteadyClock) {
  const StepClock c = StepClock::calibrate();
  EXPECT_GT(c.resolution_ns(), 0.0);
  EXPECT_LT(c.resolution_ns(), 1000.0);
  // 1 ms of busy waiting measured by both clocks.
  const auto t0 = std::chrono::steady_clock::now();
  const auto k0 = c.start();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(1)) {
  }
  const auto k1 = c.stop();
  const double steady = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NEAR(c.ns(k1 - k0), steady, 0.05 * steady);
}

}  // namespace
}  // namespace ctrlbench
