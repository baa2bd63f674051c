#pragma once
/// @file
/// docs/reproduction.md from a report of the `reproduction` suite: the paper's Tables 3 and 4
/// beside ctrlbench's numbers for li2014 and li2014_literal, and an account of every
/// difference.

#include <ostream>

#include "results/report.hpp"

namespace ctrlbench::report {

/// Throws std::runtime_error when the report lacks the tsm_smdo runs the tables need.
void write_reproduction(std::ostream& os, const Report& r, const std::string& report_path);

}  // namespace ctrlbench::report
