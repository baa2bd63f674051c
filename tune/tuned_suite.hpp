#pragma once
/// @file
/// The tuned suite: the input as given, each tuned controller entry's params overwritten by
/// what the tuner found (a feasible point only: an infeasible tuning keeps the entry's own),
/// a `tuning` record beside them, the held-out seeds as sim.seeds, and the training seeds
/// written out in the tuning block, so that tuning the output again trains on the same cases.

#include <nlohmann/json.hpp>

#include "tune/tune_suite.hpp"

namespace ctrlbench::tune {

/// The record of one controller's tuning (docs/tuning.md): algorithm, stages, seed, budget,
/// evaluations, training cases, threads and wall time, the start's and the result's cost and
/// constraint values, and the best-so-far curve as [evaluation, cost] pairs.
nlohmann::json tuning_record(const TuningBlock& block, const ControllerOutcome& outcome, unsigned threads);

nlohmann::json tuned_suite_json(const Suite& suite, const TuningBlock& block,
                                const std::vector<ControllerOutcome>& outcomes, unsigned threads);

}  // namespace ctrlbench::tune
