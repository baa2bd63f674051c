#pragma once
/// @file
/// The report model and its JSON form (schema "ctrlbench-report", version 2: version 1 and
/// a run's Monte Carlo samples and the pairs between controllers, docs/report-schema.md).
/// Reports know this model, not the simulation that filled it.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/frequency_point.hpp"
#include "core/json_field.hpp"
#include "metrics/metric_table.hpp"
#include "results/monte_carlo.hpp"
#include "sim/timing.hpp"

namespace ctrlbench::report {

inline constexpr const char* kSchema = "ctrlbench-report";
inline constexpr int kSchemaVersion = 2;  ///< the version this ctrlbench writes
/// Every version this ctrlbench reads: a newer version goes here with what reads it. Version 1
/// is version 2 without samples and pairs.
inline constexpr std::array<int, 2> kKnownSchemaVersions{1, 2};

using Timing = ::ctrlbench::Timing;  ///< sim/timing.hpp: the one timing type

struct Run {
  std::string id;          ///< controller/plant/reference[/seed], labels where given
  std::string controller;  ///< registered names
  std::string plant;
  std::string reference;
  nlohmann::json params;   ///< {"controller": {...}, "plant": {...}, "reference": {...}}, resolved
  std::uint64_t seed = 0;
  double dt_s = 0;
  std::string status;      ///< ok | diverged | error | crashed | timeout
  std::string error;       ///< the message, for status error
  std::string integrator;  ///< the plant's, resolved
  std::map<std::string, double> metrics;  ///< absent: does not apply; NaN (null): no value
  std::optional<Timing> timing;
  std::vector<FrequencyPoint> frequency_response;  ///< of a stepped-sine reference; else empty
  long long steps = 0;
  double wall_s = 0;
  double diverged_at_s = 0;
  std::string cause;       ///< for status diverged: why ("controller output not finite", ...)
  /// What the controller worked out at reset (framework/configuration_record.hpp: an lti
  /// controller's discrete poles, zeros, stability, DC gain); null for most controllers.
  nlohmann::json controller_record;
  /// Monte Carlo: the samples (metrics above are then their means; trace, frequency response
  /// and timing are sample 0's). Absent for a run of the nominal plant alone.
  std::optional<SampleSet> samples;
};

struct Report {
  nlohmann::json context;  ///< date, host, cpu, cores, compiler, flags, build_type, version, git_sha
  nlohmann::json suite;    ///< as run
  std::vector<Run> runs;
  nlohmann::json shard;    ///< null, or which shard of which suite this is (bench/shard/shard.hpp)
  std::vector<PairVerdict> pairs;  ///< Monte Carlo: controllers against each other (results/monte_carlo.hpp)
};

nlohmann::json to_json(const Report& r);
nlohmann::json to_json(const Run& run);
nlohmann::json to_json(const Timing& t);
/// Throws std::runtime_error naming the member's path (core/json_field.hpp) for a member that
/// is missing or of the wrong kind.
Timing timing_from_json(const JsonField& j);
/// One run of a report's "runs"; throws as timing_from_json.
Run run_from_json(const JsonField& j);
/// Throws std::runtime_error naming `source` and the member's path for another schema, a
/// schema_version that is not an integer of kKnownSchemaVersions, a member that is missing or
/// of the wrong kind (also the context's and suite.as_run's members that other commands read),
/// `runs` that is not a list, or two runs with the same id.
Report from_json(const nlohmann::json& j, const std::string& source);

/// An id is controller/plant/reference[/seed] (labels carry no '/'): its parts.
std::vector<std::string> id_parts(const std::string& id);
/// The reference's label in a run's id.
std::string reference_label(const Run& run);
/// The id without the reference: what tells the rows of one reference apart.
std::string row_label(const Run& run);
/// A metric of `run` scaled and formatted as the metric table says, or `missing` where it
/// does not apply or has no value: the cells of the summary and of the HTML tables. A Monte
/// Carlo run's mean is followed by its BCa bootstrap 95 % interval as "[lo, hi]" (not
/// symmetric: a "±" would misstate it) and "n=K/N", the samples it stands on.
std::string format_metric(const Run& run, std::string_view key, const char* missing = "-");

/// "tsm_smdo/li2014/step_1um" → "tsm_smdo__li2014__step_1um": a file name. Characters other
/// than letters, digits, '-', '_' and '.' (not first) fold to '_'; where folding (or cutting a long id to
/// 160 bytes) could make two ids one name ("a b" and "a_b"), '~' and 12 hex digits of the id's
/// hash follow, so distinct ids keep distinct files.
std::string file_stem(const std::string& id);
/// The file names of a set of ids (a suite's trace files): each id folded as file_stem folds it,
/// and only where two ids of the set fold to one name do those get the '~' and hash suffix.
/// Distinct ids (of at most 160 bytes folded) keep distinct names.
std::vector<std::string> distinct_file_stems(const std::vector<std::string>& ids);

/// Writes `r` to a temporary file beside `path` and renames it over `path`: a failure leaves
/// either the old file or none, never half a report.
void write_atomically(const Report& r, const std::filesystem::path& path);
Report read_report(const std::filesystem::path& path);

}  // namespace ctrlbench::report
