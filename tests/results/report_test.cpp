#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/file_size_limit.hpp"
#include "../common/scratch_dir.hpp"
#include "results/context.hpp"
#include "results/report.hpp"

namespace ctrlbench::report {
namespace {

using ::testing::HasSubstr;

Report sample() {
  Report r;
  r.context = build_context();
  r.suite = {{"name", "t"}};
  Run a;
  a.id = "tsm_smdo/li2014/step_1um";
  a.controller = "tsm_smdo";
  a.plant = "li2014";
  a.reference = "step_1um";
  a.params = {{"controller", {{"k0", 2.5e4}}}};
  a.seed = 7;
  a.dt_s = 1e-8;
  a.status = "ok";
  a.integrator = "exact";
  a.metrics = {{"rmse_m", 6.3e-8}, {"settling_time_s", std::nan("")}};
  a.timing = Timing{20000, 10, 20, 30, 40, 50, 60, 25, 23, 2000, true, 4e6, 20, 10, 3, 70, {18.0, 22.0}, "node1", {}};
  for (double ns : {0.0, 10.0, 20.0, 20.0, 3e9}) a.timing->histogram.add(ns);
  a.frequency_response = {{10.0, 1.0, -0.1}, {100.0, 0.5, -1.2}};
  a.steps = 500000;
  a.wall_s = 0.05;
  Run b = a;
  b.id = "pid/li2014/step_1um";
  b.status = "diverged";
  b.diverged_at_s = 1e-4;
  b.timing.reset();
  b.frequency_response.clear();
  b.metrics = {{"rmse_m", 1.0}};
  r.runs = {a, b};
  return r;
}

TEST(Report, RoundTripsThroughJson) {
  const Report r = sample();
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j.at("schema"), "ctrlbench-report");
  EXPECT_EQ(j.at("schema_version"), 2);
  for (const char* key : {"date", "host", "cpu", "cores", "compiler", "flags", "build_type", "ctrlbench_version", "git_sha"}) {
    EXPECT_TRUE(j.at("context").contains(key)) << key;
  }
  EXPECT_TRUE(j.at("runs")[0].at("metrics").at("settling_time_s").is_null());  // NaN has no JSON form
  EXPECT_FALSE(j.at("runs")[1].contains("timing"));
  const Report back = from_json(nlohmann::json::parse(j.dump()), "r.json");
  ASSERT_EQ(back.runs.size(), 2u);
  EXPECT_EQ(back.runs[0].id, r.runs[0].id);
  EXPECT_EQ(back.runs[0].metrics.at("rmse_m"), 6.3e-8);
  EXPECT_TRUE(std::isnan(back.runs[0].metrics.at("settling_time_s")));
  EXPECT_EQ(back.runs[0].timing->p999_ns, 50);
  EXPECT_EQ(back.runs[0].timing->host, "node1");
  EXPECT_EQ(back.runs[0].timing->histogram.counts(), r.runs[0].timing->histogram.counts());
  EXPECT_EQ(back.runs[0].timing->histogram.total(), 5u);
  ASSERT_EQ(back.runs[0].frequency_response.size(), 2u);
  EXPECT_EQ(back.runs[0].frequency_response[1].gain, 0.5);
  EXPECT_EQ(back.runs[0].frequency_response[1].phase_rad, -1.2);
  EXPECT_TRUE(back.runs[1].frequency_response.empty());
  EXPECT_EQ(back.runs[0].seed, 7u);
  EXPECT_EQ(back.runs[1].status, "diverged");
  EXPECT_EQ(back.runs[1].diverged_at_s, 1e-4);
  EXPECT_EQ(to_json(back), j);
}

TEST(Report, AHistogramOfAnotherLayoutIsRefusedNotRedrawn) {
  nlohmann::json j = to_json(sample());
  nlohmann::json& h = j["runs"][0]["timing"]["histogram"];
  nlohmann::json bad = h;
  bad["bins_per_decade"] = 20;
  j["runs"][0]["timing"]["histogram"] = bad;
  try {
    from_json(j, "r.json");
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("r.json: runs[0].timing.histogram: bins other than"));
  }
  bad = h;
  bad["counts"].erase(0);
  j["runs"][0]["timing"]["histogram"] = bad;
  EXPECT_THROW(from_json(j, "r.json"), std::exception);
  j["runs"][0]["timing"].erase("histogram");  // a report from before histograms
  EXPECT_EQ(from_json(j, "r.json").runs[0].timing->histogram.total(), 0u);
}

TEST(Report, SchemaVersionIsCheckedOnRead) {
  nlohmann::json j = to_json(sample());
  j["schema_version"] = 3;
  try {
    from_json(j, "new.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("new.json: schema_version 3; this ctrlbench reads the integer versions 1, 2"));
  }
  j["schema_version"] = 1;  // version 1 is version 2 without samples and pairs: still read
  EXPECT_EQ(from_json(j, "old.json").runs.size(), sample().runs.size());
  EXPECT_THROW(from_json(nlohmann::json{{"schema", "other"}}, "x.json"), std::runtime_error);
  j = to_json(sample());
  j["runs"][0].erase("status");
  EXPECT_THAT([&] {
    try {
      from_json(j, "broken.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  }(), HasSubstr("broken.json: runs[0].status: missing"));  // the member named, not the JSON library's text
}

TEST(Report, WritesAtomically) {
  const ctrlbench::testing::ScratchDir scratch("report");
  const auto& dir = scratch.path();
  const auto path = dir / "sub" / "r.json";
  write_atomically(sample(), path);
  EXPECT_EQ(read_report(path).runs.size(), 2u);
  // Nothing but the report is left beside it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(path.parent_path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  // A target that cannot be written: an error, and the old report untouched.
  const auto blocked = dir / "blocked";
  std::filesystem::create_directories(blocked / "r.json");  // a directory where the file should go
  EXPECT_ANY_THROW(write_atomically(sample(), blocked / "r.json"));
  EXPECT_TRUE(std::filesystem::is_directory(blocked / "r.json"));
}

// The report a CI job or a colleague already has is replaced whole or not at all: a new report
// that cannot be written in full (the file size limit here, a full disk in the field) leaves
// the old one readable, and one that is written never changes the old file under a reader.
TEST(Report, AFailedRewriteLeavesTheOldReportWhole) {
  const ctrlbench::testing::ScratchDir scratch("report_rewrite");
  const auto& dir = scratch.path();
  const auto path = dir / "r.json";
  write_atomically(sample(), path);
  const auto old_size = std::filesystem::file_size(path);
  Report bigger = sample();
  for (int i = 0; i < 200; ++i) {
    bigger.runs.push_back(bigger.runs[0]);
    bigger.runs.back().id += '/';  // in two steps: GCC 12 warns (-Wrestrict) on "/" + string
    bigger.runs.back().id += std::to_string(i);
  }
  const std::string error =
      testing::error_with_file_size_limit(old_size + 512, [&] { write_atomically(bigger, path); });
  EXPECT_THAT(error, HasSubstr("File too large"));
  EXPECT_EQ(read_report(path).runs.size(), 2u);

  std::filesystem::create_hard_link(path, dir / "held.json");  // a reader's handle on the old report
  write_atomically(bigger, path);
  EXPECT_EQ(read_report(path).runs.size(), 202u);
  EXPECT_EQ(read_report(dir / "held.json").runs.size(), 2u);
}

TEST(Report, FileStemsOfDistinctIdsAreDistinctSafeAndBounded) {
  EXPECT_EQ(file_stem("tsm_smdo/li2014/step_1um"), "tsm_smdo__li2014__step_1um");  // unfolded: as it was
  const std::vector<std::string> ids = {
      "a b/p/r", "a_b/p/r", "a.b/p/r", "a/b/p/r", "a__b/p/r", "a_/b/p/r", "a/_b/p/r", "a___b/p/r", "a\\b/p/r",
      "a:b/p/r", "a\"b/p/r", "a'b/p/r", "a*b/p/r", "a b/p/r 1", "a b/p/r_1", "../../etc/p/r", "a\u00b5b/p/r",
      std::string(300, 'x') + "/p/r", std::string(300, 'x') + "/p/r2", std::string(301, 'x') + "/p/r"};
  std::set<std::string> stems;
  for (const auto& id : ids) {
    const std::string stem = file_stem(id);
    EXPECT_TRUE(stems.insert(stem).second) << id << " and another id share the file name " << stem;
    EXPECT_LE(stem.size() + std::string("_elog.svg").size(), 255u) << id;
    EXPECT_EQ(stem.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_.~"),
              std::string::npos) << stem;
    EXPECT_NE(stem.substr(0, 1), ".") << id;  // never hidden, never "..": the '/' of "../" became "__"
    EXPECT_EQ(file_stem(id), stem) << id;     // the same name on every call: the page finds the run's trace
  }
}

// Trace files: a label with a '+' got a hash suffix although no other case had its name. A set
// of ids keeps its folded names, and only the ids whose names clash get the suffix.
TEST(Report, DistinctFileStemsSuffixOnlyTheIdsThatClash) {
  EXPECT_EQ(distinct_file_stems({"pid+ff/li2014/step_1um/0", "pid/li2014/step_1um/0"}),
            (std::vector<std::string>{"pid_ff__li2014__step_1um__0", "pid__li2014__step_1um__0"}));
  const std::vector<std::string> ids = {
      "a b/p/r", "a_b/p/r", "a+b/p/r", "a.b/p/r", "a/b/p/r", "a__b/p/r", "a_/b/p/r", "a/_b/p/r", "a___b/p/r",
      "../../etc/p/r", std::string(300, 'x') + "/p/r", std::string(300, 'x') + "/p/r2", "only+one/p/r"};
  const std::vector<std::string> stems = distinct_file_stems(ids);
  ASSERT_EQ(stems.size(), ids.size());
  EXPECT_EQ(std::set<std::string>(stems.begin(), stems.end()).size(), ids.size());  // distinct ids, distinct names
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_LE(stems[i].size() + std::string(".csv").size(), 255u) << ids[i];
    EXPECT_NE(stems[i].substr(0, 1), ".") << ids[i];
  }
  EXPECT_EQ(stems[0].substr(0, 10), "a_b__p__r~");  // "a b", "a_b" and "a+b" share a_b__p__r: each suffixed
  EXPECT_EQ(stems[1].substr(0, 10), "a_b__p__r~");
  EXPECT_EQ(stems[2].substr(0, 10), "a_b__p__r~");
  EXPECT_EQ(stems[3], "a.b__p__r");          // "a.b" clashes with nothing
  EXPECT_EQ(stems[4].substr(0, 11), "a__b__p__r~");  // "a/b" and "a__b" share a__b__p__r:
  EXPECT_EQ(stems[5].substr(0, 11), "a__b__p__r~");  // both are suffixed
  EXPECT_EQ(stems[9], "_.__..__etc__p__r");  // folded, not hidden, and alone: no suffix
  EXPECT_EQ(stems.back(), "only_one__p__r");
}

}  // namespace
}  // namespace ctrlbench::report
