// Running suites: determinism across thread counts, failures as results.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>

#include "../common/scratch_dir.hpp"
#include "../common/test_controllers.hpp"
#include "bench/run_estimate.hpp"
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

TEST(Runner, ALimitCycleThatNeverDivergesIsAFailureAndCountsInTheFailureRate) {
  // The nanopositioner's integral-dominated PID with 50 times its integral gain: clipped at
  // the amplifier's limits the loop cycles between them and never leaves the finite range.
  const nlohmann::json pid = {{"kp", 0}, {"kd", 150.8}, {"derivative_filter_hz", 6499}};
  nlohmann::json hot = pid, cool = pid;
  hot["ki"] = 6.17e10;
  cool["ki"] = 1.23e9;
  const nlohmann::json step = {{"name", "step"},
                               {"label", "step_1um_at_50um"},
                               {"params", {{"amplitude_m", 1e-6}, {"offset_m", 5e-5}, {"start_s", 0.01},
                                           {"duration_s", 0.05}, {"approach_s", 0.1}, {"settle_s", 0.19}}}};
  nlohmann::json j = {{"name", "limit_cycle"},
                      {"controllers", {{{"name", "pid"}, {"label", "hot"}, {"params", hot}},
                                       {{"name", "pid"}, {"label", "cool"}, {"params", cool}}}},
                      {"plants", {"nanopositioner_100um"}},
                      {"references", {step}},
                      {"sim", {{"dt_s", 5e-5}}}};
  const report::Report r = run(j, 2);
  const auto& h = find(r, "hot/nanopositioner_100um/step_1um_at_50um");
  EXPECT_EQ(h.status, "saturated");
  EXPECT_GT(h.metrics.at("saturation_fraction"), 0.5);
  EXPECT_NE(h.cause.find("sat at a limit"), std::string::npos) << h.cause;
  EXPECT_EQ(find(r, "cool/nanopositioner_100um/step_1um_at_50um").status, "ok");
  j["uncertainty"] = {{"samples", 4}, {"seed", 3}, {"plant", {{"k", {{"uniform_rel", {0.95, 1.05}}}}}}};
  const report::Report mc = run(j, 2);
  const auto& hs = find(mc, "hot/nanopositioner_100um/step_1um_at_50um").samples;
  ASSERT_TRUE(hs);
  EXPECT_EQ(hs->status, std::vector<std::string>(4, "saturated"));
  EXPECT_EQ(hs->failure_rate, 1.0);
  EXPECT_EQ(find(mc, "cool/nanopositioner_100um/step_1um_at_50um").samples->failure_rate, 0.0);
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

// Keeps every trace it is handed, whole.
class KeepingSink final : public TraceSink {
 public:
  void take(const std::string& id, const Trace& trace) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_TRUE(traces.emplace(id, trace).second) << id << " handed over twice";
  }
  double kept_bytes(long long rows) const override { return 1e6 * static_cast<double>(rows); }
  std::map<std::string, Trace> traces;

 private:
  std::mutex mutex_;
};

std::string csv_of(const Trace& t) {
  std::ostringstream os;
  t.write_csv(os);
  return os.str();
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream is(p);
  return std::string(std::istreambuf_iterator<char>(is), {});
}

TEST(Runner, ATraceSinkIsHandedEachCasesTraceInProcessAndFromAnIsolatedChild) {
  static const Registries reg = testing::registries_with_test_controllers();
  const Suite s = parse_suite({{"name", "sink"},
                               {"controllers", {"tsm_smdo", "pid", "throwing_test"}},  // tsm_smdo has probes
                               {"plants", {"li2014"}},
                               {"references", {"step_1um", "sine_100hz"}},
                               {"sim", {{"dt_s", 1e-8}, {"duration_s", 2e-4}}}},
                              "test suite", reg);
  const ctrlbench::testing::ScratchDir scratch("sink");
  Progress quiet(null_stream(), false);
  KeepingSink in_process, isolated;
  RunOptions opt;
  opt.threads = 2;
  opt.timing = false;
  opt.traces_dir = scratch.path().string();
  opt.trace_sink = &in_process;
  const report::Report r = run_suite(s, reg, opt, quiet);
  opt.traces_dir.clear();
  opt.isolate = true;
  // One thread: a fork while the other thread copies a trace into the sink (allocating)
  // deadlocked the child under AddressSanitizer's allocator; this test is about the hand-over.
  opt.threads = 1;
  opt.trace_sink = &isolated;
  run_suite(s, reg, opt, quiet);
  ASSERT_EQ(in_process.traces.size(), 4u);  // not the throwing controller's two cases
  std::map<std::string, std::string> trace_file;  // id → the name --traces gives its CSV
  for (const Case& c : expand_cases(s, "")) trace_file[c.id] = c.trace_stem + ".csv";
  for (const report::Run& run : r.runs) {
    const auto it = in_process.traces.find(run.id);
    if (run.status == "error") {
      EXPECT_EQ(it, in_process.traces.end()) << run.id;
      EXPECT_EQ(isolated.traces.count(run.id), 0u) << run.id;
      continue;
    }
    ASSERT_NE(it, in_process.traces.end()) << run.id;
    const Trace& t = it->second;
    // The trace as --traces writes it, probes included, and the same from the child.
    EXPECT_EQ(csv_of(t), read_text(scratch.path() / trace_file.at(run.id))) << run.id;
    const Trace& from_child = isolated.traces.at(run.id);
    EXPECT_EQ(csv_of(from_child), csv_of(t)) << run.id;
    EXPECT_EQ(from_child.probe_names, t.probe_names) << run.id;
    EXPECT_EQ(std::tie(from_child.steps, from_child.decimation, from_child.diverged, from_child.diverged_at_s,
                       from_child.cause),
              std::tie(t.steps, t.decimation, t.diverged, t.diverged_at_s, t.cause))
        << run.id;
    EXPECT_TRUE(t.inputs.empty() && from_child.inputs.empty()) << "no timing, no recorded inputs";
  }
  EXPECT_FALSE(in_process.traces.at("tsm_smdo/li2014/step_1um").probe_names.empty());
}

TEST(Runner, AMonteCarloCasesTraceIsSampleZerosWhetherItRunsOneSampleOrAll) {
  static const Registries reg = testing::registries_with_test_controllers();
  const Suite s = parse_suite({{"name", "mc"},
                               {"controllers", {"pid"}},
                               {"plants", {"linear2"}},
                               {"references", {{{"name", "step"}, {"params", {{"amplitude_m", 1e-6}, {"duration_s", 2e-3}}}}}},
                               {"sim", {{"dt_s", 1e-5}}},
                               {"uncertainty", {{"samples", 5}, {"seed", 3}, {"plant", {{"a0", {{"uniform_rel", {0.8, 1.2}}}}}}}}},
                              "test suite", reg);
  Progress quiet(null_stream(), false);
  KeepingSink all, first;
  RunOptions opt;
  opt.timing = false;
  opt.trace_sink = &all;
  run_suite(s, reg, opt, quiet);
  std::vector<Case> cases = expand_cases(s, "");
  for (Case& c : cases) c.samples = {0};
  opt.trace_sink = &first;
  run_cases(s, cases, reg, opt, quiet);
  ASSERT_EQ(all.traces.size(), 1u);
  ASSERT_EQ(first.traces.size(), 1u);
  EXPECT_EQ(csv_of(first.traces.begin()->second), csv_of(all.traces.begin()->second));
}

TEST(Runner, TheEstimateCountsWhatTheTraceSinkKeeps) {
  static const Registries reg = testing::registries_with_test_controllers();
  const Suite s = parse_suite({{"name", "estimate"},
                               {"controllers", {"pid", "bl_smc"}},
                               {"plants", {"li2014"}},
                               {"references", {"step_1um"}},
                               {"sim", {{"dt_s", 1e-8}, {"duration_s", 1e-4}}}},
                              "test suite", reg);
  const std::vector<Case> cases = expand_cases(s, "");
  RunOptions opt;
  opt.timing = false;
  const RunEstimate without = estimate_run(s, cases, reg, opt);
  KeepingSink sink;
  opt.trace_sink = &sink;
  const RunEstimate with = estimate_run(s, cases, reg, opt);
  // 1e4 steps a case, one row every period (fewer than 20 000): 1e6 bytes a row, two cases.
  EXPECT_DOUBLE_EQ(with.memory_bytes - without.memory_bytes, 2 * 1e4 * 1e6);
  EXPECT_EQ(with.trace_bytes, 0.0);  // nothing on disk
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
  const std::vector<double> u = u_column(dir / "alternating_test__linear2__step_1um__0.csv");
  ASSERT_GT(u.size(), 10000u);
  ASSERT_LT(u.size(), 20000u);  // decimated
  for (std::size_t i = 1; i < u.size(); ++i) ASSERT_LT(u[i] * u[i - 1], 0.0) << "row " << i;
}

}  // namespace
}  // namespace ctrlbench
