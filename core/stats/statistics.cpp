#include "core/stats/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/math/distributions/normal.hpp>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_int_distribution.hpp>

#include "core/stream_key.hpp"

namespace ctrlbench::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kCachedSizes = 4;  // most metrics of a report share one or two sample counts

// The value at 0-based position `k` of the resample whose counts over sorted `v` are `c`.
double at_position(std::span<const double> v, const std::uint32_t* c, std::size_t k) {
  std::size_t seen = 0;
  for (std::size_t j = 0; j < v.size(); ++j) {
    seen += c[j];
    if (seen > k) return v[j];
  }
  return v.back();
}

// The value at position `k` of sorted `v` with its element `i` left out.
double without(std::span<const double> v, std::size_t i, std::size_t k) { return k < i ? v[k] : v[k + 1]; }

// The median of sorted `v` (n ≥ 2) without element `i`: the jackknife value of the median.
double median_without(std::span<const double> v, std::size_t i) {
  const std::size_t m = v.size() - 1;
  const double lo = without(v, i, (m - 1) / 2);
  return m % 2 ? lo : 0.5 * (lo + without(v, i, m / 2));
}

// The BCa interval (Efron 1987; Efron & Tibshirani 1993, ch. 14.3) at 95 % from the sorted
// bootstrap replicates of a statistic, its value on the data, and the jackknife's deviations
// d_i = mean of θ(·) − θ(i). The bias correction z0 is the normal quantile of the share of
// replicates below the estimate (ties count half; clamped within half a replicate of 0 and 1),
// the acceleration a the jackknife's skewness: a = Σ d³ / (6 (Σ d²)^1.5). The bounds are the
// replicates' quantiles at Φ(z0 + (z0 + z) / (1 − a (z0 + z))) for z = ±1.96. With z0 = a = 0
// this is the percentile interval; otherwise it follows a skewed statistic's own asymmetry,
// and each endpoint's coverage error is O(1/n) against the percentile's O(1/√n).
Interval bca(std::span<const double> replicates, double estimate, std::span<const double> deviations) {
  const boost::math::normal unit;
  const double b = static_cast<double>(replicates.size());
  const auto below = std::lower_bound(replicates.begin(), replicates.end(), estimate) - replicates.begin();
  const auto not_above = std::upper_bound(replicates.begin(), replicates.end(), estimate) - replicates.begin();
  const double share = std::clamp((static_cast<double>(below) + static_cast<double>(not_above)) / (2 * b),
                                  0.5 / b, 1 - 0.5 / b);
  const double z0 = boost::math::quantile(unit, share);
  double d2 = 0, d3 = 0;
  for (const double d : deviations) {
    d2 += d * d;
    d3 += d * d * d;
  }
  double a = d2 > 0 ? d3 / (6 * std::pow(d2, 1.5)) : 0.0;
  if (!std::isfinite(a)) a = 0;  // d2 overflowed: values near 1e154 get the bias correction alone
  auto level = [&](double z) {
    const double w = z0 + z, den = 1 - a * w;  // |a| < 1/6 for any jackknife: den stays positive
    const double p = den > 0 ? boost::math::cdf(unit, z0 + w / den) : (w > 0 ? 1.0 : 0.0);
    return std::clamp(p, 0.0, 1.0);
  };
  const double z = boost::math::quantile(unit, 0.975);
  return {quantile_sorted(replicates, level(-z)), quantile_sorted(replicates, level(z))};
}

// The jackknife deviations of the mean, taken directly: mean − (Σx − x_i)/(n − 1) is
// (x_i − x̄)/(n − 1), without the cancellation of two nearly equal means.
std::vector<double> mean_deviations(std::span<const double> v) {
  double sum = 0;
  for (const double x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  std::vector<double> out;
  out.reserve(v.size());
  for (const double x : v) out.push_back((x - mean) / static_cast<double>(v.size() - 1));
  return out;
}

// The jackknife deviations of any statistic from its leave-one-out values.
std::vector<double> deviations_of(std::vector<double> values) {
  double mean = 0;
  for (const double t : values) mean += t;
  mean /= static_cast<double>(values.size());
  for (double& t : values) t = mean - t;
  return values;
}

}  // namespace

double quantile_sorted(std::span<const double> v, double p) {
  if (v.empty()) return kNaN;
  const double h = (static_cast<double>(v.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Bootstrap::Bootstrap(std::uint64_t seed, std::size_t resamples) : seed_(seed), resamples_(resamples) {
  if (resamples < 2) throw std::invalid_argument("bootstrap: at least 2 resamples");
}

const std::vector<std::uint32_t>& Bootstrap::counts(std::size_t n) {
  auto it = counts_.find(n);
  if (it != counts_.end()) return it->second;
  if (counts_.size() >= kCachedSizes) counts_.clear();  // 2000 × 10 000 samples is 80 MB a size
  std::vector<std::uint32_t> c(resamples_ * n, 0);
  boost::random::mt19937_64 engine(stream_seed(StreamKind::bootstrap, seed_, n));
  boost::random::uniform_int_distribution<std::size_t> pick(0, n - 1);
  for (std::size_t r = 0; r < resamples_; ++r) {
    for (std::size_t i = 0; i < n; ++i) ++c[r * n + pick(engine)];
  }
  return counts_.emplace(n, std::move(c)).first->second;
}

Bootstrap::Ci Bootstrap::ci(std::span<const double> values) {
  if (values.empty()) return {{kNaN, kNaN}, {kNaN, kNaN}};
  std::vector<double> v(values.begin(), values.end());
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const std::vector<std::uint32_t>& c = counts(n);
  std::vector<double> means(resamples_), medians(resamples_);
  for (std::size_t r = 0; r < resamples_; ++r) {
    const std::uint32_t* cr = c.data() + r * n;
    double sum = 0;
    for (std::size_t j = 0; j < n; ++j) sum += cr[j] * v[j];
    means[r] = sum / static_cast<double>(n);
    // The median as quantile_sorted(·, 0.5) takes it: the middle value, or the mean of the two.
    const double lo = at_position(v, cr, (n - 1) / 2);
    medians[r] = n % 2 ? lo : 0.5 * (lo + at_position(v, cr, n / 2));
  }
  std::sort(means.begin(), means.end());
  std::sort(medians.begin(), medians.end());
  if (n < 2) return {{means.front(), means.back()}, {medians.front(), medians.back()}};
  std::vector<double> jack_medians(n);
  for (std::size_t i = 0; i < n; ++i) jack_medians[i] = median_without(v, i);
  double sum = 0;
  for (const double x : values) sum += x;  // in the given order: the estimate is the report's mean
  return {bca(means, sum / static_cast<double>(n), mean_deviations(v)),
          bca(medians, quantile_sorted(v, 0.5), deviations_of(std::move(jack_medians)))};
}

Interval Bootstrap::mean_ci(std::span<const double> values) {
  if (values.empty()) return {kNaN, kNaN};
  // The values in their given order: the resample counts index them directly (a mean needs no sort).
  const std::size_t n = values.size();
  const std::vector<std::uint32_t>& c = counts(n);
  std::vector<double> means(resamples_);
  for (std::size_t r = 0; r < resamples_; ++r) {
    double sum = 0;
    for (std::size_t j = 0; j < n; ++j) sum += c[r * n + j] * values[j];
    means[r] = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  if (n < 2) return {means.front(), means.back()};
  double sum = 0;
  for (const double x : values) sum += x;
  return bca(means, sum / static_cast<double>(n), mean_deviations(values));
}

Summary summarize(std::span<const double> values, bool worst_is_max, Bootstrap& bootstrap) {
  Summary s;
  s.n = values.size();
  if (values.empty()) {
    s.mean = s.median = s.p5 = s.p95 = s.worst = kNaN;
    s.mean_ci = s.median_ci = {kNaN, kNaN};
    return s;
  }
  std::vector<double> v(values.begin(), values.end());
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (const double x : values) sum += x;  // in sample order: the same bits as a reader's own sum
  s.mean = sum / static_cast<double>(v.size());
  s.median = quantile_sorted(v, 0.5);
  s.p5 = quantile_sorted(v, 0.05);
  s.p95 = quantile_sorted(v, 0.95);
  s.worst = worst_is_max ? v.back() : v.front();
  if (v.size() < kMinIntervalN) {
    s.mean_ci = s.median_ci = {kNaN, kNaN};
    return s;
  }
  const Bootstrap::Ci ci = bootstrap.ci(values);
  s.mean_ci = ci.mean;
  s.median_ci = ci.median;
  return s;
}

Paired paired(std::span<const double> a, std::span<const double> b, bool lower_is_better, Bootstrap& bootstrap) {
  if (a.size() != b.size()) throw std::invalid_argument("paired: samples of different lengths");
  Paired p;
  p.n = a.size();
  std::vector<double> d(a.size());
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d[i] = a[i] - b[i];
    sum += d[i];
    if (a[i] == b[i]) {
      ++p.ties;
    } else if ((a[i] < b[i]) == lower_is_better) {
      ++p.a_wins;
    } else {
      ++p.b_wins;
    }
  }
  p.n_pairs = p.n;
  p.mean_diff = p.n ? sum / static_cast<double>(p.n) : kNaN;
  p.ci = p.n >= kMinIntervalN ? bootstrap.mean_ci(d) : Interval{kNaN, kNaN};
  return p;
}

}  // namespace ctrlbench::stats
