// libFuzzer target: the shard reports `ctrlbench merge` reads (bench/shard/merge.hpp). The input
// is a JSON list of shard reports, each read as read_report reads a file, then merged: the
// shard blocks, the partition they claim, each case's runs across shards, the Monte Carlo
// samples joined and summarised again. A refusal is a std::runtime_error (a ConfigError,
// exit 2 at the command line); a merge that succeeded must write a report that reads back
// to the same JSON; any crash or undefined behaviour is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/shard/merge.hpp"
#include "core/json_file.hpp"
#include "results/report.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace rep = ctrlbench::report;
  const std::string text(reinterpret_cast<const char*>(data), size);
  rep::Report merged;
  try {
    const nlohmann::json list = ctrlbench::parse_json_text(text, "fuzz.json", ctrlbench::kReportJsonLimits);
    if (!list.is_array() || list.size() > 8) return 0;
    std::vector<rep::ShardInput> shards;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string source = "shard" + std::to_string(k) + ".json";
      shards.push_back({source, rep::from_json(list[k], source)});
    }
    merged = rep::merge_shards(shards);
  } catch (const std::runtime_error&) {
    return 0;
  }
  const nlohmann::json out = rep::to_json(merged);
  const rep::Report back = rep::from_json(nlohmann::json::parse(out.dump()), "merged.json");
  if (rep::to_json(back) != out) std::abort();
  return 0;
}
