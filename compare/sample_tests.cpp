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

// A proportion test's entry: `base`, `next` the two shares, `higher_is_better` its direction.
Test proportion_test(const std::string& id, const std::string& metric, const Rule& rule, AccuracyRule kind,
                     double base, double next, double p, bool higher_is_better) {
  const double diff = next - base;
  const Direction d = rule.direction == Direction::informational ? Direction::informational
                      : higher_is_better                         ? Direction::higher
                                                                 : Direction::lower;
  // A share's own tolerance: the failure rate's rule is about shares; a metric's is in its
  // unit (an overshoot's abs_tol of 1 % would hide any share), so its share has none.
  const double tol = rule.metric == "failure_rate" ? std::max(rule.abs_tol, rule.rel_tol * std::abs(base)) : 0.0;
  return {.change = {.id = id, .metric = metric, .verdict = judging::verdict_of(d, diff), .rule = kind,
                     .base = base, .next = next, .ratio = base != 0 ? next / base : 0.0, .p_value = p},
          .alpha = shift_alpha(rule),
          .beyond_tolerance = std::abs(diff) > tol};
}

// failure_rate: how many samples failed, exactly.
void add_failures(const Run& b, const Run& n, bool paired, const Rule& rule, Tests& out) {
  const SampleSet &sb = *b.samples, &sn = *n.samples;
  auto failed = [](const SampleSet& s, std::size_t i) { return s.status[i] != "ok"; };
  std::size_t fb = 0, fn = 0, only_next = 0, only_base = 0;
  for (std::size_t i = 0; i < sb.status.size(); ++i) fb += failed(sb, i);
  for (std::size_t i = 0; i < sn.status.size(); ++i) fn += failed(sn, i);
  if (paired) {
    for (std::size_t i = 0; i < sb.status.size(); ++i) {
      only_next += failed(sn, i) && !failed(sb, i);
      only_base += failed(sb, i) && !failed(sn, i);
    }
  }
  // Equal counts (none failed anywhere, or every difference cancels) give p = 1: a test that
  // cannot reject only weakens the correction of the others (Tarone 1990).
  if (paired ? only_base + only_next == 0 : fb * sn.status.size() == fn * sb.status.size()) return;
  const double p = paired ? stats::mcnemar_exact_p(only_base, only_next)
                          : stats::fisher_exact_p(fb, sb.status.size(), fn, sn.status.size());
  out.tests.push_back(proportion_test(b.id, "failure_rate", rule,
                                      paired ? AccuracyRule::mcnemar_exact : AccuracyRule::fisher_exact,
                                      share(fb, sb.status.size()), share(fn, sn.status.size()), p, false));
}

// The share of ok samples with a value, where some ok sample lacks one.
void add_defined_share(const std::string& id, const std::string& metric, const Side& xb, const Side& xn,
                       bool paired, const Rule& rule, Tests& out) {
  std::size_t kb = 0, okb = 0, kn = 0, okn = 0, lost = 0, gained = 0;
  for (std::size_t i = 0; i < xb.ok.size(); ++i) {
    okb += xb.ok[i];
    kb += !std::isnan(xb.value[i]);
  }
  for (std::size_t i = 0; i < xn.ok.size(); ++i) {
    okn += xn.ok[i];
    kn += !std::isnan(xn.value[i]);
  }
  if (okb == 0 || okn == 0 || (kb == okb && kn == okn)) return;  // all failed: failure_rate judges
  if (paired) {
    for (std::size_t i = 0; i < xb.ok.size(); ++i) {
      if (!xb.ok[i] || !xn.ok[i]) continue;
      lost += !std::isnan(xb.value[i]) && std::isnan(xn.value[i]);
      gained += std::isnan(xb.value[i]) && !std::isnan(xn.value[i]);
    }
  }
  if (paired ? lost + gained == 0 : kb * okn == kn * okb) return;  // p = 1: cannot reject
  const double p = paired ? stats::mcnemar_exact_p(lost, gained) : stats::fisher_exact_p(kb, okb, kn, okn);
  out.tests.push_back(proportion_test(id, metric + " (share of ok samples with a value)", rule,
                                      paired ? AccuracyRule::mcnemar_exact : AccuracyRule::fisher_exact,
                                      share(kb, okb), share(kn, okn), p, true));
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
  if (std::isnan(s.p_value)) return;  // no spread to judge by: n ≥ 10 makes this unreachable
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
