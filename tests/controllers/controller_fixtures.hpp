#pragma once
// Closed loops for the controller tests.

#include <string>

#include <nlohmann/json.hpp>

#include "bench/builtins.hpp"
#include "metrics/metrics.hpp"
#include "sim/simulate.hpp"

namespace ctrlbench::testing {

inline const Registries& registries() {
  static const Registries r = builtin_registries();
  return r;
}

struct LoopResult {
  Trace trace;
  Metrics metrics;  ///< over every step, not only the recorded rows
  std::unique_ptr<Controller> controller;
};

/// Runs `controller` on `plant` following `reference`; `duration_s` ≤ 0: the reference's own.
inline LoopResult run_loop(const std::string& controller, const nlohmann::json& controller_params,
                           const std::string& plant, const nlohmann::json& plant_params,
                           const std::string& reference, const nlohmann::json& reference_params,
                           double dt_s, double duration_s = 0.0, int decimation = 1) {
  const Registries& reg = registries();
  auto p = reg.plants.create(plant, plant_params);
  auto c = reg.controllers.create(controller, controller_params);
  auto r = reg.references.create(reference, reference_params);
  SimConfig sim;
  sim.dt_s = dt_s;
  sim.duration_s = duration_s;
  sim.decimation = decimation;
  MetricsAccumulator acc(metrics_config(*r, dt_s, step_count(sim, *r)));
  Trace tr = simulate(*p, *c, *r, sim, &acc);
  return {std::move(tr), acc.finish(), std::move(c)};
}

/// linear2 with li2014's nominal coefficients: the model a controller knows is exact.
inline nlohmann::json nominal_li2014(double disturbance = 0.0) {
  return {{"a1", 1.2315e4}, {"a0", 1.2225e6}, {"b", 1.7339e-6 * 1.2225e6}, {"dist_const_m_s2", disturbance}};
}

}  // namespace ctrlbench::testing
