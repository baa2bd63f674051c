#include "core/step_histogram.hpp"

#include <cmath>
#include <limits>
#include <numeric>

namespace ctrlbench {

double StepHistogram::lower_edge(std::size_t bin) noexcept {
  if (bin == 0) return 0.0;
  return kFirstEdgeNs * std::pow(10.0, static_cast<double>(bin - 1) / kBinsPerDecade);
}

double StepHistogram::upper_edge(std::size_t bin) noexcept {
  if (bin + 1 >= kBins) return std::numeric_limits<double>::infinity();
  return lower_edge(bin + 1);
}

std::size_t StepHistogram::bin_of(double ns) noexcept {
  if (!(ns >= kFirstEdgeNs)) return 0;
  const double position = std::floor(std::log10(ns / kFirstEdgeNs) * kBinsPerDecade);
  if (position >= static_cast<double>(kBins - 2)) return kBins - 1;
  auto bin = static_cast<std::size_t>(position) + 1;
  // log10 rounds: a time on an edge belongs to the bin that starts there.
  if (ns < lower_edge(bin)) --bin;
  if (ns >= upper_edge(bin)) ++bin;
  return bin;
}

std::uint64_t StepHistogram::total() const noexcept {
  return std::accumulate(counts_.begin(), counts_.end(), std::uint64_t{0});
}

double StepHistogram::quantile_upper_edge(double q) const noexcept {
  const std::uint64_t n = total();
  if (n == 0) return 0.0;
  const double need = q * static_cast<double>(n);
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += counts_[i];
    if (seen > 0 && static_cast<double>(seen) >= need) return upper_edge(i);
  }
  return upper_edge(kBins - 1);
}

}  // namespace ctrlbench
