// The ctrlbench command as a user runs it: exit codes, messages, no half reports.
#include <filesystem>
#include <fstream>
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

TEST_F(Cli, CompareExitCodes) {
  const std::string suite = write("q.json", R"({"name": "q", "controllers": ["pid"], "plants": ["li2014"],
      "references": ["step_1um"], "sim": {"dt_s": 1e-8, "duration_s": 1e-4}, "timing": {"samples": 300, "warmup": 30}})");
  ASSERT_EQ(run_ctrlbench("run " + suite + " -o " + report()).code, 0);
  const std::string base = report();
  EXPECT_EQ(run_ctrlbench("compare " + base + " " + base).code, 0);

  // The same report with one RMSE 50 % higher.
  nlohmann::json j = ctrlbench::report::to_json(ctrlbench::report::read_report(base));
  j["runs"][0]["metrics"]["rmse_m"] = j["runs"][0]["metrics"]["rmse_m"].get<double>() * 1.5;
  const std::string worse = write("worse.json", j.dump());
  const Result r = run_ctrlbench("compare " + base + " " + worse + " --format md");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.output, AllOf(HasSubstr("| pid/li2014/step_1um | rmse_m |"), HasSubstr("regressed")));

  // What the gate cannot see fails it, by name: a run gone (exit 1), runs not a list (exit 2).
  nlohmann::json fewer = ctrlbench::report::to_json(ctrlbench::report::read_report(base));
  fewer["runs"][0]["metrics"].erase("overshoot_pct");
  const Result gone = run_ctrlbench("compare " + base + " " + write("fewer.json", fewer.dump()));
  EXPECT_EQ(gone.code, 1);
  EXPECT_THAT(gone.output, HasSubstr("pid/li2014/step_1um: metric overshoot_pct is in the base, missing"));
  // No run matched: nothing was compared, and that is bad input, not a verdict.
  fewer["runs"] = nlohmann::json::array();
  const Result none = run_ctrlbench("compare " + base + " " + write("none.json", fewer.dump()));
  EXPECT_EQ(none.code, 2);
  EXPECT_THAT(none.output, HasSubstr("none.json: no run has the id of a run of"));
  nlohmann::json relabelled = ctrlbench::report::to_json(ctrlbench::report::read_report(base));
  relabelled["runs"][0]["id"] = "pid_v2/li2014/step_1um";
  const Result other = run_ctrlbench("compare " + base + " " + write("relabelled.json", relabelled.dump()));
  EXPECT_EQ(other.code, 2);
  EXPECT_THAT(other.output, AllOf(HasSubstr("base: pid/li2014/step_1um"), HasSubstr("new: pid_v2/li2014/step_1um")));

  // A retuned controller keeps its id: its parameter change is shown beside the metric change.
  nlohmann::json retuned = ctrlbench::report::to_json(ctrlbench::report::read_report(base));
  retuned["runs"][0]["params"]["controller"]["kp"] = 12345.0;
  retuned["runs"][0]["metrics"]["rmse_m"] = retuned["runs"][0]["metrics"]["rmse_m"].get<double>() * 2;
  const Result tuned = run_ctrlbench("compare " + base + " " + write("retuned.json", retuned.dump()));
  EXPECT_EQ(tuned.code, 1);
  EXPECT_THAT(tuned.output, AllOf(HasSubstr("parameters changed"), HasSubstr("controller.kp"), HasSubstr("-> 12345"),
                                  HasSubstr("rmse_m"), Not(HasSubstr("missing in the new report"))));
  fewer["runs"] = nlohmann::json::object();
  const Result object = run_ctrlbench("compare " + base + " " + write("object.json", fewer.dump()));
  EXPECT_EQ(object.code, 2);
  EXPECT_THAT(object.output, HasSubstr("object.json: runs: expected a list"));

  j["schema_version"] = 7;
  const std::string future = write("future.json", j.dump());
  const Result v = run_ctrlbench("compare " + base + " " + future);
  EXPECT_EQ(v.code, 2);
  EXPECT_THAT(v.output, HasSubstr("schema_version 7"));
  EXPECT_EQ(run_ctrlbench("compare " + base + " /no/such/report.json").code, 2);
  const std::string policy = write("policy.json", "{\"rules\": [");
  const Result p = run_ctrlbench("compare " + base + " " + base + " --policy " + policy);
  EXPECT_EQ(p.code, 2);
  EXPECT_THAT(p.output, HasSubstr("parse error"));
}

}  // namespace
