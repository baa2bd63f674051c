#include "tune/tune_suite.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "tune/convergence.hpp"
#include "tune/tuned_suite.hpp"

namespace ctrlbench::tune {
namespace {

// The entry's own values of the tuned parameters: the first point of every start, so the
// result is never worse on the training cost than where it started, if that was feasible. A
// value outside its range is refused: clamped, the tuner would start (and a budget-1 tuning,
// which evaluates the entry's gains, would judge) other gains than the entry's.
void set_start(const Suite& s, const Registries& reg, const TuningBlock& b, ControllerOutcome& o) {
  const ComponentSpec& cs = s.controllers[o.index];
  const nlohmann::json given = effective_params(cs, b.train_full);
  const ParamValues v = validate_params(reg.controllers.get(cs.name).specs, given, cs.name);
  o.start_params = nlohmann::json::object();
  for (std::size_t i = 0; i < o.space.size(); ++i) {
    const Axis& a = o.space.axes()[i];
    const double value = v.number(a.name);
    if (!(value >= a.min && value <= a.max)) {
      throw ConfigError(s.source + ": controllers[" + std::to_string(o.index) + "].tune." + a.name + ": " + o.label +
                        "'s " + (given.contains(a.name) ? "own " : "declared default ") + a.name + " = " +
                        format_value(value) + " lies outside the range [" + format_value(a.min) + ", " +
                        format_value(a.max) +
                        "], and every start begins at the entry's own values: widen the range or change the entry's "
                        "params." + a.name);
    }
    o.start.push_back(o.space.coordinate(i, value));
    o.start_params[a.name] = value;
  }
}

std::vector<TunedController> selected(const Suite& s, const TuningBlock& b, const std::vector<std::string>& labels) {
  if (labels.empty()) return b.controllers;
  std::vector<TunedController> out;
  for (const auto& label : labels) {
    const auto it = std::find_if(b.controllers.begin(), b.controllers.end(),
                                 [&](const TunedController& c) { return s.controllers[c.index].display() == label; });
    if (it == b.controllers.end()) {
      std::string known;
      for (const auto& c : b.controllers) known += (known.empty() ? "" : ", ") + s.controllers[c.index].display();
      throw ConfigError("--controller " + label + ": no controller entry of that label has \"tune\"; tunable: " + known);
    }
    out.push_back(*it);
  }
  return out;
}

}  // namespace

nlohmann::json ControllerOutcome::params_at(const std::vector<double>& z) const {
  return z == start ? start_params : space.params(z);
}

nlohmann::json ControllerOutcome::params() const {
  return params_at(result.best ? result.best->z : result.least_violating.z);
}

namespace {

// Every feasible evaluation of every start cost the same, and there were two or more.
bool flat_cost(const std::vector<OptimizerResult>& runs) {
  long long feasible = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& r : runs) {
    if (r.feasible_evaluations == 0) continue;
    feasible += r.feasible_evaluations;
    lo = std::min(lo, r.lowest_cost);
    hi = std::max(hi, r.highest_cost);
  }
  return feasible >= 2 && lo == hi;
}

// Every start of one controller, then the kept one and what the starts say about it.
void tune_controller(const Suite& s, const TuningBlock& b, const Evaluator& evaluate, ControllerOutcome& o,
                     TuneObserver& observer) {
  bool checked = false;
  const auto on_evaluation = [&](const Point& p, bool improved, const OptimizerResult& so_far) {
    // A metric of the cost or the constraints that no training case has is a mistake in the
    // block: known at the first evaluation whose cases all ran.
    if (!checked && p.eval.failed == 0) {
      checked = true;
      if (!p.eval.missing.empty()) {
        throw ConfigError(s.source + ": tuning: metric " + p.eval.missing.front() + ": no training case of " + o.label +
                          " has it (e.g. a step metric with no step among tuning.train.references)");
      }
    }
    o.result = so_far;
    observer.evaluated(o, p, improved);
  };
  std::vector<OptimizerResult> runs;
  for (std::size_t k = 0; k < b.starts; ++k) {
    observer.begin(o.label, o.training_cases, b.budget, k, b.starts);
    const std::uint64_t seed = start_seed(b.seed, k);
    const auto t0 = std::chrono::steady_clock::now();
    runs.push_back(optimize(
        start_point(o.start, b.seed, k), b, seed, [&](const std::vector<double>& z) { return evaluate(o.params_at(z)); },
        on_evaluation));
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    o.starts.push_back(summarize(seed, runs.back(), wall_s));
    o.wall_s += wall_s;
  }
  o.entry_start = runs.front().initial;
  o.cost_flat = flat_cost(runs);
  o.kept = best_start(runs);
  o.result = std::move(runs[o.kept]);
  o.spread = cost_spread(o.starts);
  o.binding = binding_axes(o.space, o.result.best ? o.result.best->z : o.result.least_violating.z);
  observer.end(o);
}

}  // namespace

TuneResult tune_suite(const Suite& s, const Registries& reg, const TuneOptions& opt, TuneObserver& observer) {
  TuneResult out;
  out.block = parse_tuning(s, reg, opt.tuning);
  const std::vector<TunedController> todo = selected(s, out.block, opt.controllers);
  const unsigned threads = opt.threads ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  // Every controller's training set is built and its start checked before the first is tuned.
  std::vector<Evaluator> evaluators;
  for (const auto& c : todo) {
    evaluators.emplace_back(s, reg, out.block, c.index, threads);
    ControllerOutcome o;
    o.index = c.index;
    o.label = s.controllers[o.index].display();
    o.space = SearchSpace(c.axes);
    o.constraint_names = evaluators.back().constraint_names();
    o.training_cases = evaluators.back().cases().size();
    set_start(s, reg, out.block, o);
    out.controllers.push_back(std::move(o));
  }
  for (std::size_t k = 0; k < todo.size(); ++k) tune_controller(s, out.block, evaluators[k], out.controllers[k], observer);
  out.suite = tuned_suite_json(s, out.block, out.controllers, threads);
  return out;
}

}  // namespace ctrlbench::tune
