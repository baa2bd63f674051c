#include "tune/tune_suite.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "tune/tuned_suite.hpp"

namespace ctrlbench::tune {
namespace {

// The entry's own values of the tuned parameters (clamped into their ranges): the first point
// evaluated, so the result is never worse on the training cost than where it started, if that
// was feasible.
void set_start(const Suite& s, const Registries& reg, const TuningBlock& b, ControllerOutcome& o) {
  const ComponentSpec& cs = s.controllers[o.index];
  const ParamValues v = validate_params(reg.controllers.get(cs.name).specs, effective_params(cs, b.train_full), cs.name);
  o.start_params = nlohmann::json::object();
  for (std::size_t i = 0; i < o.space.size(); ++i) {
    const Axis& a = o.space.axes()[i];
    o.start.push_back(o.space.coordinate(i, v.number(a.name)));
    o.start_params[a.name] = std::clamp(v.number(a.name), a.min, a.max);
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

TuneResult tune_suite(const Suite& s, const Registries& reg, const TuneOptions& opt, TuneObserver& observer) {
  TuneResult out;
  out.block = parse_tuning(s, reg, opt.tuning);
  const std::vector<TunedController> todo = selected(s, out.block, opt.controllers);
  const unsigned threads = opt.threads ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  // Every controller's training set is built (and checked) before the first one is tuned.
  std::vector<Evaluator> evaluators;
  for (const auto& c : todo) evaluators.emplace_back(s, reg, out.block, c.index, threads);

  for (std::size_t k = 0; k < todo.size(); ++k) {
    ControllerOutcome o;
    o.index = todo[k].index;
    o.label = s.controllers[o.index].display();
    o.space = SearchSpace(todo[k].axes);
    o.constraint_names = evaluators[k].constraint_names();
    o.training_cases = evaluators[k].cases().size();
    set_start(s, reg, out.block, o);
    observer.begin(o.label, o.training_cases, out.block.budget);
    const auto t0 = std::chrono::steady_clock::now();
    const Evaluator& evaluate = evaluators[k];
    bool checked = false;
    o.result = optimize(
        o.start, out.block, [&](const std::vector<double>& z) { return evaluate(o.params_at(z)); },
        [&](const Point& p, bool improved, const OptimizerResult& so_far) {
          // A metric of the cost or the constraints that no training case has is a mistake in
          // the block: known at the first evaluation whose cases all ran.
          if (!checked && p.eval.failed == 0) {
            checked = true;
            if (!p.eval.missing.empty()) {
              throw ConfigError(s.source + ": tuning: metric " + p.eval.missing.front() + ": no training case of " +
                                o.label + " has it (e.g. a step metric with no step among tuning.train.references)");
            }
          }
          o.result = so_far;
          observer.evaluated(o, p, improved);
        });
    o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    observer.end(o);
    out.controllers.push_back(std::move(o));
  }
  out.suite = tuned_suite_json(s, out.block, out.controllers, threads);
  return out;
}

}  // namespace ctrlbench::tune
