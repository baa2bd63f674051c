#pragma once
/// @file
/// Per-step compute times in log-spaced bins: small enough to keep for every run of a report
/// (82 counts), fine enough to draw the whole distribution (a bin spans 10^(1/10) ≈ 1.26×),
/// and honest about outliers: nothing is dropped, the last bin holds everything from 0.1 s.

#include <array>
#include <cstddef>
#include <cstdint>

namespace ctrlbench {

class StepHistogram {
 public:
  static constexpr double kFirstEdgeNs = 1.0;
  static constexpr int kBinsPerDecade = 10;
  static constexpr int kDecades = 8;
  /// Bin 0 holds times below 1 ns (a step below the clock's resolution is timed as 0),
  /// bins 1 … 80 the decades 1 ns … 1e8 ns, bin 81 everything from 1e8 ns on.
  static constexpr std::size_t kBins = kBinsPerDecade * kDecades + 2;

  /// The bin of a time in ns; NaN goes to bin 0 (it cannot be below or above anything).
  static std::size_t bin_of(double ns) noexcept;
  /// Bin edges in ns: bin i holds [lower_edge(i), upper_edge(i)); 0 and +inf at the ends.
  static double lower_edge(std::size_t bin) noexcept;
  static double upper_edge(std::size_t bin) noexcept;

  void add(double ns) noexcept { ++counts_[bin_of(ns)]; }
  std::uint64_t total() const noexcept;
  const std::array<std::uint64_t, kBins>& counts() const noexcept { return counts_; }
  std::array<std::uint64_t, kBins>& counts() noexcept { return counts_; }

  /// The upper edge of the first bin at which the cumulative share reaches q (q in [0, 1]):
  /// the quantile, rounded up to a bin edge; 0 for an empty histogram.
  double quantile_upper_edge(double q) const noexcept;

 private:
  std::array<std::uint64_t, kBins> counts_{};
};

}  // namespace ctrlbench
