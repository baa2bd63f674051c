#pragma once
/// @file
/// The sampled-data loop (design.md §2): at each period Ts the reference and the sensor are
/// read, the controller computes u, the actuator holds it for Ts (zero-order hold) and the
/// plant is advanced by Ts. One case, one thread; nothing is allocated inside the loop.

#include <cstdint>
#include <optional>

#include "framework/controller.hpp"
#include "framework/reference.hpp"
#include "framework/sampled_plant.hpp"
#include "metrics/metrics.hpp"
#include "sim/trace.hpp"

namespace ctrlbench {

struct SimConfig {
  double dt_s = 1e-8;            ///< control period Ts
  double duration_s = 0.0;       ///< ≤ 0: the reference's own duration
  int decimation = 1;            ///< record one row every `decimation` periods
  std::uint64_t seed = 0;        ///< seeds the sensor noise
  double divergence_bound_m = 1.0;  ///< |y| beyond this is divergence, like a non-finite state
  std::size_t input_samples = 0;   ///< keep up to this many controller inputs, spread over the run
  /// The built-in controllers on the second-order plant run a loop instantiated for their own
  /// types (sim/closed_loop.hpp); true: the generic loop, calls through the interfaces,
  /// as for plugins. The two give bit-identical traces.
  bool generic_loop = false;
  /// The model the controller is given; none: the plant's own. A Monte Carlo sample gives the
  /// nominal plant's, so that the controller does not see the drawn one.
  std::optional<NominalModel> controller_model;
};

/// Runs one closed loop and returns its trace. Throws ConfigError for a bad SimConfig
/// (before the loop starts); a diverging run is a result (Trace::diverged), not an error.
/// With `metrics`, every step (not only the recorded rows) is fed to it.
Trace simulate(SampledPlant& plant, Controller& controller, const Reference& reference,
               const SimConfig& config, MetricsAccumulator* metrics = nullptr);

/// The number of control periods `config` asks for with `reference`.
long long step_count(const SimConfig& config, const Reference& reference);

}  // namespace ctrlbench
