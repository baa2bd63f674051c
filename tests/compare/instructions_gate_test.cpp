// The instruction-count gate beside the wall-time test: a tight relative tolerance (+2 %),
// judged in every scope but accuracy, and an alarm that says which test fired.
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/ok_run.hpp"
#include "compare/compare.hpp"
#include "print_verdicts.hpp"

namespace ctrlbench::report {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

Run costed(double step_ir, double loop_ir, std::vector<double> sketch = {}) {
  Run r = testing::ok_run("tsm_smdo");
  r.timing = Timing{};
  r.timing->instructions_per_step = step_ir;
  r.timing->loop_instructions_per_step = loop_ir;
  r.timing->sketch_ns = std::move(sketch);
  return r;
}

Report report(Run run) {
  Report r;
  r.runs = {std::move(run)};
  return r;
}

Comparison judge(const Run& a, const Run& b, Scope scope = Scope::all) {
  return compare(report(a), report(b), Policy::builtin(), scope, false);
}

TEST(InstructionsGate, WithinTwoPercentPassesBeyondItRegresses) {
  EXPECT_FALSE(judge(costed(300, 700), costed(300 * 1.019, 700 * 1.019)).regressed());
  const Comparison c = judge(costed(300, 700), costed(300, 700 * 1.021));
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].metric, "instructions per step (closed loop)");
  EXPECT_EQ(c.changes[0].kind, Kind::instructions);
  EXPECT_NEAR(c.changes[0].ratio, 1.021, 1e-12);
  EXPECT_TRUE(c.regressed());
  EXPECT_THAT(c.alarms(), ElementsAre("instructions"));
  std::ostringstream text;
  write_text(text, c, false);
  EXPECT_THAT(text.str(), HasSubstr("REGRESSED: instruction count (exact)"));
}

TEST(InstructionsGate, FewerInstructionsAreAnImprovement) {
  const Comparison c = judge(costed(300, 700), costed(200, 700));
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].verdict, Verdict::improved);
  EXPECT_FALSE(c.regressed());
}

TEST(InstructionsGate, WallTimeAlarmIsNamedApart) {
  // Per-step means 50 ns against 100 ns, 200 blocks each: the Mann-Whitney test fires, the
  // counts are the same.
  const Comparison c = judge(costed(300, 700, std::vector<double>(200, 50.0)),
                             costed(300, 700, [] {
                               std::vector<double> v;
                               for (int i = 0; i < 200; ++i) v.push_back(100.0 + i % 7);
                               return v;
                             }()));
  ASSERT_EQ(c.changes.size(), 1u);
  EXPECT_EQ(c.changes[0].kind, Kind::wall_time);
  EXPECT_THAT(c.alarms(), ElementsAre("wall_time"));
}

TEST(InstructionsGate, ScopesSelectWhatIsJudged) {
  const report::Run base = costed(300, 700, std::vector<double>(200, 50.0));
  const report::Run slower = costed(400, 700, std::vector<double>(200, 100.0));
  EXPECT_FALSE(judge(base, slower, Scope::accuracy).regressed());
  const Comparison only = judge(base, slower, Scope::instructions);
  ASSERT_EQ(only.changes.size(), 1u);
  EXPECT_EQ(only.changes[0].kind, Kind::instructions);
  EXPECT_THAT(judge(base, slower, Scope::timing).alarms(), ElementsAre("wall_time", "instructions"));
}

TEST(InstructionsGate, CountInTheBaseMissingFromTheNewReportCannotBeJudged) {
  const Comparison c = judge(costed(300, 700), costed(0, 700));
  ASSERT_EQ(c.problems.size(), 1u);
  EXPECT_THAT(c.problems[0], HasSubstr("instructions per step (step) is in the base, not measured"));
  EXPECT_THAT(c.alarms(), ElementsAre("problems"));
  // A base without counts (a report that predates them) gates nothing on them.
  EXPECT_FALSE(judge(costed(0, 0), costed(300, 700)).regressed());
}

TEST(InstructionsGate, CountsSurviveTheJsonRoundTrip) {
  const Timing t = timing_from_json(to_json(*costed(312.25, 741.5).timing));
  EXPECT_EQ(t.instructions_per_step, 312.25);
  EXPECT_EQ(t.loop_instructions_per_step, 741.5);
  nlohmann::json old = to_json(Timing{});
  old.erase("instructions_per_step");
  old.erase("loop_instructions_per_step");
  EXPECT_EQ(timing_from_json(old).instructions_per_step, 0.0);
}

}  // namespace
}  // namespace ctrlbench::report
