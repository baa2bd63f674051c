#pragma once
/// @file
/// Merging shard reports (`ctrlbench run --shard I/N`, bench/shard/shard.hpp) into the report one
/// process would have written: the runs in the suite's order, their metrics as the shards
/// computed them (bit for bit: a double survives its JSON round trip), Monte Carlo aggregates
/// and pairs recomputed from the samples as one process computes them. Timing stays as
/// measured where each shard ran; each run's timing names its host.

#include <ostream>
#include <string>
#include <vector>

#include "results/report.hpp"

namespace ctrlbench::report {

/// A shard report and the file it came from (named in errors).
struct ShardInput {
  std::string source;
  Report report;
};

/// Checks that `shards` are shards 0..N−1 of one suite (same suite SHA-256 and count) from
/// one build, each exactly once, whose items cover the suite's work items once each, and
/// returns the merged report. Throws ConfigError naming the offending file (a report that is
/// not a shard, a foreign or duplicate shard) or the missing shards.
Report merge_shards(const std::vector<ShardInput>& shards);

/// `ctrlbench merge`: reads the shard reports at `paths`, merges them and writes `output`
/// atomically; prints one line to `os`. Any unreadable, missing, duplicate or foreign shard
/// is a ConfigError before anything is written.
void merge_shard_files(const std::vector<std::string>& paths, const std::string& output, std::ostream& os);

}  // namespace ctrlbench::report
