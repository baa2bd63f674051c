#include "bench/simulate.hpp"

#include <algorithm>
#include <cmath>

#include "core/params.hpp"

namespace ctrlbench {

long long step_count(const SimConfig& c, const Reference& reference) {
  require_in("sim.dt_s", c.dt_s, Range::positive(), "s");
  const double duration = c.duration_s > 0 ? c.duration_s : reference.duration();
  require_in("sim.duration_s", duration, Range::positive(), "s");
  const double n = std::ceil(duration / c.dt_s - 1e-9);
  require_in("sim.duration_s/sim.dt_s", n, Range::closed(1, 1e12));
  return static_cast<long long>(n);
}

Trace simulate(SampledPlant& plant, Controller& controller, const Reference& reference,
               const SimConfig& c, MetricsAccumulator* metrics) {
  const long long n = step_count(c, reference);
  require_in("sim.decimation", c.decimation, Range::closed(1, 1e9));
  require_in("sim.divergence_bound_m", c.divergence_bound_m, Range::positive(), "m");

  plant.reset(c.dt_s, c.seed);
  const NominalModel model = plant.nominal();
  controller.reset(model, c.dt_s);

  Trace tr;
  tr.decimation = c.decimation;
  tr.probe_names = controller.probe_names();
  const auto rows = static_cast<std::size_t>((n + c.decimation - 1) / c.decimation);
  for (auto* v : {&tr.t, &tr.r, &tr.y, &tr.u}) v->reserve(rows);
  tr.probes.assign(tr.probe_names.size(), {});
  for (auto& column : tr.probes) column.reserve(rows);
  std::vector<double> probe_values(tr.probe_names.size());
  const auto want = static_cast<long long>(c.input_samples);
  const long long input_stride = want > 0 ? std::max(1LL, (n + want - 1) / want) : n + 1;
  tr.inputs.reserve(std::min<std::size_t>(c.input_samples, static_cast<std::size_t>(n)));  // a short run keeps n
  long long until_input = 0;

  int until_record = 0;
  long long k = 0;
  double y_true = plant.plant().position();
  for (; k < n; ++k) {
    const double t = static_cast<double>(k) * c.dt_s;
    const RefPoint ref = reference.at(t);
    const Measurement m = plant.measure();
    const Sample x{t, m.y, m.ydot, ref.r, ref.rdot, ref.rddot};
    if (until_input-- == 0 && tr.inputs.size() < c.input_samples) {
      tr.inputs.push_back(x);
      until_input = input_stride - 1;
    }
    const double u = controller.step(x);
    if (!std::isfinite(u)) {  // before the actuator, which would pass a NaN to the plant
      tr.diverged = true;
      tr.diverged_at_s = t;
      tr.cause = "controller output not finite";
      break;
    }
    const double applied = plant.apply(u);
    // At a limit: the controller's own clamp (u on the limit) or the actuator's cut.
    const bool at_limit = u <= model.u_min || u >= model.u_max || plant.saturated();
    if (metrics) metrics->add(t, ref.r, y_true, applied, at_limit);
    if (until_record == 0) {
      until_record = c.decimation;
      tr.t.push_back(t);
      tr.r.push_back(ref.r);
      tr.y.push_back(y_true);
      tr.u.push_back(applied);
      if (!probe_values.empty()) {
        controller.probes(probe_values);
        for (std::size_t i = 0; i < probe_values.size(); ++i) tr.probes[i].push_back(probe_values[i]);
      }
    }
    --until_record;
    // A non-finite state reaches the position within a step (Φ couples every state to it),
    // and the comparison is false for NaN: one test covers both.
    y_true = plant.plant().position();
    if (!(std::abs(y_true) <= c.divergence_bound_m)) {
      tr.diverged = true;
      tr.diverged_at_s = t + c.dt_s;
      tr.cause = std::isfinite(y_true) ? "|y| beyond divergence_bound_m" : "plant state not finite";
      ++k;
      break;
    }
  }
  tr.steps = k;
  return tr;
}

}  // namespace ctrlbench
