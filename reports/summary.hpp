#pragma once
/// @file
/// The run's summary on stdout, in the style of the paper's Tables 3 and 4: per reference, a
/// row per run with the metrics that reference has (reports/run_table.hpp: settling,
/// overshoot, errors, the control signal) and p50/p99.9 step time, in ms, %, nm, V; then each
/// controller's parameters.

#include <ostream>

#include "results/report.hpp"

namespace ctrlbench::report {

void write_summary(std::ostream& os, const Report& r);

}  // namespace ctrlbench::report
