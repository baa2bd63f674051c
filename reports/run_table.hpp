#pragma once
/// @file
/// What a table of runs shows, one choice for the terminal summary and the HTML page: the
/// metric columns of one reference's runs, the budget verdict, a run's parameters, and the
/// run that stands for each controller where a figure or a list shows it once.

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "results/report.hpp"

namespace ctrlbench::report {

/// The metric columns for `runs` (one reference's): a fixed order (settling, overshoot,
/// errors, steady state, the control signal's size, chattering and saturation, then the
/// scenario metrics), each column only where a run of them carries the metric, so a step
/// table shows settling and a staircase its stairs, and no table a column of dashes. Where the
/// runs carry a step's error after its rise, it replaces max |e| (the step's own height).
std::vector<std::string_view> metric_columns(const std::vector<const Run*>& runs);

/// "meets" or "misses" for a run that ended ok and was timed; `none` otherwise. A diverged
/// run's controller was timed on the inputs of a failed run: that says nothing of the budget.
std::string budget_verdict(const Run& run, const char* none = "-");

/// The controller's resolved parameters as "name=value, ..." (numbers to 6 significant digits).
std::string controller_params_text(const Run& run);

/// Each controller's first run for which `keep` holds (every run when `keep` is empty), in the
/// order the controllers first appear, with the controller's label (the id's first part).
using RunPerController = std::vector<std::pair<std::string, const Run*>>;
RunPerController first_run_per_controller(const std::vector<const Run*>& runs,
                                          const std::function<bool(const Run&)>& keep = {});
RunPerController first_run_per_controller(const std::vector<Run>& runs,
                                          const std::function<bool(const Run&)>& keep = {});

}  // namespace ctrlbench::report
