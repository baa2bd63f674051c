// The tidy CSV, read back: one row per run, sample and metric, every value the report's double.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "../common/csv_line.hpp"
#include "reports/export_csv.hpp"

namespace ctrlbench {
namespace {

report::Run run(const std::string& id, bool monte_carlo) {
  report::Run r;
  r.id = id;
  r.controller = "pid";
  r.plant = "linear2";
  r.reference = "step";
  r.seed = 3;
  r.status = "ok";
  if (!monte_carlo) {
    r.metrics = {{"rmse_m", 1.0 / 3}, {"settling_time_s", std::nan("")}};
    return r;
  }
  report::SampleSet s;
  s.status = {"ok", "diverged"};
  s.drawn["k"] = {1.0 + 1e-16 * 3, 0.1};
  s.metrics["rmse_m"] = {std::sqrt(2.0) * 1e-9, std::nan("")};
  s.metrics["iae"] = {1e-300, 2.5};
  r.samples = s;
  return r;
}

// The export of `rep`, read back a line at a time.
std::vector<std::vector<std::string>> csv_rows(const report::Report& rep) {
  std::ostringstream os;
  report::write_csv(os, rep);
  std::istringstream in(os.str());
  std::string line;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(ctrlbench::testing::csv_fields(line));
  return rows;
}

// A (run, sample, metric) row, read by column name.
struct Rows {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  const std::string& at(std::size_t row, const std::string& column) const {
    const auto it = std::find(header.begin(), header.end(), column);
    if (it == header.end()) throw std::runtime_error("no column " + column);
    return rows.at(row).at(static_cast<std::size_t>(it - header.begin()));
  }
};

Rows table(const report::Report& rep) {
  auto all = csv_rows(rep);
  Rows t{all.front(), {all.begin() + 1, all.end()}};
  for (const auto& r : t.rows) EXPECT_EQ(r.size(), t.header.size());
  return t;
}

TEST(ExportCsv, ReadsBackOneRowPerRunSampleAndMetricWithTheReportsDoubles) {
  report::Report rep;
  rep.runs = {run("a,\"b\"/linear2/step", true), run("nominal/linear2/step", false)};
  const Rows t = table(rep);
  EXPECT_EQ(t.header, (std::vector<std::string>{"id", "controller_label", "controller", "plant_label", "plant",
                                                "reference_label", "reference", "seed", "sample", "status", "drawn.k",
                                                "metric", "unit", "value"}));
  ASSERT_EQ(t.rows.size(), 6u);  // two samples of two metrics, the nominal run's two metrics
  const auto& s = *rep.runs[0].samples;
  const std::pair<std::size_t, const char*> sample_metric[] = {{0, "iae"}, {0, "rmse_m"}, {1, "iae"}, {1, "rmse_m"}};
  for (std::size_t row = 0; row < 4; ++row) {
    const auto [i, name] = sample_metric[row];
    EXPECT_EQ(t.at(row, "id"), "a,\"b\"/linear2/step");
    EXPECT_EQ(t.at(row, "controller_label"), "a,\"b\"");  // the label beside the registered name
    EXPECT_EQ(t.at(row, "controller"), "pid");
    EXPECT_EQ(t.at(row, "sample"), std::to_string(i));
    EXPECT_EQ(t.at(row, "status"), s.status[i]);
    EXPECT_EQ(std::strtod(t.at(row, "drawn.k").c_str(), nullptr), s.drawn.at("k")[i]);  // bit for bit
    EXPECT_EQ(t.at(row, "metric"), name);
    const double v = s.metrics.at(name)[i];
    if (std::isnan(v)) {
      EXPECT_EQ(t.at(row, "value"), "");  // NaN: no value
    } else {
      EXPECT_EQ(std::strtod(t.at(row, "value").c_str(), nullptr), v);
    }
  }
  EXPECT_EQ(t.at(1, "unit"), "m");
  EXPECT_EQ(t.at(4, "controller_label"), "nominal");
  EXPECT_EQ(t.at(4, "plant_label"), "linear2");
  EXPECT_EQ(t.at(4, "reference_label"), "step");
  EXPECT_EQ(t.at(4, "sample"), "");   // the nominal run has no sample
  EXPECT_EQ(t.at(4, "drawn.k"), "");  // nor anything drawn
  EXPECT_EQ(t.at(4, "seed"), "3");
  EXPECT_EQ(t.at(4, "metric"), "rmse_m");
  EXPECT_EQ(std::strtod(t.at(4, "value").c_str(), nullptr), 1.0 / 3);
  EXPECT_EQ(t.at(5, "metric"), "settling_time_s");
  EXPECT_EQ(t.at(5, "value"), "");
}

// A run that failed before any metric keeps a row: its status is an outcome too.
TEST(ExportCsv, ARunWithoutMetricsKeepsOneRow) {
  report::Run failed = run("pid/linear2/step", false);
  failed.status = "error";
  failed.metrics.clear();
  report::Report rep;
  rep.runs = {failed};
  const Rows t = table(rep);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.at(0, "status"), "error");
  EXPECT_EQ(t.at(0, "metric"), "");
  EXPECT_EQ(t.at(0, "value"), "");
}

// A stranger's report may name a run or a metric "=HYPERLINK(...)": every text cell that a
// spreadsheet would evaluate begins with an apostrophe, numbers (negative ones too) do not.
TEST(ExportCsv, TextCellsASpreadsheetWouldEvaluateAreNeutralisedNumbersAreNot) {
  report::Run r = run("=HYPERLINK(\"http://x\")/linear2/step", false);
  r.controller = "+cmd";
  r.plant = "-2+3";
  r.reference = "@SUM(A1)";
  r.status = "\tok";
  r.metrics = {{"\rrmse_m", -1.5}, {"iae", 2.0}};
  report::Report rep;
  rep.runs = {r};
  const Rows t = table(rep);
  ASSERT_EQ(t.rows.size(), 2u);  // a quoted carriage return does not end a line
  EXPECT_EQ(t.at(0, "id"), "'=HYPERLINK(\"http://x\")/linear2/step");
  EXPECT_EQ(t.at(0, "controller_label"), "'=HYPERLINK(\"http:");  // the id's first part, neutralised too
  EXPECT_EQ(t.at(0, "controller"), "'+cmd");
  EXPECT_EQ(t.at(0, "plant"), "'-2+3");
  EXPECT_EQ(t.at(0, "reference"), "'@SUM(A1)");
  EXPECT_EQ(t.at(0, "status"), "'\tok");
  // Metrics in name order: "\rrmse_m" (a carriage return sorts first), then iae.
  EXPECT_EQ(t.at(0, "metric"), "'\rrmse_m");
  EXPECT_EQ(t.at(0, "value"), "-1.5");  // a number, negative, as it is
  EXPECT_EQ(t.at(1, "metric"), "iae");
  EXPECT_EQ(t.at(1, "value"), "2");
}

}  // namespace
}  // namespace ctrlbench
