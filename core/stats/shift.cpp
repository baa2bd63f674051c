#include "core/stats/shift.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <boost/math/distributions/students_t.hpp>

namespace ctrlbench::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Moments {
  double mean = kNaN, var = kNaN;  // var: unbiased, NaN below 2 values
};

Moments moments(std::span<const double> v) {
  Moments m;
  if (v.empty()) return m;
  double sum = 0;
  for (const double x : v) sum += x;
  m.mean = sum / static_cast<double>(v.size());
  if (v.size() < 2) return m;
  double ss = 0;  // two passes: no cancellation of a large mean
  for (const double x : v) ss += (x - m.mean) * (x - m.mean);
  m.var = ss / static_cast<double>(v.size() - 1);
  return m;
}

void check_alpha(double alpha) {
  if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument("shift: alpha " + std::to_string(alpha) + " not in (0, 1)");
}

// diff ± t(1 − alpha/2; df)·se; a zero standard error (every difference equal) is the point.
Interval t_interval(double diff, double se, double df, double alpha) {
  if (!std::isfinite(se)) return {kNaN, kNaN};
  if (se == 0) return {diff, diff};
  const double t = boost::math::quantile(boost::math::students_t(df), 1 - alpha / 2);
  return {diff - t * se, diff + t * se};
}

// Two-sided p of t = diff / se with `df` degrees of freedom.
double t_p_value(double diff, double se, double df) {
  if (!std::isfinite(se)) return kNaN;
  if (se == 0) return diff == 0 ? 1.0 : 0.0;
  const double t = std::abs(diff) / se;
  return std::min(1.0, 2 * boost::math::cdf(boost::math::complement(boost::math::students_t(df), t)));
}

}  // namespace

Shift paired_shift(std::span<const double> base, std::span<const double> next, double alpha) {
  check_alpha(alpha);
  if (base.size() != next.size()) throw std::invalid_argument("paired_shift: samples of different lengths");
  Shift s;
  s.paired = true;
  s.n_base = s.n_next = base.size();
  std::vector<double> d(base.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = next[i] - base[i];
  s.base_mean = moments(base).mean;
  s.next_mean = moments(next).mean;
  const Moments m = moments(d);
  s.diff = m.mean;
  const double n = static_cast<double>(d.size());
  s.ci = t_interval(m.mean, std::sqrt(m.var / n), n - 1, alpha);
  s.p_value = t_p_value(m.mean, std::sqrt(m.var / n), n - 1);
  return s;
}

Shift welch_shift(std::span<const double> base, std::span<const double> next, double alpha) {
  check_alpha(alpha);
  Shift s;
  s.n_base = base.size();
  s.n_next = next.size();
  const Moments b = moments(base), x = moments(next);
  s.base_mean = b.mean;
  s.next_mean = x.mean;
  s.diff = x.mean - b.mean;
  const double vb = b.var / static_cast<double>(base.size()), vx = x.var / static_cast<double>(next.size());
  // Welch–Satterthwaite: (vb + vx)² / (vb²/(nb − 1) + vx²/(nx − 1)).
  const double df = (vb + vx) * (vb + vx) /
                    (vb * vb / static_cast<double>(base.size() - 1) + vx * vx / static_cast<double>(next.size() - 1));
  s.ci = t_interval(s.diff, std::sqrt(vb + vx), df, alpha);
  s.p_value = t_p_value(s.diff, std::sqrt(vb + vx), df);
  return s;
}

}  // namespace ctrlbench::stats
