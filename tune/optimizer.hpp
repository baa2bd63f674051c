#pragma once
/// @file
/// The NLopt driver: on the unit cube of a SearchSpace, a global stage (ISRES by default) and
/// then a local one (COBYLA) from the best point found, the constraints given to NLopt as
/// inequality constraints (g ≤ 0), never folded into the cost. The run makes exactly
/// `budget` evaluations of the objective: points NLopt asks for twice are answered from
/// memory and not counted, a stage that stops early hands its remaining evaluations to a
/// restart of the last stage from the best point (a local stage with half the previous first
/// step, so that it asks for new points), and the budget's last evaluation ends the run; a run
/// that still falls short says why in OptimizerResult::shortfall. NLopt's random numbers are
/// seeded from the run's seed before every stochastic stage.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tune/evaluator.hpp"

namespace ctrlbench::tune {

struct Point {
  std::vector<double> z;  ///< coordinates in [0, 1]
  Evaluation eval;
  long long evaluation = 0;  ///< 1-based index of the evaluation that found it
};

struct StageRecord {
  std::string algorithm;  ///< "GN_ISRES"
  long long evaluations = 0;
  std::string result;     ///< why NLopt stopped: "budget", "roundoff limited", "xtol reached", ...
};

struct OptimizerResult {
  Point initial;                     ///< the start, evaluated first
  std::optional<Point> best;         ///< the feasible point of least cost, if any was found
  Point least_violating;             ///< of least Evaluation::violation(), first found on ties
  long long evaluations = 0;
  /// (evaluation, best feasible cost) each time the best feasible cost fell.
  std::vector<std::pair<long long, double>> curve;
  std::vector<StageRecord> stages;
  /// Empty when `evaluations` is the budget; else why the run made fewer.
  std::string shortfall;
  /// The least and the greatest cost of the feasible evaluations, and how many there were:
  /// with two or more, equal costs mean the cost cannot tell candidates apart. (Infeasible
  /// ones are left out: a failed case costs kUnmeasuredCost, which says nothing of the cost.)
  double lowest_cost = 0.0, highest_cost = 0.0;
  long long feasible_evaluations = 0;
  /// Evaluations made before the last stage began (0 for a one-stage algorithm): the
  /// convergence window is a share of what came after (convergence.hpp).
  long long final_stage_begin = 0;
};

using Objective = std::function<Evaluation(const std::vector<double>& z)>;
/// Called after every evaluation; `improved` when it is the new best (or, while nothing is
/// feasible, the new least violating).
using OnEvaluation = std::function<void(const Point& point, bool improved, const OptimizerResult& so_far)>;

/// Minimises `objective` over [0, 1]^dimension from `start` with the block's algorithm and
/// budget; `seed` seeds the stochastic stages (the block's seed, or a start's: multi_start.hpp).
/// Exceptions the objective throws end the run and propagate.
OptimizerResult optimize(const std::vector<double>& start, const TuningBlock& block, std::uint64_t seed,
                         const Objective& objective, const OnEvaluation& on_evaluation = {});

}  // namespace ctrlbench::tune
