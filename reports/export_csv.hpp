#pragma once
/// @file
/// A report as one tidy table for pandas, R or a spreadsheet: one row per run and Monte Carlo
/// sample (a run of the nominal plant alone is one row, its sample empty), columns for the
/// ids, every drawn parameter and every metric of the report. RFC 4180 quoting; a value with
/// no number (NaN) is an empty cell; numbers with 17 significant digits, so reading the file
/// back gives the report's doubles bit for bit.

#include <ostream>

#include "results/report.hpp"

namespace ctrlbench::report {

/// Columns: id, controller, plant, reference, seed, sample, status, then `drawn.NAME` for
/// every drawn parameter and every metric name, each set in name order.
void write_csv(std::ostream& os, const Report& r);

}  // namespace ctrlbench::report
