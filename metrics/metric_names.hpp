#pragma once
/// @file
/// The name of every metric a run can have (metrics/metrics.hpp), for checks of names a user
/// writes (a tuning cost, a constraint) before anything runs. tests/metrics/metric_names_test.cpp
/// keeps the list equal to what the metrics produce for the built-in references.

#include <string>
#include <vector>

namespace ctrlbench {

/// Sorted.
const std::vector<std::string>& metric_names();

/// True when `name` is in metric_names().
bool is_metric_name(const std::string& name);

}  // namespace ctrlbench
