#include "bench/shard/shard_block.hpp"

#include "bench/shard/shard.hpp"
#include "core/config_error.hpp"
#include "results/monte_carlo.hpp"

namespace ctrlbench::report {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& why) { throw ConfigError(source + ": " + why); }

// `value` as a count or index: a JSON integer of at least 0. nlohmann converts -1 to a
// std::size_t without a word (18446744073709551615); the value is refused as written instead.
std::size_t unsigned_value(const nlohmann::json& value, const std::string& field, const std::string& source) {
  if (!value.is_number_unsigned()) fail(source, field + ": expected an integer of at least 0, got " + value.dump());
  return value.get<std::size_t>();
}

std::size_t unsigned_field(const nlohmann::json& j, const char* key, const std::string& source) {
  if (!j.contains(key)) fail(source, std::string("shard.") + key + ": missing from the \"shard\" block");
  return unsigned_value(j.at(key), std::string("shard.") + key, source);
}

void check_bounds(const ShardBlock& b, const std::string& source) {
  if (b.count == 0 || b.count > kMaxShards || b.index >= b.count) {
    fail(source, "shard " + std::to_string(b.index) + "/" + std::to_string(b.count) +
                     " is not a shard index (0 <= index < count <= " + std::to_string(kMaxShards) + ")");
  }
  if (b.samples_per_case == 0 || b.samples_per_case > kMaxSamplesPerRun) {
    fail(source, "shard.samples_per_case: " + std::to_string(b.samples_per_case) + ", not in [1, " +
                     std::to_string(kMaxSamplesPerRun) + "]");
  }
  if (b.total_items % b.samples_per_case != 0) {
    fail(source, std::to_string(b.total_items) + " items are not whole cases of " + std::to_string(b.samples_per_case) +
                     " samples");
  }
}

// Items increase, each an item of the suite: one run per case, its samples in order.
void check_items(const ShardBlock& b, std::size_t runs, const std::string& source) {
  std::size_t cases = 0;
  for (std::size_t n = 0; n < b.items.size(); ++n) {
    if (b.items[n] >= b.total_items) {
      fail(source, "shard.items[" + std::to_string(n) + "]: " + std::to_string(b.items[n]) + ", not below total_items " +
                       std::to_string(b.total_items));
    }
    if (n > 0 && b.items[n] <= b.items[n - 1]) fail(source, "the shard's items are not increasing");
    cases += n == 0 || b.items[n] / b.samples_per_case != b.items[n - 1] / b.samples_per_case;
  }
  if (cases != runs) {
    fail(source, "items of " + std::to_string(cases) + " cases in the shard block but " + std::to_string(runs) + " runs");
  }
}

}  // namespace

ShardBlock read_shard_block(const nlohmann::json& j, std::size_t runs, const std::string& source) {
  if (!j.is_object()) fail(source, "not a shard report (no \"shard\" block: written by ctrlbench run --shard I/N?)");
  ShardBlock b;
  b.index = unsigned_field(j, "index", source);
  b.count = unsigned_field(j, "count", source);
  b.total_items = unsigned_field(j, "total_items", source);
  b.samples_per_case = unsigned_field(j, "samples_per_case", source);
  check_bounds(b, source);
  if (!j.contains("items") || !j.at("items").is_array()) fail(source, "shard.items: expected a list of item indices");
  const nlohmann::json& items = j.at("items");
  b.items.reserve(items.size());
  for (std::size_t n = 0; n < items.size(); ++n) {
    b.items.push_back(unsigned_value(items[n], "shard.items[" + std::to_string(n) + "]", source));
  }
  check_items(b, runs, source);
  if (!j.contains("suite_sha256") || !j.at("suite_sha256").is_string()) {
    fail(source, "shard.suite_sha256: expected a string");
  }
  b.suite_sha256 = j.at("suite_sha256").get<std::string>();
  if (!j.contains("build")) fail(source, "shard.build: missing from the \"shard\" block");
  b.build = j.at("build");
  return b;
}

}  // namespace ctrlbench::report
