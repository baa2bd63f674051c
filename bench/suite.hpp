#pragma once
/// @file
/// A suite: which controllers, plants and references to run against each other, at what
/// period, with what timing and budget. Read from JSON; every key is validated, and an error
/// names the file, the key and what was expected.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/builtins.hpp"
#include "bench/montecarlo/uncertainty.hpp"
#include "sim/timing.hpp"

namespace ctrlbench {

/// The most steps one case may have (minutes of simulation at a few ns a step).
inline constexpr long long kMaxStepsPerCase = 10'000'000'000LL;

/// One entry of `controllers`, `plants` or `references`.
struct ComponentSpec {
  std::string name;        ///< registered name
  nlohmann::json params = nlohmann::json::object();
  std::string label;       ///< shown in ids and tables; the name when empty
  nlohmann::json shortened = nlohmann::json::object();  ///< params applied unless --full
  const std::string& display() const { return label.empty() ? name : label; }
};

struct SuiteSim {
  double dt_s = 1e-8;
  double duration_s = 0.0;       ///< 0: each reference's own
  std::string integrator;        ///< empty: each plant's own setting
  int decimation = 0;            ///< 0: about 20 000 trace rows a case
  std::vector<std::uint64_t> seeds = {0};
};

struct Suite {
  std::string name;
  std::string source;  ///< the file it came from, or "built-in suite NAME"
  std::vector<ComponentSpec> controllers, plants, references;
  SuiteSim sim;
  TimingConfig timing;
  Budget budget;
  struct Triple {
    std::size_t controller, plant, reference;
  };
  std::vector<Triple> cases;  ///< explicit cases; empty: the cross product
  /// Monte Carlo over plant uncertainty: every case runs `samples` drawn plants (none: one
  /// run of the nominal plant, as before schema version 2).
  std::optional<Uncertainty> uncertainty;
  nlohmann::json as_given;    ///< the JSON as read, for the report
};

/// One case to run.
struct Case {
  std::string id;
  std::size_t controller, plant, reference;
  std::uint64_t seed;
  /// Monte Carlo: the samples this case runs, increasing (a shard's share of them, bench/shard/shard.hpp);
  /// empty: all of the suite's.
  std::vector<std::size_t> samples;
  /// The name of its trace file (run --traces) without ".csv": controller__plant__reference__seed,
  /// the seed always there, a '~' hash suffix only where two cases of the suite would share a
  /// name (report::distinct_file_stems, over every case of the suite, filtered or not).
  std::string trace_stem;
};

/// Parses and validates a suite; names are checked against `registries` (unknown names list
/// the known ones) and every component's params are validated. Throws ConfigError.
Suite parse_suite(const nlohmann::json& j, const std::string& source, const Registries& registries);
/// Reads `path` (malformed JSON: the line and column) and parses it.
Suite load_suite(const std::string& path, const Registries& registries);

/// The cases of `suite` whose id matches `filter` (POSIX extended regex, searched; empty: all).
/// Throws ConfigError for a bad regex or when nothing is left.
std::vector<Case> expand_cases(const Suite& suite, const std::string& filter);

/// The params a case gives a component: the entry's, with `shortened` applied unless `full`.
nlohmann::json effective_params(const ComponentSpec& spec, bool full);

}  // namespace ctrlbench
