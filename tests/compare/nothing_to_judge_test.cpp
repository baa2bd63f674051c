// A gate that could not judge says so and fails: timing asked of reports without it, per-step
// times the new report lacks or that are all 0, Monte Carlo runs with no sample to judge, per-step
// times that are no measurement. Each would otherwise pass as "nothing regressed".
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/ok_run.hpp"
#include "../common/scratch_dir.hpp"
#include "compare/compare.hpp"
#include "print_verdicts.hpp"

namespace ctrlbench::report {
namespace {

using ::testing::AllOf;
using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

Run timed(std::vector<double> sketch, double step_ir = 0) {
  report::Run r = testing::ok_run("pid");
  r.metrics = {{"rmse_m", 1e-8}};
  r.timing = Timing{};
  r.timing->sketch_ns = std::move(sketch);
  r.timing->instructions_per_step = step_ir;
  return r;
}

Report report(Run run) {
  Report r;
  r.runs = {std::move(run)};
  return r;
}

Comparison judge(const Run& a, const Run& b, Scope scope) {
  return compare(report(a), report(b), Policy::builtin(), scope, false);
}

TEST(NothingToJudge, OnlyTimingOfReportsWithoutTimingFails) {
  report::Run plain = testing::ok_run("pid");
  plain.metrics = {{"rmse_m", 1e-8}};
  const Comparison c = judge(plain, plain, Scope::timing);
  EXPECT_TRUE(c.regressed());
  EXPECT_THAT(c.alarms(), ElementsAre("problems"));
  EXPECT_THAT(c.problems, ElementsAre(HasSubstr("pid/li2014/step_1um: no per-step times or instruction counts")));
  // An empty sketch is no timing either.
  EXPECT_TRUE(judge(timed({}), timed({}), Scope::timing).regressed());
  // Accuracy of the same reports is judged, and passes.
  EXPECT_FALSE(judge(plain, plain, Scope::all).regressed());
}

TEST(NothingToJudge, OnlyInstructionsWithoutCountsFails) {
  const Comparison c = judge(timed(std::vector<double>(200, 50.0)), timed(std::vector<double>(200, 50.0)),
                             Scope::instructions);
  EXPECT_THAT(c.problems, ElementsAre(HasSubstr("no instruction counts in the base")));
  EXPECT_TRUE(c.regressed());
  // Counts alone are something to judge under --only timing.
  EXPECT_FALSE(judge(timed({}, 300), timed({}, 300), Scope::timing).regressed());
}

TEST(NothingToJudge, PerStepTimesOfTheBaseMissingFromTheNewReportFail) {
  const report::Run base = timed(std::vector<double>(200, 50.0));
  report::Run untimed = base;
  untimed.timing.reset();
  for (const report::Run& next : {timed({}), untimed}) {
    for (const Scope scope : {Scope::all, Scope::timing}) {
      const Comparison c = judge(base, next, scope);
      EXPECT_THAT(c.problems, ElementsAre(HasSubstr("per-step times are in the base, not measured in the new")));
      EXPECT_TRUE(c.regressed());
    }
  }
  // The counts of a base whose new run has no timing at all cannot be judged either.
  report::Run counted = timed({}, 300);
  EXPECT_THAT(judge(counted, untimed, Scope::all).problems,
              Contains(HasSubstr("instructions per step (step) is in the base, not measured")));
}

TEST(NothingToJudge, ABaseOfZeroNanosecondsAStepFails) {
  const Comparison c = judge(timed(std::vector<double>(200, 0.0)), timed(std::vector<double>(200, 80.0)), Scope::timing);
  EXPECT_THAT(c.problems, ElementsAre(HasSubstr("per-step times are all 0 ns")));
}

Run monte_carlo(std::size_t samples, double value) {
  report::Run r = testing::ok_run("pid");
  SampleSet s;
  s.seed = 7;
  s.status.assign(samples, "ok");
  s.metrics["rmse_m"] = std::vector<double>(samples, value);
  r.samples = s;
  r.metrics = {{"rmse_m", 1e-8}, {"failure_rate", 0.0}};  // means the samples do not support
  return r;
}

TEST(NothingToJudge, AMonteCarloRunWithoutSamplesOrWithOnlyNullValuesFails) {
  constexpr double kNull = std::numeric_limits<double>::quiet_NaN();
  const report::Run good = monte_carlo(20, 1e-8);
  for (const report::Run& bad : {monte_carlo(0, 0), monte_carlo(20, kNull)}) {
    const Comparison both = judge(bad, bad, Scope::accuracy);
    EXPECT_TRUE(both.regressed());
    EXPECT_THAT(both.problems, Contains(HasSubstr("nothing to judge")));
    EXPECT_THAT(judge(good, bad, Scope::all).problems, ElementsAre(AllOf(HasSubstr("new report"), HasSubstr("nothing to judge"))));
  }
  EXPECT_FALSE(judge(good, good, Scope::accuracy).regressed());
  // Samples that all failed are judged, by the failure rate.
  report::Run failed = good;
  failed.samples->status.assign(20, "diverged");
  EXPECT_TRUE(judge(failed, failed, Scope::accuracy).problems.empty());
}

TEST(NothingToJudge, TheReaderRefusesANegativePerStepTime) {
  const ctrlbench::testing::ScratchDir dir("negative_step_time");
  Report r = report(timed({40.0, 50.0, 60.0}));
  r.context = nlohmann::json::object();
  r.suite = nlohmann::json::object();
  nlohmann::json j = to_json(r);
  j["runs"][0]["timing"]["sketch_ns"][1] = -50.0;
  const std::filesystem::path path = dir.path() / "report.json";
  std::ofstream(path) << j.dump();
  try {
    read_report(path);
    FAIL() << "a negative per-step time was read";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("runs[0].timing.sketch_ns[1]: -50.0"));
  }
}

}  // namespace
}  // namespace ctrlbench::report
