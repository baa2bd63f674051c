// The ctrlbench command as a user runs it: exit codes, messages, no half reports.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/ctrlbench_command.hpp"
#include "../common/scratch_dir.hpp"
#include "results/report.hpp"

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

using Result = ctrlbench::testing::CommandResult;

using ctrlbench::testing::run_ctrlbench;

class Cli : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) const { return scratch_.write(name, text); }
  std::string report() const { return scratch_.file("report.json"); }
  ctrlbench::testing::ScratchDir scratch_{"cli"};
};

TEST_F(Cli, VersionAndHelp) {
  EXPECT_EQ(run_ctrlbench("--version").code, 0);
  const Result help = run_ctrlbench("run --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_THAT(help.output, AllOf(HasSubstr("--threads"), HasSubstr("--filter"), HasSubstr("--full"), HasSubstr("li2014")));
}

TEST_F(Cli, BadSuitesExitWith2AndWriteNoReport) {
  const std::string cases[][2] = {
      {"{\"name\": \"x\", \"controllers\": [\"pid\",]}", "line 1"},
      {"{\"name\": \"x\", \"controllers\": [\"pid\"], \"plants\": [\"li2014\"], \"references\": [\"step_1um\"], \"speed\": 1}",
       "speed: unknown key"},
      {"{\"name\": \"x\", \"controllers\": [\"pdi\"], \"plants\": [\"li2014\"], \"references\": [\"step_1um\"]}",
       "unknown controller 'pdi'; known: tsm_smdo, tsm, bl_smc, pid"},
      {"{\"name\": \"x\", \"controllers\": [\"pid\"], \"plants\": [\"li2014\"], \"references\": [], \"sim\": {}}",
       "references: empty list"},
      {"{\"name\": \"x\", \"controllers\": [\"pid\"], \"plants\": [\"li2014\"], \"references\": [\"step_1um\"], "
       "\"sim\": {\"dt_s\": \"fast\"}}",
       "sim.dt_s: expected a number in s"},
  };
  int i = 0;
  for (const auto& [text, message] : cases) {
    const std::string suite = write("bad" + std::to_string(i++) + ".json", text);
    const Result r = run_ctrlbench("run " + suite + " -o " + report());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_THAT(r.output, AllOf(HasSubstr(suite), HasSubstr(message)));
    EXPECT_FALSE(fs::exists(report()));
  }
  const Result missing = run_ctrlbench("run no_such_suite -o " + report());
  EXPECT_EQ(missing.code, 2);
  EXPECT_THAT(missing.output, HasSubstr("built-in: "));
  const Result filter = run_ctrlbench("run --filter nothing_matches -o " + report());
  EXPECT_EQ(filter.code, 2);
  EXPECT_THAT(filter.output, HasSubstr("no case to run"));
  EXPECT_FALSE(fs::exists(report()));
}

TEST_F(Cli, RunsASuiteWritesTheReportAndTraces) {
  const std::string suite = write("ok.json", R"({"name": "ok", "controllers": ["pid", "bl_smc"], "plants": ["li2014"],
      "references": ["step_1um"], "sim": {"dt_s": 1e-8, "duration_s": 2e-4}, "timing": {"samples": 500, "warmup": 50}})");
  const Result r = run_ctrlbench("run " + suite + " --threads 2 -o " + report() + " --traces " + scratch_.file("traces"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("step_1um"), HasSubstr("pid/li2014"), HasSubstr("[2/2]")));
  const auto rep = ctrlbench::report::read_report(report());
  ASSERT_EQ(rep.runs.size(), 2u);
  EXPECT_EQ(rep.runs[0].status, "ok");
  EXPECT_TRUE(fs::exists(scratch_.path() / "traces" / "pid__li2014__step_1um.csv"));
}

TEST_F(Cli, ListsSuitesAndParameters) {
  const Result suites = run_ctrlbench("list suites");
  EXPECT_EQ(suites.code, 0);
  EXPECT_THAT(suites.output, AllOf(HasSubstr("li2014"), HasSubstr("reproduction")));
  const Result params = run_ctrlbench("list --params bl_smc");
  EXPECT_THAT(params.output, AllOf(HasSubstr("phi"), HasSubstr("m/s"), HasSubstr("range (0, inf)")));
}

TEST_F(Cli, TheShippedSuiteFileParses) {
  const Result r = run_ctrlbench("run " + std::string(CTRLBENCH_SOURCE_DIR) + "/suites/li2014.json --filter nothing -o " + report());
  EXPECT_THAT(r.output, HasSubstr("suites/li2014.json: no case to run"));  // parsed, valid, filtered to nothing
}

// Each exit code of `compare` for its cause (README, Comparing reports): 0 nothing regressed,
// 1 a regression or what the gate cannot see (a run or a metric gone), 2 bad input.
TEST_F(Cli, CompareExitCodes) {
  const std::string suite = write("q.json", R"({"name": "q", "controllers": ["pid"], "plants": ["li2014"],
      "references": ["step_1um"], "sim": {"dt_s": 1e-8, "duration_s": 1e-4}, "timing": {"samples": 300, "warmup": 30}})");
  ASSERT_EQ(run_ctrlbench("run " + suite + " -o " + report()).code, 0);
  const std::string base = report();
  const nlohmann::json good = ctrlbench::report::to_json(ctrlbench::report::read_report(base));
  const double rmse = good["runs"][0]["metrics"]["rmse_m"].get<double>();
  auto edited = [&](const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return write(name, j.dump());
  };

  // 0: nothing regressed, the same report or a better one.
  const Result same = run_ctrlbench("compare " + base + " " + base);
  EXPECT_EQ(same.code, 0) << same.output;
  EXPECT_THAT(same.output, AllOf(HasSubstr("no metric changed beyond the policy's tolerances"),
                                 HasSubstr("ok: nothing regressed")));
  const Result better = run_ctrlbench(
      "compare " + base + " " + edited("better.json", [&](auto& j) { j["runs"][0]["metrics"]["rmse_m"] = rmse / 2; }) +
      " --format md");
  EXPECT_EQ(better.code, 0) << better.output;
  EXPECT_THAT(better.output, AllOf(HasSubstr("| pid/li2014/step_1um | rmse_m |"), HasSubstr("| 0.5 | - | improved |\n"),
                                   HasSubstr("ok: nothing regressed")));

  // 1: a regression, named with its verdict, and nothing else amiss.
  const Result worse = run_ctrlbench(
      "compare " + base + " " + edited("worse.json", [&](auto& j) { j["runs"][0]["metrics"]["rmse_m"] = rmse * 1.5; }) +
      " --format md");
  EXPECT_EQ(worse.code, 1) << worse.output;
  EXPECT_THAT(worse.output, AllOf(HasSubstr("| pid/li2014/step_1um | rmse_m |"), HasSubstr("| 1.5 | - | regressed |\n"),
                                  HasSubstr("REGRESSED: accuracy\n"), Not(HasSubstr("cannot judge"))));

  // 1: what the gate cannot see fails it, by name: a metric gone, a run gone.
  const Result gone = run_ctrlbench(
      "compare " + base + " " + edited("fewer.json", [](auto& j) { j["runs"][0]["metrics"].erase("overshoot_pct"); }));
  EXPECT_EQ(gone.code, 1) << gone.output;
  EXPECT_THAT(gone.output, AllOf(HasSubstr("cannot judge: pid/li2014/step_1um: metric overshoot_pct is in the base, missing"),
                                 HasSubstr("REGRESSED: problems\n")));
  const std::string two_runs = edited("two_runs.json", [](auto& j) {
    j["runs"].push_back(j["runs"][0]);
    j["runs"][1]["id"] = "pid_b/li2014/step_1um";
  });
  const Result run_gone = run_ctrlbench("compare " + two_runs + " " + base);
  EXPECT_EQ(run_gone.code, 1) << run_gone.output;
  EXPECT_THAT(run_gone.output, AllOf(HasSubstr("missing in the new report: pid_b/li2014/step_1um"),
                                     HasSubstr("REGRESSED: problems\n")));

  // A retuned controller keeps its id: its parameter change is shown beside the metric change.
  const Result tuned = run_ctrlbench("compare " + base + " " + edited("retuned.json", [&](auto& j) {
                                       j["runs"][0]["params"]["controller"]["kp"] = 12345.0;
                                       j["runs"][0]["metrics"]["rmse_m"] = rmse * 2;
                                     }));
  EXPECT_EQ(tuned.code, 1) << tuned.output;
  EXPECT_THAT(tuned.output, AllOf(HasSubstr("parameters changed"), HasSubstr("controller.kp"), HasSubstr("-> 12345"),
                                  HasSubstr("rmse_m"), Not(HasSubstr("missing in the new report"))));

  // 2: bad input, naming the file and why. No run matched is bad input too: nothing was
  // compared, which is not a verdict.
  const auto bad_input = [&](const std::string& args, const ::testing::Matcher<const std::string&>& says) {
    const Result r = run_ctrlbench("compare " + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_THAT(r.output, says) << args;
  };
  bad_input(base + " /no/such/report.json", HasSubstr("/no/such/report.json: cannot open"));
  bad_input(base + " " + write("broken.json", R"({"schema_version": 1, "runs": [)"),
            AllOf(HasSubstr("broken.json"), HasSubstr("parse error")));
  bad_input(base + " " + edited("object.json", [](auto& j) { j["runs"] = nlohmann::json::object(); }),
            HasSubstr("object.json: runs: expected a list"));
  bad_input(base + " " + edited("future.json", [](auto& j) { j["schema_version"] = 7; }),
            AllOf(HasSubstr("future.json"), HasSubstr("schema_version 7")));
  bad_input(base + " " + edited("none.json", [](auto& j) { j["runs"] = nlohmann::json::array(); }),
            HasSubstr("none.json: no run has the id of a run of"));
  bad_input(base + " " + edited("relabelled.json", [](auto& j) { j["runs"][0]["id"] = "pid_v2/li2014/step_1um"; }),
            HasSubstr("base: pid/li2014/step_1um, ...; new: pid_v2/li2014/step_1um"));
  bad_input(base + " " + base + " --policy " + write("policy.json", "{\"rules\": ["),
            AllOf(HasSubstr("policy.json"), HasSubstr("parse error")));
}

}  // namespace
