// Shards and their merge: a partition balanced by steps, and a merged report equal, bit for
// bit in metrics, to the report of one process; every malformed set of shards refused.
#include <algorithm>
#include <numeric>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bench/shard.hpp"
#include "core/config_error.hpp"
#include "reports/merge.hpp"
#include "test_controllers.hpp"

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

}  // namespace
}  // namespace ctrlbench
