#pragma once
/// @file
/// The "shard" block of a shard report (written by run_shard, bench/shard/shard.hpp), read for
/// `ctrlbench merge` and checked once, as it is read: a block is what the merge sizes its work
/// and trusts its runs by, and a shard report may come from anywhere.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench::report {

struct ShardBlock {
  std::size_t index = 0, count = 0, total_items = 0, samples_per_case = 1;
  std::vector<std::size_t> items;  ///< increasing, each below total_items
  std::string suite_sha256;
  nlohmann::json build;
};

/// Reads the block `j` of a shard report with `runs` runs from `source`. Throws ConfigError
/// naming `source`, the field and its value as given unless: index, count, total_items,
/// samples_per_case and every item are non-negative integers; index < count ≤ kMaxShards;
/// 1 ≤ samples_per_case ≤ kMaxSamplesPerRun and total_items is whole cases of them; the items
/// increase, each below total_items, and are items of as many cases as the report has runs.
ShardBlock read_shard_block(const nlohmann::json& j, std::size_t runs, const std::string& source);

}  // namespace ctrlbench::report
