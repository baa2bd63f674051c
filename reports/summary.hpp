#pragma once
/// @file
/// The run's summary on stdout, in the style of the paper's Tables 3 and 4: per reference, a
/// row per run with settling, overshoot, RMSE, max error and p50/p99 step time, in ms, %, nm.

#include <ostream>

#include "reports/report.hpp"

namespace ctrlbench::report {

void write_summary(std::ostream& os, const Report& r);

}  // namespace ctrlbench::report
