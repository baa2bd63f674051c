// Shards and their merge: a partition balanced by steps, and a merged report equal, bit for
// bit in metrics, to the report of one process; every malformed set of shards refused.
#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/test_controllers.hpp"
#include "bench/shard/merge.hpp"
#include "bench/shard/shard.hpp"
#include "core/config_error.hpp"
#include "results/monte_carlo.hpp"

namespace ctrlbench {
namespace {

const Registries& registries() {
  static const Registries reg = testing::registries_with_test_controllers();
  return reg;
}

// References of very different lengths (1 000, 20 000 and 4 000 steps at 5e-8 s), noise so that the
// seed matters, and a case that fails: 3 × 2 × 3 × 2 = 36 items.
nlohmann::json uneven_suite(const std::string& name = "uneven") {
  return {{"name", name},
          {"controllers", {"tsm_smdo", "pid", "throwing_test"}},
          {"plants", {"li2014", {{"name", "li2014"}, {"label", "noisy"}, {"params", {{"noise_std_m", 1e-10}}}}}},
          {"references",
           {{{"name", "step_1um"}, {"params", {{"duration_s", 5e-5}}}},
            {{"name", "step_2um"}, {"params", {{"duration_s", 1e-3}}}},
            {{"name", "sine_100hz"}, {"label", "sine_short"}, {"params", {{"periods", 0.02}}}}}},
          {"sim", {{"dt_s", 5e-8}, {"seeds", {1, 2}}}}};
}

// The same with Monte Carlo: 5 drawn plants a case, 36 × 5 = 180 items, so that shards cut
// cases and a case's samples end up in several of them; throwing_test's samples all fail.
nlohmann::json monte_carlo_suite() {
  nlohmann::json j = uneven_suite("uneven_mc");
  j["uncertainty"] = {{"samples", 5},
                      {"seed", 3},
                      {"plant", {{"a0", {{"uniform_rel", {0.5, 1.5}}}}, {"noise_std_m", {{"uniform", {1e-11, 2e-10}}}}}}};
  return j;
}

RunOptions quick() {
  RunOptions opt;
  opt.threads = 2;
  opt.timing = false;
  return opt;
}

report::Report single(const Suite& s, const RunOptions& opt) {
  Progress quiet(null_stream(), false);
  return run_suite(s, registries(), opt, quiet);
}

// Shard reports as they come back from files: through their JSON.
std::vector<report::ShardInput> shards(const Suite& s, const RunOptions& opt, std::size_t n) {
  std::vector<report::ShardInput> out;
  Progress quiet(null_stream(), false);
  for (std::size_t i = 0; i < n; ++i) {
    const report::Report r = run_shard(s, registries(), opt, {i, n}, quiet);
    out.push_back({"shard" + std::to_string(i) + ".json", report::from_json(nlohmann::json::parse(report::to_json(r).dump()), "shard")});
  }
  return out;
}

void expect_identical_runs(const report::Report& a, const report::Report& b) {
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    const report::Run& x = a.runs[i];
    const report::Run& y = b.runs[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.status, y.status) << x.id;
    EXPECT_EQ(x.error, y.error) << x.id;
    EXPECT_EQ(x.steps, y.steps) << x.id;
    EXPECT_EQ(x.params.dump(), y.params.dump()) << x.id;  // as written: infinities are null
    ASSERT_EQ(x.metrics.size(), y.metrics.size()) << x.id;
    for (const auto& [k, v] : x.metrics) {
      const double w = y.metrics.at(k);
      // Bit for bit: equal, or both without a value.
      EXPECT_TRUE(v == w || (std::isnan(v) && std::isnan(w))) << x.id << " " << k << ": " << v << " vs " << w;
    }
  }
}

// Monte Carlo results bit for bit: every sample's status, draws and metrics, the aggregates
// and the pairs (a double's JSON text is the shortest that reads back as itself).
void expect_identical_samples(const report::Report& a, const report::Report& b) {
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    ASSERT_EQ(a.runs[i].samples.has_value(), b.runs[i].samples.has_value()) << a.runs[i].id;
    if (a.runs[i].samples) {
      EXPECT_EQ(report::to_json(*a.runs[i].samples).dump(), report::to_json(*b.runs[i].samples).dump()) << a.runs[i].id;
    }
  }
  ASSERT_EQ(a.pairs.size(), b.pairs.size());
  for (std::size_t i = 0; i < a.pairs.size(); ++i) {
    EXPECT_EQ(report::to_json(a.pairs[i]).dump(), report::to_json(b.pairs[i]).dump()) << a.pairs[i].a << " vs " << a.pairs[i].b;
  }
}

std::string message_of(const std::vector<report::ShardInput>& in) {
  try {
    report::merge_shards(in);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(merged without error)";
}

TEST(ShardSpec, ParsesIOverNAndNamesWhatIsWrong) {
  const ShardSpec s = parse_shard_spec("3/4");
  EXPECT_EQ(s.index, 3u);
  EXPECT_EQ(s.count, 4u);
  for (const char* bad : {"4/4", "1/0", "-1/4", "1", "a/4", "1/4x", "/4", "1/", " 1/4", "1/1000000"}) {
    EXPECT_THROW(parse_shard_spec(bad), ConfigError) << bad;
  }
  try {
    parse_shard_spec("4/4");
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("I = 4 is outside [0, 3]"));
  }
}

TEST(Partition, BalancesStepsNotCountsAndIsDeterministic) {
  // One long item and eight short ones: by count, 2 shards get 5 and 4 items, one of them
  // with the long item (100 + 4 vs 5 steps); by steps, the long item is alone.
  const std::vector<long long> steps = {1, 1, 1, 100, 1, 1, 1, 1, 1};
  const std::vector<std::size_t> shard_of = partition_by_steps(steps, 2);
  EXPECT_EQ(shard_of, partition_by_steps(steps, 2));
  EXPECT_EQ(std::count(shard_of.begin(), shard_of.end(), shard_of[3]), 1);
  EXPECT_EQ(shard_steps(steps, 2), (std::vector<long long>{100, 8}));
}

TEST(Partition, EveryShardIsWithinTheLargestItemOfEveryOther) {
  // The greedy bound on pseudo-random sizes (a fixed linear congruential sequence).
  std::vector<long long> steps;
  unsigned long long x = 12345;
  for (int i = 0; i < 200; ++i) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    steps.push_back(1 + static_cast<long long>((x >> 33) % 100000));
  }
  const long long largest = *std::max_element(steps.begin(), steps.end());
  for (std::size_t n : {1u, 2u, 3u, 4u, 7u, 16u}) {
    const std::vector<long long> totals = shard_steps(steps, n);
    ASSERT_EQ(totals.size(), n);
    EXPECT_EQ(std::accumulate(totals.begin(), totals.end(), 0LL), std::accumulate(steps.begin(), steps.end(), 0LL));
    const auto [lo, hi] = std::minmax_element(totals.begin(), totals.end());
    EXPECT_LE(*hi - *lo, largest) << n << " shards";
  }
}

TEST(Partition, MoreShardsThanItemsLeavesSomeEmpty) {
  EXPECT_EQ(shard_steps({5, 3}, 4), (std::vector<long long>{5, 3, 0, 0}));
}

TEST(Shard, StepsOfTheSuiteItems) {
  const Suite s = parse_suite(uneven_suite(), "test", registries());
  const std::vector<long long> steps = work_steps(s, expand_cases(s, ""), registries(), false);
  ASSERT_EQ(steps.size(), 36u);
  EXPECT_EQ(steps[0], 1000);    // step_1um: 5e-5 s at 5e-8 s
  EXPECT_EQ(steps[12], 20000);  // step_2um: 1e-3 s
  EXPECT_EQ(steps[24], 4000);   // 0.02 periods of 100 Hz: 2e-4 s
}

TEST(Merge, EqualsOneProcessBitForBitForOneToFourShards) {
  const Suite s = parse_suite(uneven_suite(), "test", registries());
  const report::Report one = single(s, quick());
  ASSERT_EQ(one.runs.size(), 36u);
  for (std::size_t n = 1; n <= 4; ++n) {
    SCOPED_TRACE(std::to_string(n) + " shards");
    std::vector<report::ShardInput> in = shards(s, quick(), n);
    std::reverse(in.begin(), in.end());  // the order of the files does not matter
    const report::Report merged = report::merge_shards(in);
    expect_identical_runs(one, merged);
    EXPECT_EQ(merged.suite.at("as_run").at("cases"), 36);
    EXPECT_EQ(merged.suite.at("as_run").at("shards"), n);
    EXPECT_TRUE(merged.shard.is_null());
  }
}

TEST(Shard, MonteCarloItemsAreSamplesBalancedBySteps) {
  const Suite s = parse_suite(monte_carlo_suite(), "test", registries());
  const std::vector<Case> cases = expand_cases(s, "");
  const std::vector<WorkItem> items = work_items(s, cases, registries(), false);
  ASSERT_EQ(items.size(), 180u);
  EXPECT_EQ(items[7].case_index, 1u);
  EXPECT_EQ(items[7].sample, 2u);
  EXPECT_EQ(items[12 * 5].steps, 20000);
  // Whole cases (5 × 20 000 steps the longest) cannot balance 4 shards to within a sample;
  // samples can: every shard within the largest item (20 000 steps) of every other.
  std::vector<long long> steps;
  for (const WorkItem& w : items) steps.push_back(w.steps);
  const std::vector<long long> totals = shard_steps(steps, 4);
  const auto [lo, hi] = std::minmax_element(totals.begin(), totals.end());
  EXPECT_LE(*hi - *lo, 20000);
  // Each case's steps count all its samples (the run's estimate), or those of its share.
  EXPECT_EQ(work_steps(s, cases, registries(), false)[0], 5 * 1000);
  Case share = cases[0];
  share.samples = {1, 4};
  EXPECT_EQ(work_steps(s, {share}, registries(), false)[0], 2 * 1000);
}

TEST(Merge, MonteCarloEqualsOneProcessBitForBitForOneToFourShards) {
  const Suite s = parse_suite(monte_carlo_suite(), "test", registries());
  RunOptions one_thread = quick();
  one_thread.threads = 1;
  const report::Report one = single(s, quick());
  ASSERT_EQ(one.runs.size(), 36u);
  ASSERT_FALSE(one.pairs.empty());
  for (std::size_t n = 1; n <= 4; ++n) {
    SCOPED_TRACE(std::to_string(n) + " shards");
    // Shards with 1 thread, the single process with 2: the count of either changes nothing.
    std::vector<report::ShardInput> in = shards(s, one_thread, n);
    std::size_t split = 0;  // runs that hold part of a case's samples
    for (const auto& shard : in) {
      for (const auto& run : shard.report.runs) split += run.samples && run.samples->status.size() < 5;
      EXPECT_TRUE(shard.report.pairs.empty());  // a shard's runs are partial: no pairs
    }
    if (n > 1) {
      EXPECT_GT(split, 0u);  // the join of a case's samples is exercised
    }
    std::reverse(in.begin(), in.end());
    const report::Report merged = report::merge_shards(in);
    expect_identical_runs(one, merged);
    expect_identical_samples(one, merged);
    EXPECT_EQ(merged.suite.at("as_run").at("cases"), 36);
  }
}

TEST(Merge, MoreShardsThanItemsGivesEmptyShardsAndTheSameReport) {
  nlohmann::json j = monte_carlo_suite();
  j["controllers"] = {"pid", "tsm_smdo"};
  j["plants"] = {"li2014"};
  j["references"] = {j["references"][0]};
  j["sim"]["seeds"] = {1};
  j["uncertainty"]["samples"] = 2;
  const Suite s = parse_suite(j, "test", registries());
  const report::Report one = single(s, quick());
  const std::vector<report::ShardInput> in = shards(s, quick(), 7);  // 4 items
  std::size_t empty = 0;
  for (const auto& shard : in) empty += shard.report.runs.empty();
  EXPECT_EQ(empty, 3u);
  const report::Report merged = report::merge_shards(in);
  expect_identical_runs(one, merged);
  expect_identical_samples(one, merged);
  EXPECT_EQ(merged.pairs.size(), 1u);
}

TEST(Merge, KeepsTheHostWhereEachRunWasTimed) {
  nlohmann::json j = uneven_suite();
  j["controllers"] = {"pid"};
  j["timing"] = {{"samples", 200}, {"warmup", 10}, {"repetitions", 1}};
  const Suite s = parse_suite(j, "test", registries());
  RunOptions opt = quick();
  opt.timing = true;
  std::vector<report::ShardInput> in = shards(s, opt, 2);
  for (auto& run : in[1].report.runs) run.timing->host = "elsewhere";
  in[1].report.context["host"] = "elsewhere";
  const report::Report merged = report::merge_shards(in);
  std::set<std::string> hosts;
  for (const auto& run : merged.runs) {
    ASSERT_TRUE(run.timing.has_value()) << run.id;
    hosts.insert(run.timing->host);
  }
  EXPECT_EQ(hosts.size(), 2u);
  EXPECT_EQ(merged.context.at("hosts").size(), 2u);
  EXPECT_FALSE(merged.context.contains("calibration_kernel_ns"));  // two machines: no one kernel
}

TEST(Merge, MissingDuplicateAndForeignShardsAreErrorsThatNameThem) {
  const Suite s = parse_suite(uneven_suite(), "test", registries());
  const std::vector<report::ShardInput> three = shards(s, quick(), 3);

  EXPECT_THAT(message_of({three[0], three[2]}), ::testing::HasSubstr("missing shard 1/3"));
  EXPECT_THAT(message_of({three[1]}), ::testing::HasSubstr("missing shards 0/3, 2/3"));
  EXPECT_THAT(message_of({three[0], three[1], three[2], three[1]}),
              ::testing::AllOf(::testing::HasSubstr("shard1.json: duplicate shard 1/3"), ::testing::HasSubstr("also shard1.json")));

  // Another suite (same shape, another name), another --full, another shard count.
  const Suite other = parse_suite(uneven_suite("other"), "test", registries());
  std::vector<report::ShardInput> foreign = three;
  foreign[2] = shards(other, quick(), 3)[2];
  foreign[2].source = "other2.json";
  EXPECT_THAT(message_of(foreign), ::testing::HasSubstr("other2.json: foreign shard: suite sha256"));
  RunOptions full = quick();
  full.full = true;
  EXPECT_NE(suite_sha256(s, full), suite_sha256(s, quick()));
  foreign[2] = shards(s, quick(), 4)[2];
  foreign[2].source = "four2.json";
  EXPECT_THAT(message_of(foreign), ::testing::HasSubstr("four2.json: foreign shard: shard 2/4"));

  // Another build.
  foreign = three;
  foreign[1].report.shard["build"]["git_sha"] = "0123456789ab";
  EXPECT_THAT(message_of(foreign), ::testing::HasSubstr("shard1.json: foreign shard: built as"));

  // Not a shard at all, and a shard whose items do not match its runs.
  foreign = three;
  foreign[0].report = single(s, quick());
  EXPECT_THAT(message_of(foreign), ::testing::HasSubstr("shard0.json: not a shard report"));
  foreign = three;
  foreign[0].report.runs.pop_back();
  EXPECT_THAT(message_of(foreign), ::testing::HasSubstr("shard0.json: "));
  foreign = three;
  std::swap(foreign[0].report.shard["items"][0], foreign[1].report.shard["items"][0]);
  foreign[0].report.shard["items"][0] = foreign[1].report.shard["items"][0];
  EXPECT_THAT(message_of(foreign), ::testing::HasSubstr("is in two shards"));
}

TEST(Merge, MonteCarloShardsThatDisagreeWithTheirBlockAreRefused) {
  const Suite s = parse_suite(monte_carlo_suite(), "test", registries());
  const std::vector<report::ShardInput> three = shards(s, quick(), 3);
  EXPECT_NO_THROW(report::merge_shards(three));
  std::vector<report::ShardInput> bad = three;
  bad[1].report.shard["samples_per_case"] = 4;
  EXPECT_THAT(message_of(bad), ::testing::HasSubstr("shard1.json: "));
  bad = three;
  for (auto& run : bad[2].report.runs) {
    if (run.samples && run.samples->status.size() > 1) {
      run.samples->status.pop_back();
      break;
    }
  }
  EXPECT_THAT(message_of(bad), ::testing::AllOf(::testing::HasSubstr("shard2.json: run "),
                                                ::testing::HasSubstr("samples but the shard block gives it")));
  bad = three;
  auto& items = bad[0].report.shard["items"];
  std::swap(items[0], items[1]);
  EXPECT_THAT(message_of(bad), ::testing::HasSubstr("shard0.json: the shard's items are not increasing"));
}

// A shard block is trusted for what the merge allocates and for what its runs are: every field
// is checked as it is read, and the runs of one case must agree across shards.
TEST(Merge, ForgedShardBlocksAreRefusedBeforeTheyAreTrusted) {
  const Suite s = parse_suite(uneven_suite(), "test", registries());
  const std::vector<report::ShardInput> three = shards(s, quick(), 3);
  std::vector<report::ShardInput> bad = three;
  for (auto& in : bad) in.report.shard["total_items"] = std::size_t{1} << 60;  // all agree: no foreign shard
  EXPECT_THAT(message_of(bad), ::testing::HasSubstr("the shards hold 36 items, but their blocks give total_items"));
  for (const char* key : {"index", "count", "total_items", "samples_per_case"}) {
    bad = three;
    bad[1].report.shard[key] = -1;
    const std::string message = message_of(bad);
    EXPECT_THAT(message, ::testing::HasSubstr(std::string("shard1.json: shard.") + key +
                                              ": expected a non-negative integer, got number -1"));
    EXPECT_THAT(message, ::testing::Not(::testing::HasSubstr("18446744073709551615")));
  }
  bad = three;
  bad[2].report.shard["items"][0] = -3;
  EXPECT_THAT(message_of(bad),
              ::testing::HasSubstr("shard2.json: shard.items[0]: expected a non-negative integer, got number -3"));
  // Every member missing or of another kind: the file and the member's path, what was expected
  // and what was found, never the JSON library's own text.
  const std::vector<std::pair<std::function<void(nlohmann::json&)>, std::string>> forged = {
      {[](nlohmann::json& b) { b["suite_sha256"] = 5; }, "shard1.json: shard.suite_sha256: expected a string, got number 5"},
      {[](nlohmann::json& b) { b["items"] = "0,1"; }, "shard1.json: shard.items: expected a list, got string \"0,1\""},
      {[](nlohmann::json& b) { b["items"][1] = 2.5; }, "shard1.json: shard.items[1]: expected a non-negative integer, got number 2.5"},
      {[](nlohmann::json& b) { b["count"] = true; }, "shard1.json: shard.count: expected a non-negative integer, got boolean true"},
      {[](nlohmann::json& b) { b.erase("build"); }, "shard1.json: shard.build: missing"},
      {[](nlohmann::json& b) { b.erase("index"); }, "shard1.json: shard.index: missing"},
  };
  for (const auto& [forge, message] : forged) {
    bad = three;
    forge(bad[1].report.shard);
    EXPECT_THAT(message_of(bad), ::testing::HasSubstr(message));
  }
  bad = three;
  bad[0].report.shard["samples_per_case"] = report::kMaxSamplesPerRun + 1;
  EXPECT_THAT(message_of(bad), ::testing::HasSubstr("shard0.json: shard.samples_per_case: 10001, not in [1, 10000]"));
  bad = three;
  bad[0].report.shard["count"] = kMaxShards + 1;
  EXPECT_THAT(message_of(bad), ::testing::HasSubstr("is not a shard index"));
}

TEST(Merge, MonteCarloRunsOfOneCaseMustAgreeAcrossShards) {
  const Suite s = parse_suite(monte_carlo_suite(), "test", registries());
  const std::vector<report::ShardInput> three = shards(s, quick(), 3);
  // Samples taken out of a shard's ok runs: not a case that failed before its samples.
  std::vector<report::ShardInput> bad = three;
  for (auto& run : bad[1].report.runs) {
    if (run.status == "ok") run.samples.reset();
  }
  EXPECT_THAT(message_of(bad), ::testing::HasSubstr("shard1.json: run "));
  EXPECT_THAT(message_of(bad), ::testing::HasSubstr("is ok but holds none of its samples"));
  // Another seed, or another uncertainty seed, for the same case in one shard.
  bad = three;
  for (auto& run : bad[1].report.runs) run.seed += 100;
  EXPECT_THAT(message_of(bad), ::testing::HasSubstr(": seed "));
  bad = three;
  for (auto& run : bad[1].report.runs) {
    if (run.samples) run.samples->seed += 1;
  }
  EXPECT_THAT(message_of(bad), ::testing::HasSubstr(": samples.seed "));
  // Steps that overflow the case's total when its shards' runs are added, or are negative.
  bad = three;
  for (auto& in : bad) {
    for (auto& run : in.report.runs) run.steps = std::numeric_limits<long long>::max();
  }
  EXPECT_THAT(message_of(bad), ::testing::HasSubstr("is negative or overflows the case's total"));
  bad = three;
  bad[0].report.runs[0].steps = -1;
  EXPECT_THAT(message_of(bad), ::testing::HasSubstr("shard0.json: run "));
}

}  // namespace
}  // namespace ctrlbench
