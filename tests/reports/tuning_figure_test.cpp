// The page's tuning figure and table from a tuned suite's records: the best-so-far curve as
// steps held to the last evaluation, a row per tuned controller, nothing for untuned entries.
#include <cmath>

#include <gtest/gtest.h>

#include "reports/page/tuning_figure.hpp"

namespace ctrlbench::report {
namespace {

const nlohmann::json& suite() {
  static const nlohmann::json s = nlohmann::json::parse(R"({"controllers": [
    {"name": "pid", "label": "pd", "params": {"kp": 2},
     "tuning": {"budget": 10, "evaluations": 10, "feasible": true, "wall_s": 1.5, "best_so_far": [[1, 5], [7, 3]],
                "initial": {"params": {"kp": 1}, "cost": 5, "feasible": true},
                "best": {"params": {"kp": 2}, "cost": 3, "feasible": true}}},
    "bl_smc",
    {"name": "adrc", "tuning": {"budget": 10, "evaluations": 10, "feasible": false, "best_so_far": [],
                                "initial": {"params": {"wc": 1}, "cost": 9, "feasible": false},
                                "least_violating": {"params": {"wc": 3}, "cost": 8, "feasible": false}}}]})");
  return s;
}

TEST(TuningFigure, TheBestSoFarCurveIsAStepFunctionToTheLastEvaluation) {
  const Figure f = convergence_figure(suite(), [](const std::string&) { return std::string("#000000"); });
  ASSERT_EQ(f.series.size(), 1u);  // adrc found nothing feasible: no curve
  EXPECT_EQ(f.series[0].title, "pd");
  EXPECT_EQ(f.series[0].x, (std::vector<double>{1, 7, 7, 10}));
  EXPECT_EQ(f.series[0].y, (std::vector<double>{5, 5, 3, 3}));
  EXPECT_TRUE(f.log_y);
  EXPECT_TRUE(convergence_figure(nlohmann::json::object(), [](const std::string&) { return std::string(); }).series.empty());
}

TEST(TuningFigure, ARowPerTunedController) {
  const std::vector<TunedRow> rows = tuned_rows(suite());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].controller, "pd");
  EXPECT_EQ(rows[0].params, "kp = 2");
  EXPECT_EQ(rows[0].start_params, "kp = 1");
  EXPECT_EQ(rows[0].cost, 3);
  EXPECT_EQ(rows[0].start_cost, 5);
  EXPECT_EQ(rows[0].evaluations, 10);
  EXPECT_EQ(rows[1].controller, "adrc");
  EXPECT_FALSE(rows[1].feasible);
  EXPECT_TRUE(std::isnan(rows[1].cost));
  EXPECT_EQ(rows[1].params, "wc = 3");  // the least violating
}

TEST(TuningFigure, TheRowSaysHowFarTheStartsAgreeAndWhatBinds) {
  nlohmann::json s = suite();
  auto& rec = s["controllers"][0]["tuning"];
  rec["starts"] = nlohmann::json::array({{{"cost", 3}}, {{"cost", 3.3}}, {{"cost", 3.1}}});
  rec["spread"] = 0.1;
  rec["converged"] = true;
  rec["range_binds"] = {"kp", "kd"};
  const std::vector<TunedRow> rows = tuned_rows(s);
  EXPECT_EQ(rows[0].starts, 3u);
  EXPECT_EQ(rows[0].spread, 0.1);
  EXPECT_TRUE(rows[0].converged);
  EXPECT_EQ(rows[0].range_binds, "kp, kd");
  EXPECT_FALSE(rows[0].cost_flat);
  EXPECT_EQ(rows[1].starts, 1u);  // a record from before multi-start, which judged no convergence
  EXPECT_FALSE(rows[1].convergence_recorded);
  EXPECT_TRUE(rows[0].convergence_recorded);
}

TEST(TuningFigure, AForgedRecordIsDrawnAsFarAsItIsLegalAndAZeroCostIsNotOnALogAxis) {
  const nlohmann::json s = nlohmann::json::parse(R"({"controllers": [
    {"name": "pid", "label": 7, "tuning": {"budget": "ten", "evaluations": null, "feasible": "yes", "wall_s": [],
     "best_so_far": [[1, 4], [2, "x"], [null, 3], [3], "junk", [5, 0]], "initial": [], "best": {"params": 3},
     "starts": {}, "spread": "wide", "converged": 1, "range_binds": [1, "kp"]}},
    {"name": "adrc", "tuning": {"best_so_far": {"not": "a list"}}}]})");
  std::vector<TunedRow> rows;
  ASSERT_NO_THROW(rows = tuned_rows(s));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].controller, "pid");  // the label is not a string: the name
  EXPECT_EQ(rows[0].budget, 0);
  EXPECT_FALSE(rows[0].feasible);
  EXPECT_FALSE(rows[0].converged);
  EXPECT_TRUE(std::isnan(rows[0].spread));
  EXPECT_EQ(rows[0].range_binds, "kp");
  Figure f;
  ASSERT_NO_THROW(f = convergence_figure(s, [](const std::string&) { return std::string("#000000"); }));
  ASSERT_EQ(f.series.size(), 1u);
  EXPECT_EQ(f.series[0].x, (std::vector<double>{1, 5, 5, 5}));  // the two legal pairs, held to the last
  EXPECT_EQ(f.series[0].y, (std::vector<double>{4, 4, 0, 0}));
  EXPECT_FALSE(f.log_y);  // a cost of 0 has no logarithm
}

}  // namespace
}  // namespace ctrlbench::report
