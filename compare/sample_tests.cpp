#include "compare/sample_tests.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "compare/judging.hpp"
#include "core/stats/exact_tests.hpp"
#include "core/stats/shift.hpp"
#include "core/stats/statistics.hpp"

namespace ctrlbench::report::sample_tests {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The interval's alpha: the rule's, kept where Student's t quantile is defined.
double shift_alpha(const Rule& rule) { return std::clamp(rule.alpha, 1e-12, 0.5); }

// What one metric's samples are in a pair of runs: the values as judged (|x| for a signed
// error), NaN where a sample failed or has none; and which samples ran ok.
struct Side {
  std::vector<double> value;
  std::vector<bool> ok;
};

Side side_of(const SampleSet& s, const std::vector<double>& values, Direction d) {
  Side out;
  for (std::size_t i = 0; i < s.status.size(); ++i) {
    const bool ok = s.status[i] == "ok";
    out.ok.push_back(ok);
    out.value.push_back(ok && std::isfinite(values[i]) ? judging::judged_value(values[i], d) : kNaN);
  }
  return out;
}

double share(std::size_t k, std::size_t n) { return n ? static_cast<double>(k) / static_cast<double>(n) : kNaN; }

// Two shares, k of n a side, and on the same draws how many samples left the counted set
// (counted in the base, not in the new report) or entered it.
struct Shares {
  std::size_t kb = 0, nb = 0, kn = 0, nn = 0, left = 0, entered = 0;
};

// The exact test of two shares: McNemar's on the samples that left or entered the counted set
// on the same draws, Fisher's otherwise. Equal counts (none left or entered, equal shares)
// give p = 1: a test that cannot reject only weakens the correction of the others (Tarone
// 1990), and is not made. `higher_is_better`: the share's direction.
void add_share_test(const std::string& id, const std::string& metric, const Shares& s, bool paired,
                    bool higher_is_better, const Rule& rule, Tests& out) {
  if (paired ? s.left + s.entered == 0 : s.kb * s.nn == s.kn * s.nb) return;
  const double p = paired ? stats::mcnemar_exact_p(s.left, s.entered) : stats::fisher_exact_p(s.kb, s.nb, s.kn, s.nn);
  const double base = share(s.kb, s.nb), next = share(s.kn, s.nn), diff = next - base;
  const Direction d = rule.direction == Direction::informational ? Direction::informational
                      : higher_is_better                         ? Direction::higher
                                                                 : Direction::lower;
  // A share's own tolerance: the failure rate's rule is about shares; a metric's is in its
  // unit (an overshoot's abs_tol of 1 % would hide any share), so its share has none.
  const double tol = rule.metric == "failure_rate" ? std::max(rule.abs_tol, rule.rel_tol * std::abs(base)) : 0.0;
  out.tests.push_back({.change = {.id = id, .metric = metric, .verdict = judging::verdict_of(d, diff),
                                  .rule = paired ? AccuracyRule::mcnemar_exact : AccuracyRule::fisher_exact,
                                  .base = base, .next = next, .ratio = base != 0 ? next / base : 0.0, .p_value = p},
                       .alpha = shift_alpha(rule),
                       .beyond_tolerance = std::abs(diff) > tol});
}

// failure_rate: the share of samples that failed.
void add_failures(const Run& b, const Run& n, bool paired, const Rule& rule, Tests& out) {
  const SampleSet &sb = *b.samples, &sn = *n.samples;
  auto failed = [](const SampleSet& s, std::size_t i) { return s.status[i] != "ok"; };
  Shares s{.nb = sb.status.size(), .nn = sn.status.size()};
  for (std::size_t i = 0; i < s.nb; ++i) s.kb += failed(sb, i);
  for (std::size_t i = 0; i < s.nn; ++i) s.kn += failed(sn, i);
  if (paired) {
    for (std::size_t i = 0; i < s.nb; ++i) {
      s.left += failed(sb, i) && !failed(sn, i);
      s.entered += failed(sn, i) && !failed(sb, i);
    }
  }
  add_share_test(b.id, "failure_rate", s, paired, false, rule, out);
}

// The share of ok samples with a value, where some ok sample lacks one.
void add_defined_share(const std::string& id, const std::string& metric, const Side& xb, const Side& xn,
                       bool paired, const Rule& rule, Tests& out) {
  Shares s;
  for (std::size_t i = 0; i < xb.ok.size(); ++i) {
    s.nb += xb.ok[i];
    s.kb += !std::isnan(xb.value[i]);
  }
  for (std::size_t i = 0; i < xn.ok.size(); ++i) {
    s.nn += xn.ok[i];
    s.kn += !std::isnan(xn.value[i]);
  }
  if (s.nb == 0 || s.nn == 0 || (s.kb == s.nb && s.kn == s.nn)) return;  // all failed: failure_rate judges
  if (paired) {
    for (std::size_t i = 0; i < xb.ok.size(); ++i) {
      if (!xb.ok[i] || !xn.ok[i]) continue;
      s.left += !std::isnan(xb.value[i]) && std::isnan(xn.value[i]);
      s.entered += std::isnan(xb.value[i]) && !std::isnan(xn.value[i]);
    }
  }
  add_share_test(id, metric + " (share of ok samples with a value)", s, paired, true, rule, out);
}

// The values' mean shift, from kMinIntervalN values (pairs) a side.
void add_value_shift(const std::string& id, const std::string& metric, const Side& xb, const Side& xn,
                     bool paired, const Rule& rule, Tests& out) {
  std::vector<double> vb, vn;
  if (paired) {
    for (std::size_t i = 0; i < xb.value.size(); ++i) {
      if (std::isnan(xb.value[i]) || std::isnan(xn.value[i])) continue;
      vb.push_back(xb.value[i]);
      vn.push_back(xn.value[i]);
    }
  } else {
    std::copy_if(xb.value.begin(), xb.value.end(), std::back_inserter(vb), [](double x) { return !std::isnan(x); });
    std::copy_if(xn.value.begin(), xn.value.end(), std::back_inserter(vn), [](double x) { return !std::isnan(x); });
  }
  if (std::min(vb.size(), vn.size()) < stats::kMinIntervalN) {
    ++out.too_few_values;
    return;
  }
  const double alpha = shift_alpha(rule);
  const stats::Shift s = paired ? stats::paired_shift(vb, vn, alpha) : stats::welch_shift(vb, vn, alpha);
  if (std::isnan(s.p_value)) return;  // a spread that overflows (values near 1e154) has no p
  const double tol = std::max(rule.abs_tol, rule.rel_tol * std::abs(s.base_mean));
  out.tests.push_back({.change = {.id = id, .metric = metric, .verdict = judging::verdict_of(rule.direction, s.diff),
                                  .rule = paired ? AccuracyRule::paired : AccuracyRule::unpaired,
                                  .base = s.base_mean, .next = s.next_mean,
                                  .ratio = s.base_mean != 0 ? s.next_mean / s.base_mean : 0.0,
                                  .p_value = s.p_value, .ci_lo = s.ci.lo, .ci_hi = s.ci.hi, .ci_level = 1 - alpha},
                       .alpha = alpha,
                       .beyond_tolerance = std::abs(s.diff) > tol});
}

}  // namespace

void add(const Run& b, const Run& n, bool paired, const std::string& metric, const Rule& rule, Tests& out) {
  if (metric == "failure_rate") {
    add_failures(b, n, paired, rule, out);
    return;
  }
  const auto ib = b.samples->metrics.find(metric), in = n.samples->metrics.find(metric);
  if (ib == b.samples->metrics.end() || in == n.samples->metrics.end()) return;
  const Side xb = side_of(*b.samples, ib->second, rule.direction);
  const Side xn = side_of(*n.samples, in->second, rule.direction);
  add_value_shift(b.id, metric, xb, xn, paired, rule, out);
  add_defined_share(b.id, metric, xb, xn, paired, rule, out);
}

void settle(const Tests& t, stats::Correction correction, Comparison& c) {
  // The family: every test that can regress. An informational metric's change is only listed
  // (Verdict::changed), at its own p, and does not weaken the correction of the others.
  std::vector<double> p;
  std::vector<std::size_t> family;
  for (std::size_t i = 0; i < t.tests.size(); ++i) {
    if (t.tests[i].change.verdict == Verdict::changed) continue;
    family.push_back(i);
    p.push_back(t.tests[i].change.p_value);
  }
  const std::vector<double> corrected = stats::adjust_p_values(p, correction);
  std::vector<double> adjusted(t.tests.size());
  for (std::size_t i = 0; i < t.tests.size(); ++i) adjusted[i] = t.tests[i].change.p_value;
  for (std::size_t k = 0; k < family.size(); ++k) adjusted[family[k]] = corrected[k];
  c.correction = correction;
  c.too_few_values += t.too_few_values;
  for (std::size_t i = 0; i < t.tests.size(); ++i) {
    const Test& test = t.tests[i];
    ++c.tests_by_rule[std::string(to_string(test.change.rule))];
    if (!test.beyond_tolerance) continue;
    if (!(adjusted[i] < test.alpha)) {
      ++c.within_noise;
      continue;
    }
    Change ch = test.change;
    ch.p_adjusted = adjusted[i];
    c.changes.push_back(std::move(ch));
  }
}

}  // namespace ctrlbench::report::sample_tests
