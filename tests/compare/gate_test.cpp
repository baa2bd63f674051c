// The gate must not pass what it cannot see: every metric of a real report, changed 1.5x the
// bad way, is flagged; a run or a metric that vanishes, an empty or malformed report fails.
#include <cmath>
#include <functional>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "compare/compare.hpp"
#include "metrics/metric_table.hpp"
#include "print_verdicts.hpp"

namespace ctrlbench::report {
namespace {

using ::testing::HasSubstr;

const Report& real_report() {  // the committed CI baseline: every built-in controller on step, sine, staircase
  static const Report r = read_report(CTRLBENCH_SOURCE_DIR "/reports/baselines/ci_quick.json");
  return r;
}

Comparison judge(const Report& a, const Report& b) { return compare(a, b, Policy::builtin(), Scope::all, false); }

// 1.5x in the bad direction. A value within the absolute floor is zero to rounding (a
// steady-state error of 1e-19 m): 1.5x of it is no change by design, so it moves three floors
// the bad way instead; from zero, one unit the bad way.
double worse(double x, const MetricInfo& m) {
  const double floor = 3 * m.abs_tol;
  if (x != 0 && std::abs(x) * 0.5 <= m.abs_tol) {
    return m.direction == Direction::higher ? x - floor : m.direction == Direction::lower ? x + floor
                                                                                          : x + std::copysign(floor, x);
  }
  switch (m.direction) {
    case Direction::higher: return x > 0 ? x / 1.5 : x != 0 ? 1.5 * x : -1.0;
    case Direction::lower: return x > 0 ? 1.5 * x : x != 0 ? x / 1.5 : 1.0;
    default: return x != 0 ? 1.5 * x : 1.0;  // abs_lower, two_sided, informational: further from zero
  }
}

bool flagged(const Comparison& c, const std::string& id, const std::string& metric, Verdict verdict) {
  for (const Change& ch : c.changes) {
    if (ch.id == id && ch.metric == metric && ch.verdict == verdict) return true;
  }
  return false;
}

TEST(Gate, EveryMetricOfARealReportIsInTheTable) {
  for (const report::Run& run : real_report().runs) {
    for (const auto& [name, value] : run.metrics) EXPECT_NE(find_metric(name), nullptr) << run.id << ": " << name;
  }
}

TEST(Gate, EveryMetricOfARealReportChangedOneAndAHalfTimesTheBadWayIsFlagged) {
  int walked = 0;
  for (std::size_t i = 0; i < real_report().runs.size(); ++i) {
    const report::Run& run = real_report().runs[i];
    for (const auto& [name, value] : run.metrics) {
      if (std::isnan(value)) continue;  // no value (judged by the NaN rule, below)
      const MetricInfo& info = metric(name);
      Report next = real_report();
      next.runs[i].metrics[name] = worse(value, info);
      const Comparison c = judge(real_report(), next);
      if (info.direction == Direction::informational) {
        EXPECT_TRUE(flagged(c, run.id, name, Verdict::changed)) << run.id << ": " << name;
        EXPECT_FALSE(c.regressed()) << run.id << ": " << name;
      } else {
        EXPECT_TRUE(flagged(c, run.id, name, Verdict::regressed)) << run.id << ": " << name << " " << value;
        EXPECT_TRUE(c.regressed());
        EXPECT_EQ(c.changes.size(), 1u) << run.id << ": " << name;
      }
      ++walked;
    }
  }
  EXPECT_GE(walked, 150);  // 12 runs x 13..17 metrics with a value
}

TEST(Gate, EveryMetricOfTheTableIsJudgedWhenItChanges) {
  // A metric added to the table but absent from the committed baseline is walked too.
  for (const MetricInfo& info : metric_table()) {
    if (info.direction == Direction::ignore) continue;
    Report base = real_report(), next = real_report();
    base.runs.resize(1);
    base.runs[0].metrics = {{std::string(info.name), 2e-3}};
    next.runs.resize(1);
    next.runs[0].metrics = {{std::string(info.name), worse(2e-3, info)}};
    const Comparison c = judge(base, next);
    EXPECT_EQ(c.regressed(), info.direction != Direction::informational) << info.name;
    EXPECT_EQ(c.changes.size(), 1u) << info.name;
  }
}

TEST(Gate, TheBuiltInPolicyIsTheTable) {
  const Policy p = Policy::builtin();
  for (const MetricInfo& info : metric_table()) {
    const Rule* r = p.rule_for(std::string(info.name));
    ASSERT_NE(r, nullptr) << info.name;
    EXPECT_EQ(r->direction, info.direction) << info.name;
    EXPECT_EQ(r->rel_tol, info.rel_tol) << info.name;
    EXPECT_EQ(r->abs_tol, info.abs_tol) << info.name;
  }
}

TEST(Gate, TheTableIsWellFormed) {
  std::set<std::string> names;
  for (const MetricInfo& info : metric_table()) {
    EXPECT_TRUE(names.insert(std::string(info.name)).second) << "twice: " << info.name;
    EXPECT_FALSE(info.unit.empty()) << info.name;
    EXPECT_GT(info.scale, 0) << info.name;
    EXPECT_GE(info.rel_tol, 0) << info.name;
    EXPECT_GE(info.abs_tol, 0) << info.name;
    EXPECT_FALSE(info.description.empty()) << info.name;
    Direction back;
    EXPECT_TRUE(parse_direction(to_string(info.direction), back) && back == info.direction) << info.name;
  }
}

TEST(Gate, AMissingRunFailsAndIsNamed) {
  Report next = real_report();
  const std::string gone = next.runs[3].id;
  next.runs.erase(next.runs.begin() + 3);
  const Comparison c = judge(real_report(), next);
  EXPECT_EQ(c.missing, std::vector<std::string>{gone});
  EXPECT_TRUE(c.regressed());
}

TEST(Gate, AMetricOfTheBaseMissingFromTheNewReportFailsAndIsNamed) {
  for (const char* name : {"overshoot_pct", "max_abs_error_m", "rmse_m"}) {
    Report next = real_report();
    ASSERT_EQ(next.runs[0].metrics.erase(name), 1u);
    const Comparison c = judge(real_report(), next);
    EXPECT_TRUE(c.regressed()) << name;
    ASSERT_EQ(c.problems.size(), 1u) << name;
    EXPECT_THAT(c.problems[0], HasSubstr(next.runs[0].id + ": metric " + name + " is in the base"));
  }
}

TEST(Gate, AMetricNoRuleCoversFails) {
  Report base = real_report(), next = real_report();
  base.runs[0].metrics["jerk_m_per_s3"] = 1.0;
  next.runs[0].metrics["jerk_m_per_s3"] = 1.0;
  const Comparison c = judge(base, next);
  EXPECT_TRUE(c.regressed());
  ASSERT_EQ(c.problems.size(), 1u);
  EXPECT_THAT(c.problems[0], HasSubstr("jerk_m_per_s3 has no rule"));
}

TEST(Gate, AnEmptyBaseFails) {
  Report empty = real_report();
  empty.runs.clear();
  EXPECT_TRUE(judge(empty, real_report()).regressed());
  EXPECT_TRUE(judge(empty, empty).regressed());
  EXPECT_TRUE(judge(real_report(), empty).regressed());
}

// Runs are matched by id: the same case under a second label is another run, new on one side
// and missing (a failure) on the other; two runs of one id are a problem in either report.
TEST(Gate, RunsAreMatchedByIdNotByWhatTheyRun) {
  Report twice = real_report();
  twice.runs.push_back(twice.runs[0]);
  twice.runs.back().id += "_again";  // another id, the same controller, plant, reference, params, seed
  EXPECT_TRUE(judge(twice, real_report()).regressed());
  const Comparison more = judge(real_report(), twice);
  EXPECT_EQ(more.added, std::vector<std::string>{twice.runs.back().id});
  EXPECT_FALSE(more.regressed());
  Report same_id = real_report();
  same_id.runs.push_back(same_id.runs[0]);
  EXPECT_TRUE(judge(same_id, real_report()).regressed());
  EXPECT_TRUE(judge(real_report(), same_id).regressed());
}

TEST(Gate, ReportsTheReaderRefuses) {
  const nlohmann::json good = to_json(real_report());
  auto refused = [&](const std::function<void(nlohmann::json&)>& edit, const std::string& says) {
    nlohmann::json j = good;
    edit(j);
    try {
      from_json(j, "r.json");
      ADD_FAILURE() << "accepted: " << says;
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), HasSubstr(says));
    }
  };
  refused([](nlohmann::json& j) { j["runs"] = j["runs"][0]; }, "r.json: runs: expected a list");
  refused([](nlohmann::json& j) { j["runs"] = "none"; }, "r.json: runs: expected a list");
  refused([](nlohmann::json& j) { j.erase("runs"); }, "r.json: runs: expected a list");
  refused([](nlohmann::json& j) { j["runs"].push_back(j["runs"][0]); }, "two runs have the id tsm_smdo/li2014/step_1um");
  refused([](nlohmann::json& j) { j["schema_version"] = "1"; }, "schema_version \"1\"");
  refused([](nlohmann::json& j) { j["schema_version"] = 1.5; }, "schema_version 1.5");
  refused([](nlohmann::json& j) { j["schema_version"] = 99; }, "schema_version 99");
  refused([](nlohmann::json& j) { j.erase("schema_version"); }, "schema_version missing");
  for (int v : kKnownSchemaVersions) {
    nlohmann::json j = good;
    j["schema_version"] = v;
    EXPECT_NO_THROW(from_json(j, "r.json")) << v;
  }
}

}  // namespace
}  // namespace ctrlbench::report
