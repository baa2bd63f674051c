#pragma once
/// @file
/// The one description of every metric a report can carry: its unit, which way is better, the
/// tolerance compare allows before a change counts, and how the summary and the HTML tables
/// show it. The metrics code, the compare policy, the summary and the page all read this
/// table; a test checks every metric the metrics code writes is in it, so a new metric is
/// added here first (metrics/metric_table.cpp) or compare refuses it.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ctrlbench::report {

/// Which way a metric is better. `two_sided`: any change beyond tolerance is a regression (a
/// count that must not move); `informational`: listed when it changes, never a regression
/// (where the largest error fell, judged through the error itself).
enum class Direction { lower, higher, abs_lower, two_sided, informational, ignore };

/// Where a metric's value comes from: a run's accumulator (metrics/metrics.hpp), or the summary
/// of a Monte Carlo run's samples (results/monte_carlo.hpp).
enum class Origin { accumulator, samples };

/// What a metric's missing value (null: the sample ran ok but the metric has no value) means
/// when two samples are compared. `worst`: the event never happened and that is worse than
/// any value (a step that never settles loses to one that settles, however late);
/// `undefined`: nothing to rank (a hold's noise with no hold rows, a bandwidth with no −3 dB
/// crossing below the grid's top), the pair is left out.
enum class Missing { undefined, worst };

struct MetricInfo {
  std::string_view name;         ///< JSON key; carries its unit
  std::string_view unit;         ///< SI unit, "1" for a ratio or a count
  Direction direction;
  double rel_tol;                ///< compare: |new − base| ≤ max(abs_tol, rel_tol·|base|) is no change
  double abs_tol;
  const char* header;            ///< column heading in the summary and HTML tables
  double scale;                  ///< value × scale is what the tables show (m → nm: 1e9)
  const char* format;            ///< printf format of the scaled value
  std::string_view description;  ///< one line for --help and docs/suites.md
  Origin origin;
  Missing missing;               ///< what a null means in a comparison
};

/// Every metric, in the order docs/suites.md lists them.
std::span<const MetricInfo> metric_table();
/// The entry for `name`, or nullptr when the table does not know it.
const MetricInfo* find_metric(std::string_view name);
/// The entry for `name`; throws std::logic_error naming it when the table does not know it
/// (a metric written by the code but not described here is a programming error).
const MetricInfo& metric(std::string_view name);

/// The names of the metrics a run's accumulator can write, sorted: the names a user may give a
/// tuning cost or constraint, checked before anything runs. tests/metrics/metric_names_test.cpp
/// keeps them equal to what the metrics produce for the built-in references.
const std::vector<std::string>& metric_names();
/// True when `name` is in metric_names().
bool is_metric_name(const std::string& name);

std::string_view to_string(Direction d);
/// "lower", "higher", "abs_lower", "two_sided", "informational", "ignore"; false otherwise.
bool parse_direction(std::string_view text, Direction& out);

}  // namespace ctrlbench::report
