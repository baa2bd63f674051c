// ctrlbench export as a user runs it: a small Monte Carlo suite run, its report exported as
// CSV and read back, a row per run, sample and metric holding the report's values bit for bit.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/csv_line.hpp"
#include "../common/ctrlbench_command.hpp"
#include "../common/scratch_dir.hpp"
#include "results/report.hpp"

namespace {

namespace fs = std::filesystem;
using ctrlbench::testing::run_ctrlbench;

// A cell as the report's number: empty is NaN (null in the report).
double cell_value(const std::string& cell) { return cell.empty() ? std::nan("") : std::strtod(cell.c_str(), nullptr); }

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(ExportCli, ARowPerRunSampleAndMetricWithTheReportsValues) {
  const ctrlbench::testing::ScratchDir scratch("export_cli");
  const fs::path& dir = scratch.path();
  constexpr int kSamples = 6;
  const std::string suite = scratch.write("mc.json", R"({"name": "mc", "controllers": ["pid", "bl_smc"], "plants": ["linear2"],
    "references": [{"name": "step", "params": {"amplitude_m": 1e-6, "duration_s": 2e-3}}],
    "sim": {"dt_s": 1e-5},
    "uncertainty": {"samples": 6, "seed": 3, "plant": {"a0": {"uniform_rel": [0.8, 1.2]}}}})");
  const auto ran = run_ctrlbench("run " + suite + " --no-timing -o " + scratch.file("r.json"));
  ASSERT_EQ(ran.code, 0) << ran.output;
  const auto exported = run_ctrlbench("export " + scratch.file("r.json") + " -o " + scratch.file("r.csv"));
  ASSERT_EQ(exported.code, 0) << exported.output;
  const ctrlbench::report::Report r = ctrlbench::report::read_report(dir / "r.json");
  ASSERT_EQ(r.runs.size(), 2u);

  std::ifstream is(dir / "r.csv");
  std::string line;
  ASSERT_TRUE(std::getline(is, line));
  const std::vector<std::string> header = ctrlbench::testing::csv_fields(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  ASSERT_TRUE(column.count("drawn.a0"));
  ASSERT_TRUE(column.count("controller_label"));
  ASSERT_TRUE(column.count("metric"));
  std::size_t rows = 0;
  std::map<std::pair<std::string, std::size_t>, std::size_t> metrics_of;  // (id, sample) → its metric rows
  while (std::getline(is, line)) {
    const std::vector<std::string> row = ctrlbench::testing::csv_fields(line);
    ASSERT_EQ(row.size(), header.size()) << line;
    ++rows;
    const auto run = std::find_if(r.runs.begin(), r.runs.end(), [&](const auto& x) { return x.id == row[0]; });
    ASSERT_NE(run, r.runs.end()) << row[0];
    ASSERT_TRUE(run->samples.has_value());
    const auto& s = *run->samples;
    const auto i = static_cast<std::size_t>(std::stoul(row[column.at("sample")]));
    ASSERT_LT(i, s.status.size());
    EXPECT_EQ(row[column.at("controller")], run->controller);
    EXPECT_EQ(row[column.at("controller_label")], ctrlbench::report::id_parts(run->id)[0]);
    EXPECT_EQ(row[column.at("status")], s.status[i]);
    EXPECT_EQ(cell_value(row[column.at("drawn.a0")]), s.drawn.at("a0")[i]);  // 17 digits: the same double
    const std::string& name = row[column.at("metric")];
    ASSERT_TRUE(s.metrics.count(name)) << name;
    EXPECT_TRUE(same(cell_value(row[column.at("value")]), s.metrics.at(name)[i])) << name << " of " << row[0] << " sample " << i;
    ++metrics_of[{row[0], i}];
  }
  // One row per run, sample and metric: every metric of every sample, none twice.
  std::size_t expected = 0;
  for (const auto& run : r.runs) expected += run.samples->metrics.size() * kSamples;
  EXPECT_EQ(rows, expected);
  EXPECT_EQ(metrics_of.size(), r.runs.size() * kSamples);
  EXPECT_GT(rows, r.runs.size() * kSamples * 10);  // every metric of every sample was checked, not a few

  // Standard output gives the same table; a missing report is a usage error.
  const auto to_stdout = run_ctrlbench("export " + scratch.file("r.json"));
  std::ifstream again(dir / "r.csv");
  std::stringstream file;
  file << again.rdbuf();
  EXPECT_EQ(to_stdout.output, file.str());
  EXPECT_EQ(run_ctrlbench("export " + scratch.file("none.json")).code, 2);
}

}  // namespace
