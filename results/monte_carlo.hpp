#pragma once
/// @file
/// The Monte Carlo part of a report (schema version 2): a run's samples (one drawn plant and
/// noise sequence each), the distribution of each metric over them, and the paired verdicts
/// between controllers run on the same plants. Everything but the per-sample values is
/// computed from them by `summarize_samples`, so a merge of shards recomputes it bit for bit.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/json_field.hpp"
#include "core/stats/statistics.hpp"

namespace ctrlbench::report {

struct Run;
struct Report;

/// The most samples a run may have (a suite's uncertainty.samples is bounded by it). A report
/// reader refuses more: summarize_samples' bootstrap holds 2000 resample counts a sample
/// (80 MB at the bound), so an unbounded count in a report of a stranger's would exhaust memory.
inline constexpr std::size_t kMaxSamplesPerRun = 10000;

/// A run's Monte Carlo samples: sample i is the plant drawn for i with i's noise.
struct SampleSet {
  std::uint64_t seed = 0;                               ///< the suite's uncertainty.seed
  std::vector<std::string> status;                      ///< per sample: ok | diverged | error
  std::map<std::string, std::vector<double>> drawn;     ///< parameter → value per sample
  std::map<std::string, std::vector<double>> metrics;   ///< metric → value per sample (NaN: none)
  // Computed by summarize_samples from the above:
  std::map<std::string, stats::Summary> aggregates;     ///< over the ok samples with a value
  double failure_rate = 0;                              ///< share of samples not ok
};

/// Controller a against controller b on the same plant, reference and seed, sample by sample.
struct PairVerdict {
  std::string a, b;  ///< run ids
  std::map<std::string, stats::Paired> metrics;  ///< a − b per metric that has a better direction
};

/// A Monte Carlo run's status from its samples: ok if any sample is (failure_rate says how many
/// were not), else the first sample's.
std::string status_of_samples(const std::vector<std::string>& status);

/// `values` (one a sample of `s`) of the samples that ended ok with a finite value: what a
/// run's aggregates are over.
std::vector<double> ok_values(const SampleSet& s, const std::vector<double>& values);

/// The id without its controller ("/plant/reference[/seed]"): the runs that share it ran the
/// same plants and noise, and are paired.
std::string pair_group(const std::string& id);

/// Fills every run's aggregates, failure rate and `metrics` (the means over its ok samples,
/// plus failure_rate, so tables and compare read a Monte Carlo run like any other), and the
/// report's pairs: runs whose ids differ only in the controller, with as many samples.
void summarize_samples(Report& r);

nlohmann::json to_json(const SampleSet& s);
/// Throws std::runtime_error naming the key for arrays whose length is not the sample count,
/// and for a count beyond kMaxSamplesPerRun.
SampleSet samples_from_json(const JsonField& j);
nlohmann::json to_json(const PairVerdict& p);
PairVerdict pair_from_json(const JsonField& j);

}  // namespace ctrlbench::report
