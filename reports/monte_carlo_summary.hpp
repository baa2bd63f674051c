#pragma once
/// @file
/// The terminal's verdict of a Monte Carlo run: per plant and reference (and seed), the
/// controllers ranked by each key metric's median over the samples, with the median's interval
/// and the samples it stands on, then the win-rate matrix of the headline metric from the
/// report's pairs. What the page shows as figures, in text a terminal keeps.

#include <ostream>
#include <string_view>
#include <vector>

#include "results/report.hpp"

namespace ctrlbench::report {

/// The metrics a ranking is printed for, where the runs carry them: the accuracy of a step
/// (settling, overshoot, the error after the rise), of a scan and of a hold, the bandwidth,
/// and the RMSE where no scan RMS is measured.
std::vector<std::string_view> ranking_metrics(const std::vector<const Run*>& runs);

/// Nothing for a report without Monte Carlo runs.
void write_monte_carlo_summary(std::ostream& os, const Report& r);

}  // namespace ctrlbench::report
