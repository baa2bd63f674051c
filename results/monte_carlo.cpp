#include "results/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "metrics/metric_table.hpp"
#include "results/json_number.hpp"
#include "results/report.hpp"

namespace ctrlbench::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json numbers(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const double x : v) a.push_back(number(x));
  return a;
}

std::vector<double> numbers(const JsonField& a, std::size_t count) {
  if (!a.json().is_array() || a.size() != count) a.fail("expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> v;
  v.reserve(count);
  for (std::size_t i = 0; i < count; ++i) v.push_back(number(a[i]));
  return v;
}

nlohmann::json interval(const stats::Interval& i) { return nlohmann::json::array({number(i.lo), number(i.hi)}); }
stats::Interval interval(const JsonField& j) {
  if (!j.json().is_array() || j.size() != 2) j.fail("expected [lo, hi]");
  return {number(j[0]), number(j[1])};
}

Direction direction_of(const std::string& name) {
  const MetricInfo* m = find_metric(name);
  return m ? m->direction : Direction::lower;
}

void summarize_run(Run& run, stats::Bootstrap& bootstrap) {
  SampleSet& s = *run.samples;
  const std::size_t count = s.status.size();
  std::size_t failed = 0;
  for (const auto& st : s.status) failed += st != "ok";
  s.failure_rate = count ? static_cast<double>(failed) / static_cast<double>(count) : 0.0;
  s.aggregates.clear();
  run.metrics.clear();
  for (const auto& [name, values] : s.metrics) {
    const std::vector<double> ok = ok_values(s, values);
    stats::Summary sum = stats::summarize(ok, direction_of(name) != Direction::higher, bootstrap);
    sum.n_samples = count;
    s.aggregates[name] = sum;
    run.metrics[name] = sum.mean;
  }
  run.metrics["failure_rate"] = s.failure_rate;
}

// What one sample of a pair contributes to a metric's comparison, best first: a value; ran ok
// but the metric has no value and the metric table says that is the worst (a step that never
// settles); failed. `unranked`: ran ok, no value, and no rule ranks its absence.
enum class Outcome { value, missing_worst, failed, unranked };

Outcome outcome_of(const std::string& status, double value, bool missing_is_worst) {
  if (status != "ok") return Outcome::failed;
  if (std::isfinite(value)) return Outcome::value;
  return missing_is_worst ? Outcome::missing_worst : Outcome::unranked;
}

// A pair that a failure or a missing value decides, added to the defined pairs' verdict. An ok
// sample beats a failed one, whatever its value; a value beats a missing-worst; equal levels
// tie. A sample that is unranked is compared only with a failed one.
void add_decided_by_missing(Outcome a, Outcome b, stats::Paired& p) {
  if (a == Outcome::value && b == Outcome::value) return;
  const bool unranked = a == Outcome::unranked || b == Outcome::unranked;
  if (unranked && a != Outcome::failed && b != Outcome::failed) return;
  const auto rank = [](Outcome o) {
    return static_cast<int>(o == Outcome::unranked ? Outcome::missing_worst : o);
  };
  ++p.n_pairs;
  ++p.decided_by_missing;
  if (rank(a) == rank(b)) {
    ++p.ties;
  } else if (rank(a) < rank(b)) {
    ++p.a_wins;
  } else {
    ++p.b_wins;
  }
}

void pair_runs(const Run& a, const Run& b, std::vector<PairVerdict>& out, stats::Bootstrap& bootstrap) {
  const SampleSet &sa = *a.samples, &sb = *b.samples;
  PairVerdict v{a.id, b.id, {}};
  for (const auto& [name, va] : sa.metrics) {
    const auto it = sb.metrics.find(name);
    const Direction d = direction_of(name);
    if (it == sb.metrics.end()) continue;
    if (d != Direction::lower && d != Direction::higher && d != Direction::abs_lower) continue;
    const MetricInfo* info = find_metric(name);
    const bool missing_is_worst = info && info->missing == Missing::worst;
    std::vector<double> xa, xb;
    std::vector<std::pair<Outcome, Outcome>> undefined;
    for (std::size_t i = 0; i < sa.status.size(); ++i) {
      const double x = va[i], y = it->second[i];
      const Outcome oa = outcome_of(sa.status[i], x, missing_is_worst), ob = outcome_of(sb.status[i], y, missing_is_worst);
      if (oa != Outcome::value || ob != Outcome::value) {
        undefined.emplace_back(oa, ob);
        continue;
      }
      xa.push_back(d == Direction::abs_lower ? std::abs(x) : x);
      xb.push_back(d == Direction::abs_lower ? std::abs(y) : y);
    }
    stats::Paired p = stats::paired(xa, xb, d != Direction::higher, bootstrap);
    for (const auto& [oa, ob] : undefined) add_decided_by_missing(oa, ob, p);
    v.metrics[name] = p;
  }
  out.push_back(std::move(v));
}

}  // namespace

std::string status_of_samples(const std::vector<std::string>& status) {
  if (status.empty()) return "error";
  return std::find(status.begin(), status.end(), "ok") != status.end() ? "ok" : status.front();
}

std::vector<double> ok_values(const SampleSet& s, const std::vector<double>& values) {
  std::vector<double> ok;
  for (std::size_t i = 0; i < s.status.size(); ++i) {
    if (s.status[i] == "ok" && std::isfinite(values[i])) ok.push_back(values[i]);
  }
  return ok;
}

std::string pair_group(const std::string& id) {
  const auto slash = id.find('/');
  return slash == std::string::npos ? id : id.substr(slash);
}

void summarize_samples(Report& r) {
  stats::Bootstrap bootstrap;
  for (Run& run : r.runs) {
    if (run.samples) summarize_run(run, bootstrap);
  }
  r.pairs.clear();
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const Run& a = r.runs[i];
    if (!a.samples) continue;
    for (std::size_t j = i + 1; j < r.runs.size(); ++j) {
      const Run& b = r.runs[j];
      if (!b.samples || pair_group(a.id) != pair_group(b.id) || a.samples->seed != b.samples->seed ||
          a.samples->status.size() != b.samples->status.size()) {
        continue;
      }
      pair_runs(a, b, r.pairs, bootstrap);
    }
  }
}

nlohmann::json to_json(const SampleSet& s) {
  nlohmann::json drawn = nlohmann::json::object(), metrics = nlohmann::json::object(),
                 aggregates = nlohmann::json::object();
  for (const auto& [k, v] : s.drawn) drawn[k] = numbers(v);
  for (const auto& [k, v] : s.metrics) metrics[k] = numbers(v);
  for (const auto& [k, a] : s.aggregates) {
    aggregates[k] = {{"n", a.n},           {"n_samples", a.n_samples}, {"mean", number(a.mean)}, {"median", number(a.median)},
                     {"p5", number(a.p5)}, {"p95", number(a.p95)},   {"worst", number(a.worst)},
                     {"mean_ci95", interval(a.mean_ci)}, {"median_ci95", interval(a.median_ci)}};
  }
  return {{"seed", s.seed},         {"count", s.status.size()}, {"status", s.status},
          {"drawn", drawn},         {"metrics", metrics},       {"failure_rate", s.failure_rate},
          {"aggregates", aggregates}};
}

SampleSet samples_from_json(const JsonField& j) {
  SampleSet s;
  s.seed = j.at("seed").get<std::uint64_t>();
  const auto count = j.at("count").get<std::size_t>();
  if (count > kMaxSamplesPerRun) {
    j.at("count").fail(std::to_string(count) + ", more than the " + std::to_string(kMaxSamplesPerRun) + " a run may have");
  }
  const JsonField status = j.at("status");
  if (status.size() != count) status.fail("expected " + std::to_string(count) + " statuses");
  s.status = status.get<std::vector<std::string>>();
  j.at("drawn").for_each_member([&](const std::string& k, const JsonField& v) { s.drawn[k] = numbers(v, count); });
  j.at("metrics").for_each_member([&](const std::string& k, const JsonField& v) { s.metrics[k] = numbers(v, count); });
  s.failure_rate = number(j.at("failure_rate"));
  j.at("aggregates").for_each_member([&s, count](const std::string& k, const JsonField& a) {
    stats::Summary sum;
    sum.n = a.at("n").get<std::size_t>();
    sum.n_samples = a.get_or("n_samples", count);  // reports before it have not written it
    if (sum.n_samples != count || sum.n > count) a.fail("n and n_samples must not exceed the run's sample count");
    sum.mean = number(a.at("mean"));
    sum.median = number(a.at("median"));
    sum.p5 = number(a.at("p5"));
    sum.p95 = number(a.at("p95"));
    sum.worst = number(a.at("worst"));
    sum.mean_ci = interval(a.at("mean_ci95"));
    sum.median_ci = interval(a.at("median_ci95"));
    s.aggregates[k] = sum;
  });
  return s;
}

nlohmann::json to_json(const PairVerdict& p) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [k, m] : p.metrics) {
    const double n = static_cast<double>(m.n_pairs);
    metrics[k] = {{"n", m.n},
                  {"n_pairs", m.n_pairs},
                  {"decided_by_missing", m.decided_by_missing},
                  {"mean_diff", number(m.mean_diff)},
                  {"ci95", interval(m.ci)},
                  {"excludes_zero", m.excludes_zero()},
                  {"a_wins", m.a_wins},
                  {"b_wins", m.b_wins},
                  {"ties", m.ties},
                  {"a_win_rate", number(m.n_pairs ? static_cast<double>(m.a_wins) / n : kNaN)}};
  }
  return {{"a", p.a}, {"b", p.b}, {"metrics", metrics}};
}

PairVerdict pair_from_json(const JsonField& j) {
  PairVerdict p;
  p.a = j.at("a").get<std::string>();
  p.b = j.at("b").get<std::string>();
  j.at("metrics").for_each_member([&p](const std::string& k, const JsonField& m) {
    stats::Paired v;
    v.n = m.at("n").get<std::size_t>();
    v.mean_diff = number(m.at("mean_diff"));
    v.ci = interval(m.at("ci95"));
    v.a_wins = m.at("a_wins").get<std::size_t>();
    v.b_wins = m.at("b_wins").get<std::size_t>();
    v.ties = m.at("ties").get<std::size_t>();
    // Reports before missing values were counted have neither: every pair was a defined one.
    v.n_pairs = m.get_or("n_pairs", v.n);
    v.decided_by_missing = m.get_or("decided_by_missing", std::size_t{0});
    // Each count bounded first, so that their sum cannot wrap.
    if (v.a_wins > v.n_pairs || v.b_wins > v.n_pairs || v.ties > v.n_pairs || v.n_pairs > kMaxSamplesPerRun ||
        v.a_wins + v.b_wins + v.ties != v.n_pairs) {
      m.fail("wins and ties do not add up to n_pairs");
    }
    if (v.decided_by_missing > v.n_pairs || v.n_pairs - v.decided_by_missing != v.n) {
      m.fail("n_pairs is not n plus decided_by_missing");
    }
    p.metrics[k] = v;
  });
  return p;
}

}  // namespace ctrlbench::report
