// The per-step histogram: every edge where it belongs, nothing lost, quantiles within a bin.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/step_histogram.hpp"
#include "sim/timing.hpp"

namespace ctrlbench {
namespace {

using H = StepHistogram;

TEST(StepHistogram, EveryEdgeStartsItsBinAndTheTimeJustBelowBelongsToTheBinBefore) {
  for (std::size_t bin = 1; bin + 1 < H::kBins; ++bin) {
    const double edge = H::lower_edge(bin);
    EXPECT_EQ(H::bin_of(edge), bin) << edge;
    EXPECT_EQ(H::bin_of(std::nextafter(edge, 0.0)), bin - 1) << edge;
    EXPECT_LT(H::lower_edge(bin), H::upper_edge(bin));
    EXPECT_EQ(H::upper_edge(bin - 1), edge);
  }
  EXPECT_NEAR(H::lower_edge(11), 10.0, 1e-12);       // one decade after 1 ns
  EXPECT_NEAR(H::upper_edge(H::kBins - 2), 1e8, 1e-4);  // the last finite edge
}

TEST(StepHistogram, TheEndsTakeWhatNoEdgeBounds) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double ns : {0.0, -1.0, 0.999, std::numeric_limits<double>::denorm_min(), std::nan("")}) {
    EXPECT_EQ(H::bin_of(ns), 0u) << ns;
  }
  for (double ns : {1e8, 3e9, inf, std::numeric_limits<double>::max()}) EXPECT_EQ(H::bin_of(ns), H::kBins - 1) << ns;
  EXPECT_EQ(H::lower_edge(0), 0.0);
  EXPECT_EQ(H::upper_edge(H::kBins - 1), inf);
}

TEST(StepHistogram, CountsEveryStepAndItsQuantilesFallInTheBinOfTheExactOnes) {
  std::mt19937_64 gen(42);
  std::lognormal_distribution<double> times(std::log(40.0), 0.6);  // ns, with a heavy tail
  H h;
  std::vector<double> all;
  for (int i = 0; i < 20000; ++i) {
    const double ns = i % 1000 == 0 ? 5e7 * (1 + i % 3) : times(gen);  // a few interrupts
    h.add(ns);
    all.push_back(ns);
  }
  std::sort(all.begin(), all.end());
  EXPECT_EQ(h.total(), all.size());
  for (double q : {0.01, 0.5, 0.9, 0.99, 0.999, 1.0}) {
    const double exact = quantile(all, q);
    const double edge = h.quantile_upper_edge(q);
    EXPECT_LT(exact, edge) << q;
    EXPECT_GE(exact, H::lower_edge(H::bin_of(edge) - 1)) << q;  // the bin that edge closes
  }
  EXPECT_EQ(H().quantile_upper_edge(0.5), 0.0);
}

}  // namespace
}  // namespace ctrlbench
