#pragma once
/// @file
/// A suite's `tuning` block and its controllers' `tune` entries, read and validated once:
/// what every controller is tuned on (training cases), for what (a cost, constraints), by
/// which algorithm with which seed and budget, and what is kept back (held-out seeds).
/// Every error is a ConfigError naming the source and the field, e.g.
/// "suite.json: controllers[0].tune.kp: min = 5 >= max = 1".

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/suite.hpp"
#include "framework/params.hpp"

namespace ctrlbench::tune {

/// One term of the cost: weight · metric / scale, averaged over the training cases that have
/// the metric.
struct CostTerm {
  std::string metric;
  double weight = 1.0;
  bool scale_by_reference = false;  ///< divide by the case's reference range (peak to peak, m)
  double scale = 1.0;               ///< otherwise divide by this
};

/// metric ≤ bound (`upper`) or metric ≥ bound, on the share `quantile` of the training cases
/// that have the metric: 1 (the default) on every one, the worst; 0.9 on nine in ten (for an
/// upper bound the p90 of the metric, for a lower bound its p10).
struct Constraint {
  std::string metric;
  bool upper = true;
  double bound = 0.0;
  double quantile = 1.0;
  /// "overshoot_pct <= 5"
  std::string name() const;
};

/// One NLopt algorithm of the run, in order: a global search, then (optionally) a local one
/// from the best point found.
struct Stage {
  std::string name;  ///< NLopt's name without the prefix: "GN_ISRES", "LN_COBYLA"
  bool global = true;
};

/// One tuned parameter and its search interval.
struct Axis {
  std::string name;
  double min = 0.0, max = 0.0;
  TuneScale scale = TuneScale::linear;
};

/// The controllers' entries that carry "tune", with their axes.
struct TunedController {
  std::size_t index = 0;  ///< in Suite::controllers
  std::vector<Axis> axes;
};

struct TuningBlock {
  std::vector<CostTerm> cost;
  std::vector<Constraint> constraints;  ///< besides "status": "ok", which always holds
  long long budget = 400;               ///< training-set evaluations per start of a controller
  /// Independent optimizer runs per controller, each with the whole budget (multi_start.hpp);
  /// one when the budget is 1, whose only candidate is the entry's own values (more, given, is an error).
  std::size_t starts = 3;
  std::string algorithm = "isres+cobyla";
  std::vector<Stage> stages;
  std::uint64_t seed = 1;
  std::vector<std::uint64_t> train_seeds;    ///< default: the suite's seeds
  std::vector<std::size_t> train_references;  ///< into Suite::references; default: all
  std::vector<std::size_t> train_plants;      ///< into Suite::plants; default: all
  bool train_full = false;                   ///< false: the entries' `shortened` params apply
  /// Plants drawn from the suite's uncertainty block to train on, each in place of the nominal
  /// one (default 8 where the suite has the block, else 0: the nominal plants). The same
  /// plants for every candidate and every controller (common random numbers), drawn with
  /// `plants_seed`, never the suite's own uncertainty seed: the Monte Carlo run that judges
  /// the tuned suite draws other plants, with other noise.
  std::size_t drawn_plants = 0;
  std::uint64_t plants_seed = 0;
  std::vector<std::uint64_t> holdout_seeds;  ///< default: the suite's seeds; never trained on
  std::vector<TunedController> controllers;
  nlohmann::json as_given;  ///< the block as read, for the tuned suite
};

/// Reads `suite.as_given["tuning"]` (or `override_block` when it is not null: a file given
/// with --tuning) and every controller entry's "tune". Throws ConfigError naming the field.
TuningBlock parse_tuning(const Suite& suite, const Registries& registries,
                         const nlohmann::json& override_block = nullptr);

/// The NLopt algorithms a stage may name (they take inequality constraints without
/// derivatives), and whether each is global.
const std::vector<Stage>& known_stages();

}  // namespace ctrlbench::tune
