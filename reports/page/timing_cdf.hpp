#pragma once
/// @file
/// The per-step timing figure of the page: each controller's cumulative distribution, drawn
/// from the report's histogram of every timed step, on an axis that ends at a stated
/// quantile so that one interrupt of 10 ms does not squeeze the distribution into a corner;
/// the steps beyond the axis are counted in the caption, not dropped in silence.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "reports/page/figure.hpp"
#include "results/report.hpp"

namespace ctrlbench::report {

/// One timed run per controller: (controller label, its run).
using TimedRuns = std::vector<std::pair<std::string, const Run*>>;

/// Where the axis ends, ns: the largest p99.9 of `timed` rounded up to its histogram bin,
/// and at least far enough to show the budget.
double timing_axis_end_ns(const TimedRuns& timed, double budget_ns);

/// Steps of `t` slower than `end_ns`: from the histogram, bins entirely beyond the end (a
/// report without a histogram: 0, its quantile points are all drawn).
std::uint64_t steps_beyond(const Timing& t, double end_ns);

Figure timing_cdf(const TimedRuns& timed, const std::function<std::string(const std::string&)>& colour_of,
                  double budget_ns);
std::string timing_cdf_caption(const TimedRuns& timed, double budget_ns);

}  // namespace ctrlbench::report
