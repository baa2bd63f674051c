// ctrlbench run --shard / --list-shards and ctrlbench merge as a user runs them: exit codes,
// the messages that name the offending shard, and no report written on error.

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/ctrlbench_command.hpp"
#include "../common/scratch_dir.hpp"

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

using ctrlbench::testing::run_ctrlbench;

class ShardCli : public ::testing::Test {
 protected:
  void SetUp() override { suite_ = suite("small", 1e-4); }
  // Two references, one ten times longer than the other, and two seeds: 8 items.
  std::string suite(const std::string& name, double long_s) {
    const std::string p = scratch_.file(name + ".json");
    std::ofstream(p) << R"({"name": ")" << name << R"(", "controllers": ["pid", "bl_smc"], "plants": ["li2014"],
      "references": [{"name": "step_1um", "params": {"duration_s": 1e-5}},
                     {"name": "step_2um", "params": {"duration_s": )" << long_s << R"(}}],
      "sim": {"dt_s": 1e-7, "seeds": [1, 2]}})";
    return p;
  }
  std::string path(const std::string& name) const { return scratch_.file(name); }
  // Runs shard i/n of `suite` into dir/NAMEi.json.
  std::string shard(const std::string& suite, int i, int n, const std::string& name = "s") {
    const std::string out = path(name + std::to_string(i) + ".json");
    const auto r = run_ctrlbench("run " + suite + " --no-timing --shard " + std::to_string(i) + "/" + std::to_string(n) + " -o " + out);
    EXPECT_EQ(r.code, 0) << r.output;
    return out;
  }
  ctrlbench::testing::ScratchDir scratch_{"shard_cli"};
  std::string suite_;
};

TEST_F(ShardCli, ListShardsGivesStepsPerShard) {
  const auto r = run_ctrlbench("run " + suite_ + " --list-shards 3");
  EXPECT_EQ(r.code, 0) << r.output;
  // 4 items of 100 steps and 4 of 1000: 4400 steps; the long ones spread first.
  EXPECT_THAT(r.output, HasSubstr("8 items, 4400 steps, 3 shards"));
  EXPECT_THAT(r.output, HasSubstr("balance: max/min steps"));
  EXPECT_THAT(r.output, HasSubstr("2/3"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("simulating")));  // it plans, it runs nothing
}

TEST_F(ShardCli, BadShardSpecsExitWith2) {
  for (const char* spec : {"2/2", "1/0", "x/2", "1"}) {
    const auto r = run_ctrlbench("run " + suite_ + " --no-timing --shard " + spec + " -o " + path("bad.json"));
    EXPECT_EQ(r.code, 2) << spec << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("--shard")) << spec;
    EXPECT_FALSE(fs::exists(path("bad.json")));
  }
}

TEST_F(ShardCli, MergeWritesTheSingleProcessRunsAndRefusesBadSets) {
  const std::string s0 = shard(suite_, 0, 2), s1 = shard(suite_, 1, 2);
  const auto ok = run_ctrlbench("merge " + s1 + " " + s0 + " -o " + path("merged.json"));
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_THAT(ok.output, HasSubstr("merged 2 shards, 8 runs"));

  const std::string other = shard(suite("other", 2e-4), 1, 2, "o");
  const std::pair<std::string, std::string> bad[] = {
      {s0, "missing shard 1/2"},
      {s0 + " " + s1 + " " + s0, "s0.json: duplicate shard 0/2"},
      {s0 + " " + other, "o1.json: foreign shard: suite sha256"},
      {s0 + " " + path("nothing.json"), "nothing.json"},
  };
  for (const auto& [args, message] : bad) {
    const auto r = run_ctrlbench("merge " + args + " -o " + path("bad.json"));
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(message));
    EXPECT_FALSE(fs::exists(path("bad.json"))) << args;
  }
}

}  // namespace
