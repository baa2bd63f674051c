// The tuning block is validated before anything runs, and each error names its field: an
// unknown parameter, min >= max, a log range through 0, an unknown metric or algorithm, a
// training seed that is also held out. "declared" takes the controller's own ranges.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bench/builtins.hpp"
#include "tuning_error.hpp"
#include "tune/tuning_block.hpp"

namespace ctrlbench::tune {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

nlohmann::json suite_json() {
  return nlohmann::json::parse(R"({
    "name": "t",
    "controllers": [{"name": "pid", "tune": {"kp": {"min": 1, "max": 1e4, "scale": "log"}}}, "adrc"],
    "plants": ["linear2"],
    "references": [{"name": "step", "label": "s1"}, {"name": "sine", "label": "sine"}],
    "sim": {"dt_s": 1e-6, "seeds": [0, 1, 2]},
    "tuning": {"cost": {"rmse_m": {"weight": 1, "scale": "reference"}, "u_dev_rms_v": {"weight": 0.01}},
               "constraints": {"overshoot_pct": {"max": 5}, "status": "ok"},
               "train": {"seeds": [0, 1], "references": ["s1"]}, "holdout": {"seeds": [2]}}
  })");
}

std::string error_of(const nlohmann::json& j) { return testing::tuning_error_of(j); }

TEST(TuningBlock, ReadsEveryField) {
  const Registries reg = builtin_registries();
  const TuningBlock b = parse_tuning(parse_suite(suite_json(), "t.json", reg), reg);
  ASSERT_EQ(b.cost.size(), 2u);
  EXPECT_EQ(b.cost[0].metric, "rmse_m");
  EXPECT_TRUE(b.cost[0].scale_by_reference);
  EXPECT_EQ(b.cost[1].weight, 0.01);
  ASSERT_EQ(b.constraints.size(), 1u);
  EXPECT_EQ(b.constraints[0].name(), "overshoot_pct <= 5");
  EXPECT_EQ(b.budget, 400);
  ASSERT_EQ(b.stages.size(), 2u);
  EXPECT_EQ(b.stages[0].name, "GN_ISRES");
  EXPECT_EQ(b.stages[1].name, "LN_COBYLA");
  EXPECT_EQ(b.train_seeds, (std::vector<std::uint64_t>{0, 1}));
  EXPECT_EQ(b.train_references, (std::vector<std::size_t>{0}));
  EXPECT_EQ(b.holdout_seeds, (std::vector<std::uint64_t>{2}));
  ASSERT_EQ(b.controllers.size(), 1u);  // adrc has no "tune": left as it is
  EXPECT_EQ(b.controllers[0].axes[0].scale, TuneScale::log);
}

TEST(TuningBlock, DeclaredTakesTheControllersOwnRanges) {
  nlohmann::json j = suite_json();
  j["controllers"][1] = {{"name", "adrc"}, {"tune", "declared"}};
  j["controllers"][0]["tune"] = {{"kd", "declared"}};
  const Registries reg = builtin_registries();
  const TuningBlock b = parse_tuning(parse_suite(j, "t.json", reg), reg);
  ASSERT_EQ(b.controllers.size(), 2u);
  const auto& adrc_specs = reg.controllers.get("adrc").specs;
  std::size_t declared = 0;
  for (const auto& s : adrc_specs) declared += s.tune.has_value();
  ASSERT_EQ(b.controllers[1].axes.size(), declared);
  EXPECT_EQ(b.controllers[1].axes[0].name, "wc");
  EXPECT_EQ(b.controllers[1].axes[0].min, adrc_specs[0].tune->min);
  EXPECT_EQ(b.controllers[0].axes[0].name, "kd");
}

TEST(TuningBlock, EveryMistakeNamesItsField) {
  auto with = [](const char* pointer, const nlohmann::json& v) {
    nlohmann::json j = suite_json();
    j[nlohmann::json::json_pointer(pointer)] = v;
    return error_of(j);
  };
  EXPECT_THAT(with("/controllers/0/tune/kq", {{"min", 1}, {"max", 2}}),
              AllOf(HasSubstr("t.json: controllers[0].tune.kq"), HasSubstr("unknown parameter of pid"), HasSubstr("kp, ki")));
  EXPECT_THAT(with("/controllers/0/tune/kp/min", 1e5), AllOf(HasSubstr("controllers[0].tune.kp"), HasSubstr("min = 100000 >= max = 10000")));
  EXPECT_THAT(with("/controllers/0/tune/kd", {{"min", 0}, {"max", 1}, {"scale", "log"}}),
              AllOf(HasSubstr("controllers[0].tune.kd"), HasSubstr("log range must not reach 0")));
  EXPECT_THAT(with("/controllers/0/tune/kd", {{"min", -1}, {"max", 1}}),
              AllOf(HasSubstr("controllers[0].tune.kd.min = -1"), HasSubstr("outside the allowed range [0, inf)")));
  EXPECT_THAT(with("/controllers/0/tune/feedforward", {{"min", 0}, {"max", 1}}),
              HasSubstr("controllers[0].tune.feedforward: is boolean; only numbers are tuned"));
  EXPECT_THAT(with("/controllers/0/tune/derivative_filter_hz", "declared"),
              HasSubstr("pid declares no tuning range for derivative_filter_hz"));
  EXPECT_THAT(with("/tuning/cost/rmse", {{"weight", 1}}), AllOf(HasSubstr("tuning.cost.rmse: unknown metric"), HasSubstr("rmse_m")));
  EXPECT_THAT(with("/tuning/constraints/overshoot", {{"max", 1}}), HasSubstr("tuning.constraints.overshoot: unknown metric"));
  EXPECT_THAT(with("/tuning/constraints/status", "any"), HasSubstr("tuning.constraints.status: expected \"ok\""));
  EXPECT_THAT(with("/tuning/algorithm", "isres+bobyqa"),
              AllOf(HasSubstr("tuning.algorithm"), HasSubstr("unknown algorithm \"bobyqa\""), HasSubstr("LN_COBYLA")));
  EXPECT_THAT(with("/tuning/budget", 0), HasSubstr("tuning.budget: expected an integer in [1, 1000000]"));
  nlohmann::json one = suite_json();
  one["tuning"]["budget"] = 1;
  one["tuning"]["starts"] = 3;  // said, not silently overridden
  EXPECT_THAT(error_of(one), HasSubstr("tuning.starts: = 3 with tuning.budget = 1: every start would evaluate the same"));
  EXPECT_THAT(with("/tuning/cost/rmse_m/weight", -1), HasSubstr("tuning.cost.rmse_m.weight: = -1 must be > 0"));
  EXPECT_THAT(with("/tuning/cost/rmse_m/scale", "ref"), HasSubstr("tuning.cost.rmse_m.scale: expected \"reference\""));
  EXPECT_THAT(with("/tuning/train/references", {"s2"}), AllOf(HasSubstr("tuning.train.references[0]"), HasSubstr("known: s1, sine")));
  EXPECT_THAT(with("/tuning/holdout/seeds", {1, 2}), AllOf(HasSubstr("tuning.holdout.seeds"), HasSubstr("seed 1 is also a training seed")));
  EXPECT_THAT(with("/tuning/train/seeds", {0, 0}), HasSubstr("tuning.train.seeds[1]: 0 appears twice"));
  EXPECT_THAT(with("/tuning/rate", 1), HasSubstr("tuning.rate: unknown key"));
  nlohmann::json none = suite_json();
  none["controllers"][0].erase("tune");
  EXPECT_THAT(error_of(none), HasSubstr("no entry has \"tune\""));
  nlohmann::json missing = suite_json();
  missing.erase("tuning");
  EXPECT_THAT(error_of(missing), HasSubstr("t.json: tuning: missing"));
}

}  // namespace
}  // namespace ctrlbench::tune
