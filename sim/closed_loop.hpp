#pragma once
/// @file
/// The body of the sampled-data loop (sim/simulate.hpp), written once as a template over the
/// controller's and the plant's types. Instantiated with the interfaces (Controller, Plant)
/// it is the generic loop, every call virtual, for plugins; instantiated with a built-in's
/// final type (TsmSmdo, Pid, ... and SecondOrderPlant) the calls are direct and the compiler
/// sees through them. The same statements in the same order: the two give the same bits
/// (tests/sim/closed_loop_test.cpp).

#include <algorithm>
#include <array>
#include <cmath>

#include "metrics/metrics.hpp"
#include "sim/simulate.hpp"

namespace ctrlbench::loop {

/// Periods of the reference read at a time (Reference::at_steps): a sine's recurrence
/// restarts exactly at each block, which bounds its rounding (references/waveforms.hpp).
inline constexpr long long kReferenceBlock = 64;

/// The loop, reading the reference a block at a time (`Blocks`) or one at() a period.
template <bool Blocks, class C, class P>
void run_reading(SampledPlant& sp, P& plant, C& controller, const Reference& reference, const SimConfig& c,
                 long long n, const NominalModel& model, MetricsAccumulator* metrics, Trace& tr) {
  std::vector<double> probe_values(tr.probe_names.size());
  const auto want = static_cast<long long>(c.input_samples);
  const long long input_stride = want > 0 ? std::max(1LL, (n + want - 1) / want) : n + 1;
  long long until_input = 0;
  int until_record = 0;
  long long k = 0;
  double y_true = plant.position();
  [[maybe_unused]] std::array<RefPoint, Blocks ? kReferenceBlock : 1> refs;
  [[maybe_unused]] long long in_block = kReferenceBlock;
  for (; k < n; ++k) {
    const double t = static_cast<double>(k) * c.dt_s;
    RefPoint ref;
    if constexpr (Blocks) {
      if (in_block == kReferenceBlock) {
        const auto block = static_cast<std::size_t>(std::min(kReferenceBlock, n - k));
        reference.at_steps(k, c.dt_s, std::span<RefPoint>(refs).first(block));
        in_block = 0;
      }
      ref = refs[in_block++];
    } else {
      ref = reference.at(t);  // at_steps' default computes t_i as here: the same bits
    }
    const Measurement m = sp.measure_with(plant);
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
    const double applied = sp.apply_with(plant, u);
    // At a limit: the controller's own clamp (u on the limit) or the actuator's cut.
    const bool at_limit = u <= model.u_min || u >= model.u_max || sp.saturated();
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
    y_true = plant.position();
    if (!(std::abs(y_true) <= c.divergence_bound_m)) {
      tr.diverged = true;
      tr.diverged_at_s = t + c.dt_s;
      tr.cause = std::isfinite(y_true) ? "|y| beyond divergence_bound_m" : "plant state not finite";
      ++k;
      break;
    }
  }
  tr.steps = k;
}

/// Runs `n` periods from the plant's and the controller's reset state into `tr` (sized by the
/// caller). `P` is the type of `sp.plant()` (Plant, or the concrete final type behind it).
template <class C, class P>
void run(SampledPlant& sp, P& plant, C& controller, const Reference& reference, const SimConfig& c, long long n,
         const NominalModel& model, MetricsAccumulator* metrics, Trace& tr) {
  if (reference.reads_in_blocks()) {
    run_reading<true>(sp, plant, controller, reference, c, n, model, metrics, tr);
  } else {
    run_reading<false>(sp, plant, controller, reference, c, n, model, metrics, tr);
  }
}

}  // namespace ctrlbench::loop
