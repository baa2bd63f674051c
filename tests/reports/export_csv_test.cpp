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

TEST(ExportCsv, ReadsBackOneRowPerRunAndSampleWithTheReportsDoubles) {
  report::Report rep;
  rep.runs = {run("a,\"b\"/linear2/step", true), run("nominal/linear2/step", false)};
  std::ostringstream os;
  report::write_csv(os, rep);
  std::istringstream in(os.str());
  std::string line;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(ctrlbench::testing::csv_fields(line));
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

}  // namespace
}  // namespace ctrlbench
