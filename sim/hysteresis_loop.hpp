#pragma once
/// @file
/// The open-loop hysteresis loop of the paper's Figure 1: the plant driven by a slow
/// 0 → U → 0 sine voltage, output against input.

#include <string>

#include "framework/sampled_plant.hpp"
#include "sim/trace.hpp"

namespace ctrlbench {

struct HysteresisLoop {
  Trace trace;                ///< every period; u is the input (V), y the output (m)
  double width_m = 0.0;       ///< largest gap between the rising and falling branch at equal u
  double range_m = 0.0;       ///< output range over the last period
  double width_pct = 0.0;     ///< width_m / range_m, %
  double closure_m = 0.0;     ///< |y at the end of the last period − y a period before|: 0 when closed
  double u_at_width_v = 0.0;  ///< input at which the gap is largest
  std::size_t last_period_begin = 0;  ///< first trace row of the last period
};

/// Drives `plant` with u(t) = (U/2)·(1 − cos 2π·f·t) for `periods` periods at period `dt_s`
/// and measures the loop on the last. The first starts from the virgin state h = 0, and the
/// loop closes geometrically, Bouc-Wen contracting by between e^(−2U(β+γ)) and e^(−2U(β−γ))
/// a period: 0.28 to 0.83 for li2014 at 10 V, so 40 periods leave it within 0.1 % of the
/// limit cycle.
HysteresisLoop measure_hysteresis_loop(SampledPlant& plant, double amplitude_v, double frequency_hz,
                                       double dt_s, int decimation, int periods = 40);

/// Gap between the rising and falling branch of one period of (u, y), evaluated on `levels`
/// input levels; returns {width, u at width}.
std::pair<double, double> loop_width(const std::vector<double>& u, const std::vector<double>& y,
                                     std::size_t begin, std::size_t end, int levels);

}  // namespace ctrlbench
