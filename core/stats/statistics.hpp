#pragma once
/// @file
/// The statistics of a Monte Carlo verdict: quantiles, bias-corrected and accelerated (BCa)
/// bootstrap confidence intervals of the mean and the median with a fixed seed (Efron &
/// Tibshirani 1993, ch. 14),
/// and paired differences with win rates. Deterministic: the same values give the same
/// bits, whatever the thread or the machine (Boost.Random's distributions).

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

namespace ctrlbench::stats {

/// Resamples of every bootstrap (≥ 2000 keeps the 2.5 % and 97.5 % quantiles' Monte Carlo
/// error well below the interval's width).
inline constexpr std::size_t kBootstrapResamples = 2000;
/// The fixed seed of every bootstrap: a report's intervals are reproducible bit for bit.
inline constexpr std::uint64_t kBootstrapSeed = 20140512;

/// The fewest values an interval is given from. Below it a bootstrap is no 95 % interval
/// (n = 1 gives one of zero width): the bounds are NaN, a view says "n too small",
/// and no difference is called significant.
inline constexpr std::size_t kMinIntervalN = 10;

/// Quantile `p` in [0, 1] of sorted `v` by linear interpolation between order statistics
/// (Hyndman & Fan 1996, definition 7, R's default). NaN for an empty `v`.
double quantile_sorted(std::span<const double> v, double p);

struct Interval {
  double lo = 0, hi = 0;
};

/// BCa bootstrap 95 % intervals of the mean and of the median: the percentile interval
/// corrected for the bootstrap distribution's bias and for the statistic's skewness (the
/// jackknife's acceleration), which holds its level at small n for skewed metrics (an
/// overshoot, a settling time) where the percentile interval undercovers. The resamples of n
/// values depend only on (seed, n): drawn once per n and reused for every metric of that size,
/// which makes a report's thousands of intervals cheap and each one reproducible on its own.
class Bootstrap {
 public:
  explicit Bootstrap(std::uint64_t seed = kBootstrapSeed, std::size_t resamples = kBootstrapResamples);
  struct Ci {
    Interval mean, median;
  };
  /// The intervals for `v` (NaN bounds for an empty `v`).
  Ci ci(std::span<const double> v);
  /// The interval of the mean only.
  Interval mean_ci(std::span<const double> v);

 private:
  // counts[r * n + j]: how often the resample r takes sorted value j.
  const std::vector<std::uint32_t>& counts(std::size_t n);
  std::uint64_t seed_;
  std::size_t resamples_;
  std::map<std::size_t, std::vector<std::uint32_t>> counts_;
};

/// The distribution of one metric over the samples that ended ok and have a value: the
/// statistics are conditional on that, and `n` of `n_samples` says on how many.
struct Summary {
  std::size_t n = 0;          ///< values summarised (the defined ones)
  std::size_t n_samples = 0;  ///< samples of the run, defined or not
  double mean = 0, median = 0, p5 = 0, p95 = 0, worst = 0;
  Interval mean_ci, median_ci;  ///< 95 %, bootstrap; NaN bounds below kMinIntervalN values
};
/// `worst_is_max`: the worst value is the largest (an error) or else the smallest (a bandwidth).
Summary summarize(std::span<const double> v, bool worst_is_max, Bootstrap& bootstrap);

/// a − b over paired samples, and who wins each pair (`lower_is_better` decides).
struct Paired {
  std::size_t n = 0;  ///< pairs with both values defined: the mean difference's
  double mean_diff = 0;
  Interval ci;  ///< 95 % bootstrap interval of the mean difference; NaN below kMinIntervalN pairs
  /// Over n_pairs: the n defined pairs, and those decided by a missing value or a failed sample
  /// (decided_by_missing: a defined value beats a missing one whose metric's rule is "worst",
  /// and an ok sample beats a failed one; both missing is a tie).
  std::size_t a_wins = 0, b_wins = 0, ties = 0;
  std::size_t n_pairs = 0, decided_by_missing = 0;
  bool excludes_zero() const { return n >= kMinIntervalN && (ci.lo > 0 || ci.hi < 0); }
};
/// `a` and `b` of one length, every value defined (n_pairs = n).
Paired paired(std::span<const double> a, std::span<const double> b, bool lower_is_better, Bootstrap& bootstrap);

}  // namespace ctrlbench::stats
