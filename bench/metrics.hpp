#pragma once
/// @file
/// Accuracy and control metrics of a trace (design.md §7), on e = y − r.
/// Integrals are rectangle sums over the recorded rows (period Ts·decimation).

#include <optional>

#include "bench/trace.hpp"

namespace ctrlbench {

struct TrackingMetrics {
  double rmse_m = 0.0;
  double max_abs_error_m = 0.0;
  double error_at_max_m = 0.0;   ///< signed e at the instant of the largest |e|
  double time_at_max_s = 0.0;
  double iae = 0.0;              ///< ∫|e| dt, m·s
  double ise = 0.0;              ///< ∫e² dt, m²·s
  double itae = 0.0;             ///< ∫t·|e| dt, m·s²
};

struct StepMetrics {
  std::optional<double> settling_time_s;  ///< last exit from the ±1 % band, from the step instant; empty if it never settles
  double overshoot_pct = 0.0;             ///< of |step|
  std::optional<double> rise_time_s;      ///< 10 % to 90 % of the step
  double steady_state_error_m = 0.0;      ///< mean e over the last 10 % of the run
};

struct ControlMetrics {
  double u_max_abs_v = 0.0;
  double u_rms_v = 0.0;
  double u_total_variation_v_per_s = 0.0;  ///< Σ|Δu| / duration: chattering
};

/// Over rows with t ≥ from_s (the evaluation window).
TrackingMetrics tracking_metrics(const Trace& trace, double from_s = 0.0);

/// A step from `y0` to `y1` at `t_step` (s); `band` is the settling band as a fraction.
StepMetrics step_metrics(const Trace& trace, double t_step, double y0, double y1, double band = 0.01);

ControlMetrics control_metrics(const Trace& trace);

}  // namespace ctrlbench
