#pragma once
/// @file
/// The open-loop hysteresis loop of the paper's Figure 1: the plant driven by a slow
/// 0 → U → 0 sine voltage, output against input.

#include <string>

#include "bench/trace.hpp"
#include "plants/sampled_plant.hpp"

namespace ctrlbench {

struct HysteresisLoop {
  Trace trace;                ///< both periods; u is the input (V), y the output (m)
  double width_m = 0.0;       ///< largest gap between the rising and falling branch at equal u
  double range_m = 0.0;       ///< output range over the closing period
  double width_pct = 0.0;     ///< width_m / range_m, %
  double closure_m = 0.0;     ///< |y(end of period 2) − y(end of period 1)|: 0 for a closed loop
  double u_at_width_v = 0.0;  ///< input at which the gap is largest
};

/// Drives `plant` with u(t) = (U/2)·(1 − cos 2π·f·t) for two periods at period `dt_s`;
/// measures the loop on the second (the first starts from the virgin state).
HysteresisLoop measure_hysteresis_loop(SampledPlant& plant, double amplitude_v, double frequency_hz,
                                       double dt_s, int decimation);

/// Gap between the rising and falling branch of one period of (u, y), evaluated on `levels`
/// input levels; returns {width, u at width}.
std::pair<double, double> loop_width(const std::vector<double>& u, const std::vector<double>& y,
                                     std::size_t begin, std::size_t end, int levels);

}  // namespace ctrlbench
