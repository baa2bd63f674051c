// The coverage of the report's 95 % intervals (BCa bootstrap, core/stats/statistics.hpp),
// simulated: 1000 samples of n values from a known distribution, and the share of intervals
// that hold the distribution's true mean and median. At n = 200 it must lie within 93–97 %
// (the binomial standard error of 1000 replications is 0.7 %); at n = 20 it is stated (a
// skewed metric's interval undercovers at small n whatever the method) and held to a floor.
// docs/monte-carlo.md quotes these figures.
#include <cmath>
#include <cstdio>

#include <boost/random/exponential_distribution.hpp>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <gtest/gtest.h>

#include "core/stats/statistics.hpp"

namespace ctrlbench::stats {
namespace {

constexpr int kReps = 1000;

struct Coverage {
  double mean = 0, median = 0;  // shares in [0, 1]
};

template <class Distribution>
Coverage simulate(Distribution distribution, std::size_t n, double true_mean, double true_median, std::uint64_t seed) {
  Bootstrap bootstrap;
  boost::random::mt19937_64 engine(seed);
  std::vector<double> v(n);
  int mean_in = 0, median_in = 0;
  for (int rep = 0; rep < kReps; ++rep) {
    for (double& x : v) x = distribution(engine);
    const Bootstrap::Ci ci = bootstrap.ci(v);
    mean_in += ci.mean.lo <= true_mean && true_mean <= ci.mean.hi;
    median_in += ci.median.lo <= true_median && true_median <= ci.median.hi;
  }
  return {mean_in / double(kReps), median_in / double(kReps)};
}

void state(const char* what, std::size_t n, const Coverage& c) {
  std::printf("coverage, %s, n = %zu: mean %.1f %%, median %.1f %%\n", what, n, 100 * c.mean, 100 * c.median);
  ::testing::Test::RecordProperty(std::string(what) + "_n" + std::to_string(n) + "_mean_pct",
                                  std::to_string(100 * c.mean));
}

TEST(BootstrapCoverage, NormalValuesAt200And20) {
  const boost::random::normal_distribution<double> normal(5.0, 2.0);
  const Coverage large = simulate(normal, 200, 5.0, 5.0, 1);
  state("normal", 200, large);
  EXPECT_GE(large.mean, 0.93);
  EXPECT_LE(large.mean, 0.97);
  EXPECT_GE(large.median, 0.93);
  EXPECT_LE(large.median, 0.97);
  const Coverage small = simulate(normal, 20, 5.0, 5.0, 2);
  state("normal", 20, small);
  EXPECT_GE(small.mean, 0.90);
  EXPECT_GE(small.median, 0.90);
}

// Exponential values (skewness 2), as an overshoot or a settling time is skewed: mean 1,
// median ln 2.
TEST(BootstrapCoverage, SkewedValuesAt200And20) {
  const boost::random::exponential_distribution<double> exponential(1.0);
  const Coverage large = simulate(exponential, 200, 1.0, std::log(2.0), 3);
  state("exponential", 200, large);
  EXPECT_GE(large.mean, 0.93);
  EXPECT_LE(large.mean, 0.97);
  EXPECT_GE(large.median, 0.93);
  EXPECT_LE(large.median, 0.97);
  const Coverage small = simulate(exponential, 20, 1.0, std::log(2.0), 4);
  state("exponential", 20, small);
  EXPECT_GE(small.mean, 0.88);
  EXPECT_GE(small.median, 0.88);
}

// The mean of right-skewed values has a long right tail: the BCa interval stretches toward it.
// On the exponential quantiles of n = 50 the upper half-width is 1.31–1.46 times the lower
// over five resample seeds of SciPy's formulas re-implemented in NumPy (1.49 with these
// resamples); with no acceleration 1.10–1.29, with its sign flipped 0.93–1.12 (1.07 here:
// scripts/mutation-check.sh's bca-acceleration-sign-flipped). A symmetric interval gives 1.
TEST(BootstrapCoverage, TheIntervalOfASkewedMeanStretchesTowardItsTail) {
  constexpr std::size_t n = 50;
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = -std::log(1 - (static_cast<double>(i) + 0.5) / n);
  Bootstrap bootstrap;
  const Interval ci = bootstrap.mean_ci(v);
  double mean = 0;
  for (const double x : v) mean += x / n;
  const double ratio = (ci.hi - mean) / (mean - ci.lo);
  std::printf("upper over lower half-width of the mean's interval: %.3f\n", ratio);
  EXPECT_GT(ratio, 1.25);
  EXPECT_LT(ratio, 1.8);
}

}  // namespace
}  // namespace ctrlbench::stats
