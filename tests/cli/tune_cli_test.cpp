// ctrlbench tune as a user runs it: exit 0 and a tuned suite that `ctrlbench run` takes, with
// the held-out seeds and a tuning record; exit 2 naming the field for a bad tuning block;
// exit 1, the entry's params kept, when nothing is feasible.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../common/ctrlbench_command.hpp"
#include "../common/scratch_dir.hpp"

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

using ctrlbench::testing::run_ctrlbench;

class TuneCli : public ::testing::Test {
 protected:
  std::string suite(const std::string& kd_range, const std::string& constraints = "{}") {
    const std::string p = scratch_.file("pd.json");
    std::ofstream(p) << R"({"name": "pd", "controllers": [{"name": "pid", "label": "pd",
        "params": {"kp": 1, "ki": 0, "kd": 0.01, "derivative_filter_hz": 200},
        "tune": {"kp": {"min": 0.01, "max": 100, "scale": "log"}, "kd": )" << kd_range << R"(}}, "bl_smc"],
      "plants": [{"name": "linear2", "params": {"a1": 1, "a0": 1, "b": 100, "noise_std_m": 1e-6}}],
      "references": [{"name": "step", "params": {"amplitude_m": 1e-3, "duration_s": 0.5}}],
      "sim": {"dt_s": 1e-3, "seeds": [7]},
      "tuning": {"cost": {"ise": {"weight": 1, "scale": 1e-9}}, "budget": 20, "constraints": )" << constraints << R"(,
                 "train": {"seeds": [0, 1]}, "holdout": {"seeds": [7, 8]}}})";
    return p;
  }
  std::string path(const std::string& name) const { return scratch_.file(name); }
  static nlohmann::json read_json(const std::string& file) {
    nlohmann::json j;
    std::ifstream(file) >> j;
    return j;
  }
  // Exit 2 with `message`, and nothing written.
  void expect_refused(const std::string& kd_range, const std::string& message) {
    const auto r = run_ctrlbench("tune " + suite(kd_range) + " -o " + path("t.json"));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(message));
    EXPECT_FALSE(fs::exists(path("t.json")));
  }
  ctrlbench::testing::ScratchDir scratch_{"tune_cli"};
};

TEST_F(TuneCli, WritesATunedSuiteThatRunsOnTheHeldOutSeeds) {
  const std::string out = path("tuned.json");
  const auto r = run_ctrlbench("tune " + suite(R"({"min": 1e-4, "max": 1, "scale": "log"})") + " --threads 2 -o " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("pd  evaluation 1  cost"));
  EXPECT_THAT(r.output, HasSubstr("20 evaluations"));
  nlohmann::json tuned = read_json(out);
  EXPECT_EQ(tuned["sim"]["seeds"], nlohmann::json::array({7, 8}));
  EXPECT_EQ(tuned["controllers"][0]["label"], "pd");
  EXPECT_EQ(tuned["controllers"][0]["tuning"]["evaluations"], 20);
  EXPECT_EQ(tuned["controllers"][0]["tuning"]["initial"]["params"]["kd"], 0.01);  // exactly the entry's
  EXPECT_EQ(tuned["controllers"][1], "bl_smc");  // no "tune": as it was
  const auto again = run_ctrlbench("run " + out + " --no-timing -o " + path("report.json"));
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("pd/linear2/step/8"));
}

TEST_F(TuneCli, ABadTuningBlockExitsWith2NamingTheField) {
  expect_refused(R"({"min": 0, "max": 1, "scale": "log"})", "controllers[0].tune.kd: a log range must not reach 0");
}

TEST_F(TuneCli, AnInfeasibleTuningExitsWith1AndKeepsTheEntrysParams) {
  const std::string out = path("tuned.json");
  const auto r = run_ctrlbench("tune " + suite(R"({"min": 1e-4, "max": 1, "scale": "log"})", R"({"rmse_m": {"max": 1e-6}})") +
                     " -o " + out);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("pd: no candidate meets the constraints in 20 evaluations; the least violating"));
  nlohmann::json tuned = read_json(out);
  EXPECT_EQ(tuned["controllers"][0]["params"]["kd"], 0.01);
  EXPECT_FALSE(tuned["controllers"][0]["tuning"]["feasible"].get<bool>());
}

TEST_F(TuneCli, AStartValueOutsideItsRangeIsRefusedNamingTheField) {
  // The entry's kd = 0.01: a tuning from the clamped 1e-3 would tune, and a budget-1 tuning
  // would judge, gains the entry does not have.
  expect_refused(R"({"min": 1e-4, "max": 1e-3, "scale": "log"})",
                 "controllers[0].tune.kd: pd's own kd = 0.01 lies outside the range [0.0001, 0.001]");
}

TEST_F(TuneCli, ACostThatRanksNothingExitsWith1KeepsTheParamsAndItsPageDraws) {
  // linear2 has no voltage limit: saturation_fraction is 0 for every candidate.
  nlohmann::json s = read_json(suite(R"({"min": 1e-4, "max": 1, "scale": "log"})"));
  s["tuning"]["cost"] = {{"saturation_fraction", {{"weight", 1}}}};
  const std::string in = path("flat.json");
  std::ofstream(in) << s.dump();
  const std::string out = path("tuned.json");
  const auto r = run_ctrlbench("tune " + in + " -o " + out);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("pd: the cost was 0 for every feasible candidate: it cannot tell them apart"));
  nlohmann::json tuned = read_json(out);
  EXPECT_EQ(tuned["controllers"][0]["params"], s["controllers"][0]["params"]);
  EXPECT_TRUE(tuned["controllers"][0]["tuning"]["cost_flat"].get<bool>());
  const auto page = run_ctrlbench("run " + out + " --no-timing -o " + path("r.json") + " --html " + path("page"));
  EXPECT_EQ(page.code, 0) << page.output;
  std::ifstream html(path("page") + "/index.html");
  const std::string body((std::istreambuf_iterator<char>(html)), {});
  EXPECT_THAT(body, HasSubstr("the cost was the same for every feasible candidate: nothing was tuned"));
}

TEST_F(TuneCli, EachStartIsReportedAndTheKeptOneFlaggedWithTheSpread) {
  const std::string out = path("tuned.json");
  const auto r = run_ctrlbench("tune " + suite(R"({"min": 1e-4, "max": 1, "scale": "log"})") + " -o " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("budget 20 per start, 3 starts"));
  EXPECT_THAT(r.output, HasSubstr("pd  start 1 (seed 1): cost "));
  EXPECT_THAT(r.output, HasSubstr("<- kept"));
  EXPECT_THAT(r.output, HasSubstr("tuning spread "));
  nlohmann::json tuned = read_json(out);
  const auto& rec = tuned["controllers"][0]["tuning"];
  ASSERT_EQ(rec["starts"].size(), 3u);
  EXPECT_EQ(rec["evaluations_total"], 60);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& st : rec["starts"]) {
    lo = std::min(lo, st["cost"].get<double>());
    hi = std::max(hi, st["cost"].get<double>());
  }
  EXPECT_EQ(rec["best"]["cost"].get<double>(), lo);  // the kept start is the cheapest
  EXPECT_EQ(rec["starts"][rec["kept_start"].get<std::size_t>() - 1]["cost"].get<double>(), lo);  // 1-based
  EXPECT_DOUBLE_EQ(rec["spread"].get<double>(), (hi - lo) / lo);
}

}  // namespace
