// The tidy CSV, read back: one row per run and sample, every value the report's double.
#include <cmath>
#include <cstdlib>
#include <sstream>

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

TEST(ExportCsv, ReadsBackOneRowPerRunAndSampleWithTheReportsDoubles) {
  report::Report rep;
  rep.runs = {run("a,\"b\"/linear2/step", true), run("nominal/linear2/step", false)};
  const auto rows = csv_rows(rep);
  ASSERT_EQ(rows.size(), 4u);  // header, two samples, one nominal run
  const std::vector<std::string> header{"id", "controller", "plant", "reference", "seed", "sample", "status",
                                        "drawn.k", "iae", "rmse_m", "settling_time_s"};
  EXPECT_EQ(rows[0], header);
  for (const auto& r : rows) EXPECT_EQ(r.size(), header.size());
  EXPECT_EQ(rows[1][0], "a,\"b\"/linear2/step");
  EXPECT_EQ(rows[1][5], "0");
  EXPECT_EQ(rows[2][5], "1");
  EXPECT_EQ(rows[2][6], "diverged");
  const auto& s = *rep.runs[0].samples;
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(std::strtod(rows[1 + i][7].c_str(), nullptr), s.drawn.at("k")[i]);  // bit for bit
    EXPECT_EQ(std::strtod(rows[1 + i][8].c_str(), nullptr), s.metrics.at("iae")[i]);
  }
  EXPECT_EQ(std::strtod(rows[1][9].c_str(), nullptr), s.metrics.at("rmse_m")[0]);
  EXPECT_EQ(rows[2][9], "");      // NaN: no value
  EXPECT_EQ(rows[1][10], "");     // a metric this run does not have
  EXPECT_EQ(rows[3][5], "");      // the nominal run has no sample
  EXPECT_EQ(rows[3][4], "3");
  EXPECT_EQ(std::strtod(rows[3][9].c_str(), nullptr), 1.0 / 3);
  EXPECT_EQ(rows[3][10], "");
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
  const auto rows = csv_rows(rep);
  ASSERT_EQ(rows.size(), 2u);  // a quoted carriage return does not end a line
  EXPECT_EQ(rows[1][0], "'=HYPERLINK(\"http://x\")/linear2/step");
  EXPECT_EQ(rows[1][1], "'+cmd");
  EXPECT_EQ(rows[1][2], "'-2+3");
  EXPECT_EQ(rows[1][3], "'@SUM(A1)");
  EXPECT_EQ(rows[1][6], "'\tok");
  // Metric columns in name order: "\rrmse_m" (a carriage return sorts first), then iae.
  EXPECT_EQ(rows[0][7], "'\rrmse_m");
  EXPECT_EQ(rows[0][8], "iae");
  EXPECT_EQ(rows[1][7], "-1.5");  // a number, negative, as it is
  EXPECT_EQ(rows[1][8], "2");
}

}  // namespace
}  // namespace ctrlbench
