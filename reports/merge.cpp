#include "reports/merge.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "core/config_error.hpp"

namespace ctrlbench::report {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& why) { throw ConfigError(source + ": " + why); }

// The shard block of `in`, checked for shape; the index and count as numbers.
struct Block {
  std::size_t index = 0, count = 0, total_items = 0;
  std::vector<std::size_t> items;
  std::string suite_sha256;
  nlohmann::json build;
};

Block read_block(const ShardInput& in) {
  const nlohmann::json& j = in.report.shard;
  if (!j.is_object()) fail(in.source, "not a shard report (no \"shard\" block: written by ctrlbench run --shard I/N?)");
  Block b;
  try {
    b.index = j.at("index").get<std::size_t>();
    b.count = j.at("count").get<std::size_t>();
    b.total_items = j.at("total_items").get<std::size_t>();
    b.items = j.at("items").get<std::vector<std::size_t>>();
    b.suite_sha256 = j.at("suite_sha256").get<std::string>();
    b.build = j.at("build");
  } catch (const nlohmann::json::exception& e) {
    fail(in.source, std::string("malformed \"shard\" block: ") + e.what());
  }
  if (b.count == 0 || b.index >= b.count) {
    fail(in.source, "shard " + std::to_string(b.index) + "/" + std::to_string(b.count) + " is not a shard index");
  }
  if (b.items.size() != in.report.runs.size()) {
    fail(in.source, std::to_string(b.items.size()) + " items in the shard block but " +
                        std::to_string(in.report.runs.size()) + " runs");
  }
  return b;
}

std::string name(const Block& b) { return std::to_string(b.index) + "/" + std::to_string(b.count); }

}  // namespace

Report merge_shards(const std::vector<ShardInput>& shards) {
  if (shards.empty()) throw ConfigError("merge: no shard reports given");
  std::vector<Block> blocks;
  for (const auto& in : shards) blocks.push_back(read_block(in));

  const Block& first = blocks.front();
  const std::string& first_source = shards.front().source;
  std::map<std::size_t, std::size_t> by_index;  // shard index → position in `shards`
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const Block& b = blocks[k];
    const std::string& source = shards[k].source;
    if (b.suite_sha256 != first.suite_sha256) {
      fail(source, "foreign shard: suite sha256 " + b.suite_sha256 + ", but " + first_source + " has " +
                       first.suite_sha256 + " (another suite, --full or --filter)");
    }
    if (b.build != first.build) {
      fail(source, "foreign shard: built as " + b.build.dump() + ", but " + first_source + " by " + first.build.dump());
    }
    if (b.count != first.count || b.total_items != first.total_items) {
      fail(source, "foreign shard: shard " + name(b) + " of " + std::to_string(b.total_items) + " items, but " +
                       first_source + " is " + name(first) + " of " + std::to_string(first.total_items));
    }
    if (const auto [at, fresh] = by_index.emplace(b.index, k); !fresh) {
      fail(source, "duplicate shard " + name(b) + " (also " + shards[at->second].source + ")");
    }
  }
  std::string missing;
  for (std::size_t i = 0; i < first.count; ++i) {
    if (!by_index.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(first.count);
  }
  if (!missing.empty()) throw ConfigError("merge: missing shard" + std::string(missing.find(',') == std::string::npos ? " " : "s ") + missing);

  // Every item exactly once, then the runs in the suite's order.
  std::vector<const Run*> runs(first.total_items, nullptr);
  std::set<std::string> hosts;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    for (std::size_t n = 0; n < blocks[k].items.size(); ++n) {
      const std::size_t item = blocks[k].items[n];
      if (item >= runs.size() || runs[item]) {
        fail(shards[k].source, "item " + std::to_string(item) + " is not an item of this suite's partition, or is in two shards");
      }
      runs[item] = &shards[k].report.runs[n];
    }
    hosts.insert(shards[k].report.context.value("host", std::string("unknown")));
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i]) throw ConfigError("merge: item " + std::to_string(i) + " is in no shard");
  }

  Report out;
  out.context = shards[by_index.at(0)].report.context;
  out.context["hosts"] = hosts;
  out.context["merged_shards"] = first.count;
  // The calibration kernel normalises timing by the speed of the machine: one host, one value.
  if (hosts.size() > 1) out.context.erase("calibration_kernel_ns");
  out.suite = shards[by_index.at(0)].report.suite;
  if (out.suite.contains("as_run")) {
    out.suite["as_run"]["cases"] = first.total_items;
    out.suite["as_run"]["shards"] = first.count;
    out.suite["as_run"]["suite_sha256"] = first.suite_sha256;
    out.suite["as_run"].erase("threads");
  }
  for (const Run* run : runs) out.runs.push_back(*run);
  // Pairs span shards (a shard pairs only its own runs): recomputed from the samples, with
  // every aggregate, as one process computes them.
  summarize_samples(out);
  return out;
}

void merge_shard_files(const std::vector<std::string>& paths, const std::string& output, std::ostream& os) {
  std::vector<ShardInput> in;
  for (const auto& path : paths) {
    try {
      in.push_back({path, read_report(path)});
    } catch (const ConfigError&) {
      throw;
    } catch (const std::runtime_error& e) {  // unreadable or not a report: bad input, like a bad shard
      throw ConfigError(e.what());
    }
  }
  const Report r = merge_shards(in);
  write_atomically(r, output);
  os << "merged " << in.size() << " shards, " << r.runs.size() << " runs: " << output << "\n";
}

}  // namespace ctrlbench::report
