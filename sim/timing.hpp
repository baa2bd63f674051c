#pragma once
/// @file
/// Per-step compute time of Controller::step alone (design.md §8): the inputs recorded in a
/// run are replayed through a fresh instance on one thread, each step timed with a calibrated
/// clock whose own cost is subtracted, after a warm-up; then the whole replay once more in
/// one measurement for the batch mean.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/step_histogram.hpp"
#include "framework/controller.hpp"

namespace ctrlbench {

struct TimingConfig {
  std::size_t samples = 20000;  ///< timed steps (the run records this many inputs)
  std::size_t warmup = 2000;    ///< untimed steps first
  /// Whole timed replays. Interference from outside (interrupts, a shared host) only adds
  /// time, so the quantiles come from the replay with the lowest p99.9: the one closest to
  /// an undisturbed core. The worst replay's p99.9 is reported beside it.
  std::size_t repetitions = 3;
};

/// A target control rate and the fraction of its period the controller may use.
struct Budget {
  double rate_hz = 1e5;
  double fraction = 0.2;
  double ns() const noexcept { return fraction / rate_hz * 1e9; }
};

/// Per-step compute time of one run's controller, ns (design.md §8): what time_steps measures
/// and what a report's run carries (results/report.hpp writes and reads it).
struct Timing {
  std::size_t samples = 0;
  double min_ns = 0, p50_ns = 0, p90_ns = 0, p99_ns = 0, p999_ns = 0, max_ns = 0, mean_ns = 0;
  double batch_mean_ns = 0;      ///< N steps timed together, / N: throughput
  double budget_ns = 0;
  bool meets_budget = false;     ///< p99.9 within the budget
  double max_rate_hz = 0;        ///< the rate whose budget fraction the p99.9 just fills
  double clock_overhead_ns = 0;  ///< subtracted from every sample
  double clock_resolution_ns = 0;  ///< smallest step of the clock: samples are multiples of it
  std::size_t repetitions = 0;
  double p999_ns_worst_repetition = 0;
  /// Per-step means of kSketchSize consecutive blocks of the fastest batch replay: what
  /// `ctrlbench compare` tests two runs on. A block lasts many clock steps, so unlike single
  /// steps below the clock's resolution its mean is not a rounding artefact.
  std::vector<double> sketch_ns;
  std::string host;  ///< where it was timed (empty in reports that predate it)
  /// Every timed step of the replay the quantiles come from: the whole distribution (empty in
  /// reports that predate it).
  StepHistogram histogram;
  /// Instructions (callgrind's Ir) a step of Controller::step on the recorded inputs, and a
  /// step of the whole closed loop: `ctrlbench cost` measures them (bench/cost/cost.hpp); 0
  /// where not measured. Exact and the same on every run of one binary, so CI can gate on
  /// them tightly; blind to latency and cache effects, so the wall-time statistics stay.
  double instructions_per_step = 0;
  double loop_instructions_per_step = 0;
  /// Whether the timed controller's code was compiled with optimisation (Registry::Entry::
  /// optimized); nullopt where unknown (a plugin built before the SDK recorded it, a report
  /// that predates the field). An unoptimised step() is not comparable with optimised ones.
  std::optional<bool> controller_optimized{};
};

inline constexpr std::size_t kSketchSize = 200;

/// The time-stamp counter (x86-64; steady_clock elsewhere), calibrated against steady_clock,
/// with the cost of a back-to-back pair of reads.
class StepClock {
 public:
  /// Calibrates over about 20 ms.
  static StepClock calibrate();
  std::uint64_t start() const noexcept;
  std::uint64_t stop() const noexcept;
  double ns(std::uint64_t ticks) const noexcept { return static_cast<double>(ticks) * ns_per_tick_; }
  double overhead_ticks() const noexcept { return overhead_ticks_; }
  /// The smallest nonzero difference of two reads (≈ 10 ns on some virtual machines).
  double resolution_ns() const noexcept { return resolution_ns_; }

 private:
  double ns_per_tick_ = 1.0;
  double overhead_ticks_ = 0.0;
  double resolution_ns_ = 0.0;
};

/// Times `controller` (freshly reset to `model`, `Ts`) on `inputs`.
Timing time_steps(Controller& controller, const NominalModel& model, double Ts,
                        const std::vector<Sample>& inputs, const TimingConfig& config,
                        const Budget& budget, const StepClock& clock);

/// A fixed workload timed in the same process as the controllers (a chain of 4096 dependent
/// multiply-adds with a square root every eighth, the kind of arithmetic a controller step
/// does), ns: the best of five. A report from a slower machine is comparable after dividing
/// by it.
double calibration_kernel_ns(const StepClock& clock);

/// Nearest-rank quantile of sorted values, q in [0, 1].
double quantile(const std::vector<double>& sorted, double q) noexcept;

}  // namespace ctrlbench
