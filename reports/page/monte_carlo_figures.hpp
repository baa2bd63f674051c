#pragma once
/// @file
/// What the page draws of one reference's Monte Carlo runs: per metric the distribution over
/// the samples of each run (its empirical CDF), the win-rate matrix of the controllers on the
/// same plants, and a metric against the drawn parameter that moves it most. The data is
/// computed here and tested; reports/page/monte_carlo_section.cpp only places it.

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "reports/page/figure.hpp"
#include "results/report.hpp"

namespace ctrlbench::report {

/// The empirical CDF of the finite `values`: distinct x ascending, y the share of values ≤ x
/// (so y rises strictly and ends at 1). Empty for no finite value.
struct Ecdf {
  std::vector<double> x, y;
};
Ecdf ecdf(std::span<const double> values);

/// The values of `metric` over the samples of `run` that ended ok and have one.
std::vector<double> ok_sample_values(const Run& run, const std::string& metric);

/// A figure of the ECDF of `metric` (scaled as its table column) of every Monte Carlo run,
/// drawn as steps, a curve per run titled by its row label; no series where no run has values.
Figure ecdf_figure(const std::vector<const Run*>& runs, const std::string& metric,
                   const std::function<std::string(const std::string&)>& colour_of);

/// The metric the matrix and the scatter show for a reference: scan_rmse_m where its runs
/// carry samples of it, else rmse_m.
std::string headline_metric(const std::vector<const Run*>& runs);

/// For the runs of one plant, reference and seed (ids equal but for the controller): win[i][j]
/// is the share of the samples of controllers i and j where i is better in `metric`, tie[i][j]
/// where they are equal, from the report's pairs; so win[i][j] + win[j][i] + tie[i][j] = 1.
/// NaN where i = j or no pair holds the metric.
struct WinMatrix {
  std::string group;                 ///< the id without its controller: "/plant/reference[/seed]"
  std::vector<std::string> labels;   ///< controller labels
  std::vector<std::vector<double>> win, tie;
};
/// One matrix per group of `runs` with at least two Monte Carlo runs, in order of appearance.
std::vector<WinMatrix> win_matrices(const Report& r, const std::vector<const Run*>& runs, const std::string& metric);

/// Spearman's rank correlation of x and y (average ranks for ties); NaN below 3 pairs or for
/// a constant side.
double spearman(std::span<const double> x, std::span<const double> y);

/// The drawn parameter with the largest mean |Spearman ρ| between it and `metric` over the
/// ok samples of each run, and every parameter's mean |ρ| (in name order). None when the runs
/// drew nothing or no correlation is defined.
struct Influence {
  std::string parameter;
  double mean_abs_rho = 0;
  std::vector<std::pair<std::string, double>> all;
};
std::optional<Influence> most_influential(const std::vector<const Run*>& runs, const std::string& metric);

/// `metric` of each sample against `parameter`'s drawn value, a point series per run.
Figure influence_figure(const std::vector<const Run*>& runs, const std::string& metric, const std::string& parameter,
                        const std::function<std::string(const std::string&)>& colour_of);

}  // namespace ctrlbench::report
