#include "tune/convergence.hpp"

#include <algorithm>
#include <cmath>

namespace ctrlbench::tune {

bool converged(const OptimizerResult& run) {
  if (!run.best || run.evaluations < 2) return false;
  const long long final_stage = run.evaluations - std::min(run.final_stage_begin, run.evaluations);
  const auto window = std::max(1LL, static_cast<long long>(kConvergenceWindow * static_cast<double>(final_stage)));
  const long long window_start = run.evaluations - window;
  // The best feasible cost as it stood when the window opened.
  double before = NAN;
  for (const auto& [evaluation, cost] : run.curve) {
    if (evaluation > window_start) break;
    before = cost;
  }
  if (std::isnan(before)) return false;
  const double final_cost = run.best->eval.cost;
  return before - final_cost <= kConvergenceTolerance * std::abs(final_cost);
}

std::vector<std::string> binding_axes(const SearchSpace& space, const std::vector<double>& z) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < space.size() && i < z.size(); ++i) {
    if (z[i] <= kRangeEdge || z[i] >= 1.0 - kRangeEdge) out.push_back(space.axes()[i].name);
  }
  return out;
}

}  // namespace ctrlbench::tune
