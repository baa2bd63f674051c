#pragma once
/// @file
/// A report as one tidy (long) table for pandas, R or a spreadsheet: one row per run, Monte
/// Carlo sample and metric, so that `df.groupby(["controller_label", "metric"])` or a pivot on
/// `metric` needs no reshaping. A run of the nominal plant alone has no sample (the cell is
/// empty); a run or sample without any metric (one that failed first) keeps one row with an
/// empty metric, so none goes missing. RFC 4180 quoting; a value with no number (NaN) is an
/// empty cell; numbers with 17 significant digits, so reading the file back gives the report's
/// doubles bit for bit.

#include <ostream>

#include "results/report.hpp"

namespace ctrlbench::report {

/// Columns: id; controller_label, controller, plant_label, plant, reference_label, reference
/// (the labels of the id beside the registered names); seed, sample, status; `drawn.NAME` for
/// every drawn parameter of the report, in name order (empty for a run of the nominal plant);
/// then metric, unit (the metric table's SI unit) and value.
void write_csv(std::ostream& os, const Report& r);

}  // namespace ctrlbench::report
