// Running suites: determinism across thread counts, failures as results.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "../common/scratch_dir.hpp"
#include "../common/test_controllers.hpp"
#include "bench/runner.hpp"

namespace ctrlbench {
namespace {

report::Report run(const nlohmann::json& j, unsigned threads, bool timing = false, const std::string& traces = "") {
  static const Registries reg = testing::registries_with_test_controllers();
  const Suite s = parse_suite(j, "test suite", reg);
  RunOptions opt;
  opt.threads = threads;
  opt.timing = timing;
  opt.traces_dir = traces;
  Progress quiet(null_stream(), false);
  return run_suite(s, reg, opt, quiet);
}

const report::Run& find(const report::Report& r, const std::string& id) {
  for (const auto& run : r.runs) {
    if (run.id == id) return run;
  }
  throw std::runtime_error("no run " + id);
}

TEST(Runner, OneAndTwoThreadsGiveIdenticalMetrics) {
  const nlohmann::json j = {
      {"name", "determinism"},
      {"controllers", {"tsm_smdo", "pid", "bl_smc"}},
      {"plants", {"li2014", {{"name", "li2014"}, {"label", "noisy"}, {"params", {{"noise_std_m", 1e-10}}}}}},
      {"references", {"step_1um", "sine_100hz"}},
      {"sim", {{"dt_s", 1e-8}, {"duration_s", 2e-4}, {"seeds", {1, 2}}}}};
  const report::Report a = run(j, 1);
  const report::Report b = run(j, 2);
  ASSERT_EQ(a.runs.size(), 24u);
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].id, b.runs[i].id);
    EXPECT_EQ(a.runs[i].status, "ok");
    EXPECT_EQ(a.runs[i].metrics, b.runs[i].metrics) << a.runs[i].id;  // bit for bit
  }
  // Seeds matter where there is noise, and only there.
  EXPECT_NE(find(a, "pid/noisy/step_1um/1").metrics.at("rmse_m"), find(a, "pid/noisy/step_1um/2").metrics.at("rmse_m"));
  EXPECT_EQ(find(a, "pid/li2014/step_1um/1").metrics.at("rmse_m"), find(a, "pid/li2014/step_1um/2").metrics.at("rmse_m"));
}

TEST(Runner, DivergedAndFailedCasesAreResultsAndTheSuiteGoesOn) {
  // At 2e-7 s Table 2's gains break the TSM loop down (design.md §5); the PID survives.
  const nlohmann::json j = {{"name", "failures"},
                            {"controllers", {"tsm_smdo", "pid", "throwing_test"}},
                            {"plants", {"li2014"}},
                            {"references", {"step_1um"}},
                            {"sim", {{"dt_s", 2e-7}, {"duration_s", 2e-3}}}};
  const report::Report r = run(j, 2);
  const auto& tsm = find(r, "tsm_smdo/li2014/step_1um");
  EXPECT_EQ(tsm.status, "diverged");
  EXPECT_GT(tsm.diverged_at_s, 0.0);
  EXPECT_LT(tsm.steps, 10000);
  EXPECT_EQ(find(r, "pid/li2014/step_1um").status, "ok");
  const auto& thrown = find(r, "throwing_test/li2014/step_1um");
  EXPECT_EQ(thrown.status, "error");
  EXPECT_EQ(thrown.error, "reset failed on purpose");
}

TEST(Runner, TimingOrdersItsQuantilesAndJudgesTheBudget) {
  const nlohmann::json j = {{"name", "timing"},
                            {"controllers", {"pid", "slow_test"}},
                            {"plants", {"li2014"}},
                            {"references", {"step_1um"}},
                            {"sim", {{"dt_s", 1e-8}, {"duration_s", 1e-4}}},
                            {"timing", {{"samples", 2000}, {"warmup", 200}}},
                            {"budget", {{"rate_hz", 1e6}, {"fraction", 0.5}}}};  // 500 ns
  const report::Report r = run(j, 1, true);
  const auto& pid = find(r, "pid/li2014/step_1um");
  const auto& slow = find(r, "slow_test/li2014/step_1um");
  ASSERT_TRUE(pid.timing && slow.timing);
  for (const auto* t : {&*pid.timing, &*slow.timing}) {
    EXPECT_EQ(t->samples, 2000u);
    EXPECT_LE(t->min_ns, t->p50_ns);
    EXPECT_LE(t->p50_ns, t->p90_ns);
    EXPECT_LE(t->p90_ns, t->p99_ns);
    EXPECT_LE(t->p99_ns, t->p999_ns);
    EXPECT_LE(t->p999_ns, t->max_ns);
    EXPECT_DOUBLE_EQ(t->budget_ns, 500.0);
  }
  EXPECT_GT(slow.timing->p50_ns, 10 * pid.timing->p50_ns + 100);
  EXPECT_TRUE(pid.timing->meets_budget);
  EXPECT_FALSE(slow.timing->meets_budget);
  EXPECT_GT(pid.timing->max_rate_hz, slow.timing->max_rate_hz);
}

// The u column (5th) of a trace CSV.
std::vector<double> u_column(const std::filesystem::path& csv) {
  std::ifstream is(csv);
  std::string line;
  std::getline(is, line);  // header
  std::vector<double> u;
  while (std::getline(is, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int i = 0; i < 5; ++i) std::getline(row, cell, ',');
    u.push_back(std::stod(cell));
  }
  return u;
}

TEST(Runner, AutoDecimationKeepsASignalThatAlternatesEveryPeriodAlternating) {
  // 44 000 steps for 20 000 rows: every 2nd row would show one sign only (aliasing the
  // chattering to a constant); an odd decimation keeps the alternation.
  const ctrlbench::testing::ScratchDir scratch("decimation");
  const auto& dir = scratch.path();
  const nlohmann::json j = {{"name", "decimation"},
                            {"controllers", {"alternating_test"}},
                            {"plants", {"linear2"}},
                            {"references", {"step_1um"}},
                            {"sim", {{"dt_s", 1e-8}, {"duration_s", 4.4e-4}}}};
  const report::Report r = run(j, 1, false, dir.string());
  ASSERT_EQ(r.runs.at(0).status, "ok");
  const std::vector<double> u = u_column(dir / (report::file_stem(r.runs[0].id) + ".csv"));
  ASSERT_GT(u.size(), 10000u);
  ASSERT_LT(u.size(), 20000u);  // decimated
  for (std::size_t i = 1; i < u.size(); ++i) ASSERT_LT(u[i] * u[i - 1], 0.0) << "row " << i;
}

}  // namespace
}  // namespace ctrlbench
