#pragma once
/// @file
/// What the page shows of a tuned suite (ctrlbench tune): from each controller entry's
/// `tuning` record, the best feasible training cost against evaluations (one curve per
/// controller, a step at each improvement), and a row per controller of the tuned gains
/// beside the ones the tuning started from. A suite without records gives nothing.

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/page/figure.hpp"

namespace ctrlbench::report {

struct TunedRow {
  std::string controller;          ///< label
  std::string params, start_params;  ///< "k0 = 3706, k1 = 1698" (the tuned parameters only)
  double cost = 0.0, start_cost = 0.0;  ///< training cost; NaN: none feasible / not recorded
  bool feasible = false, start_feasible = false;
  long long evaluations = 0, budget = 0;
  double wall_s = 0.0;
  std::size_t starts = 1;   ///< independent optimizer runs (records before multi-start: 1)
  double spread = NAN;      ///< of the starts' best costs; NaN: fewer than two feasible
  bool converged = false;   ///< the kept start, by the rule of tune/convergence.hpp
  bool convergence_recorded = false;  ///< false for records written before the rule
  bool cost_flat = false;   ///< every candidate cost the same: nothing was tuned
  std::string range_binds;  ///< "kp, kd": tuned values on an edge of their range
};

/// One row per controller entry with a `tuning` record, in the suite's order. A field of the
/// wrong type (a hand-edited record) reads as absent: the page never fails on a record.
std::vector<TunedRow> tuned_rows(const nlohmann::json& suite);

/// The convergence figure (log cost), no series when no entry has a record.
Figure convergence_figure(const nlohmann::json& suite, const std::function<std::string(const std::string&)>& colour_of);

}  // namespace ctrlbench::report
