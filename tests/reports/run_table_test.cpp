// What a table of runs shows: the columns a reference's runs carry, in a fixed order; no
// budget verdict for a run that failed; the gains behind a row.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "reports/run_table.hpp"
#include "reports/summary.hpp"

namespace ctrlbench::report {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

Run run(const std::string& id, std::map<std::string, double> metrics, std::string status = "ok") {
  Run r;
  r.id = id;
  r.status = std::move(status);
  r.metrics = std::move(metrics);
  r.params = {{"controller", {{"kp", 3.5377e9}, {"feedforward", false}, {"variant", "consistent"}}}};
  r.timing = Timing{};
  r.timing->meets_budget = true;
  return r;
}

TEST(RunTable, EachControllerIsShownByItsFirstRunThatQualifies) {
  std::vector<report::Run> runs = {run("b/p/step", {}), run("a/p/step", {}), run("b/p/sine", {}),
                                   run("a/p/sine", {}), run("c/p/sine", {})};
  runs[1].timing.reset();
  const RunPerController all = first_run_per_controller(runs);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].first, "b");
  EXPECT_EQ(all[0].second, &runs[0]);
  EXPECT_EQ(all[1].first, "a");
  EXPECT_EQ(all[1].second, &runs[1]);
  EXPECT_EQ(all[2].second, &runs[4]);
  const RunPerController timed = first_run_per_controller(runs, [](const report::Run& r) { return r.timing.has_value(); });
  ASSERT_EQ(timed.size(), 3u);
  EXPECT_EQ(timed[1].first, "a");
  EXPECT_EQ(timed[1].second, &runs[3]);  // a's first run was not timed
}

TEST(RunTable, ColumnsAreThoseTheRunsCarryInTheTableOrder) {
  const report::Run step = run("a/p/step", {{"rmse_m", 1e-9}, {"settling_time_s", 1e-4}, {"u_rms_v", 2.0}, {"iae", 1.0}});
  const report::Run other = run("b/p/step", {{"overshoot_pct", 3.0}, {"rmse_m", 2e-9}});
  EXPECT_THAT(metric_columns({&step, &other}),
              ElementsAre("settling_time_s", "overshoot_pct", "rmse_m", "u_rms_v"));  // iae: JSON only
  const report::Run step_from_rest = run("a/p/step", {{"max_abs_error_m", 1e-6}, {"post_rise_max_abs_error_m", 2e-8},
                                                     {"scan_rmse_m", 1e-8}, {"hold_noise_rms_m", 1e-9}});
  EXPECT_THAT(metric_columns({&step_from_rest}),
              ElementsAre("post_rise_max_abs_error_m", "scan_rmse_m", "hold_noise_rms_m"));
  const report::Run sine = run("a/p/sine", {{"rmse_m", 1e-9}, {"u_max_abs_v", 4.0}});
  EXPECT_THAT(metric_columns({&sine}), ElementsAre("rmse_m", "u_max_abs_v"));
}

TEST(RunTable, OnlyARunThatEndedOkHasABudgetVerdict) {
  report::Run ok = run("a/p/r", {});
  EXPECT_EQ(budget_verdict(ok), "meets");
  ok.timing->meets_budget = false;
  EXPECT_EQ(budget_verdict(ok), "misses");
  for (const char* status : {"diverged", "error", "crashed", "timeout"}) {
    EXPECT_EQ(budget_verdict(run("a/p/r", {}, status)), "-") << status;
  }
  report::Run untimed = run("a/p/r", {});
  untimed.timing.reset();
  EXPECT_EQ(budget_verdict(untimed, "–"), "–");
}

TEST(RunTable, ParametersReadAsTheSuiteWouldWriteThem) {
  EXPECT_EQ(controller_params_text(run("a/p/r", {})), "feedforward=false, kp=3.5377e+09, variant=consistent");
  report::Run none = run("a/p/r", {});
  none.params = nullptr;
  EXPECT_EQ(controller_params_text(none), "");
}

TEST(Summary, ShowsEachReferencesColumnsTheVerdictOfOkRunsAndEveryControllersGains) {
  Report r;
  r.runs = {run("pid/p/step", {{"settling_time_s", 1e-4}, {"rmse_m", 1e-9}}),
            run("tsm/p/step", {{"settling_time_s", 2e-4}, {"rmse_m", 3e-9}}, "diverged"),
            run("pid/p/sine", {{"rmse_m", 5e-9}})};
  std::ostringstream os;
  write_summary(os, r);
  const std::string text = os.str();
  const std::string step = text.substr(text.find("step\n"), text.find("sine\n") - text.find("step\n"));
  EXPECT_THAT(step, HasSubstr("settle ms"));
  EXPECT_THAT(step, HasSubstr("0.1"));  // 1e-4 s in ms
  const std::string diverged_row = step.substr(step.find("tsm/p"), step.find('\n', step.find("tsm/p")) - step.find("tsm/p"));
  EXPECT_THAT(diverged_row, AllOf(HasSubstr("diverged"), Not(HasSubstr("meets"))));
  const std::string sine = text.substr(text.find("sine\n"), text.find("parameters") - text.find("sine\n"));
  EXPECT_THAT(sine, AllOf(HasSubstr("RMSE nm"), Not(HasSubstr("settle ms")), HasSubstr("meets")));
  EXPECT_THAT(text, HasSubstr("  pid: feedforward=false, kp=3.5377e+09"));
  EXPECT_THAT(text, HasSubstr("  tsm: "));
}

}  // namespace
}  // namespace ctrlbench::report
