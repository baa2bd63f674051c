#pragma once
/// @file
/// Whether a tuning run is done, and whether its ranges let it be. A run still improving near
/// the end of its budget (seen at evaluation 1500 of 1600 on the nanopositioner), or a tuned
/// gain on the edge of its range (PID's derivative filter exactly at its 8 kHz bound), means
/// the tuned cost is not the controller's best: every view flags both.

#include <string>
#include <vector>

#include "tune/optimizer.hpp"
#include "tune/search_space.hpp"

namespace ctrlbench::tune {

/// The rule: the best feasible cost fell by less than kConvergenceTolerance of its final value
/// over the last kConvergenceWindow of the evaluations of the run's final stage (the local
/// polish and its restarts; the whole run for a one-stage algorithm), at least one evaluation.
/// Of the final stage, not of the run: with isres+cobyla the last quarter of the run is exactly
/// the polish, whose first steps improve the global stage's best by design. A run with nothing
/// feasible, of one evaluation, or whose first feasible point came inside the window has not
/// converged.
inline constexpr double kConvergenceTolerance = 0.01;
inline constexpr double kConvergenceWindow = 0.25;
bool converged(const OptimizerResult& run);

/// A tuned value within kRangeEdge of either end of its range, measured in the search
/// coordinate (linear or logarithmic, as the axis is searched): "the range binds".
inline constexpr double kRangeEdge = 0.01;
/// The names of the axes at z that sit on an edge, in axis order.
std::vector<std::string> binding_axes(const SearchSpace& space, const std::vector<double>& z);

}  // namespace ctrlbench::tune
