#pragma once
/// @file
/// One point of a closed-loop frequency response y/r, measured by a stepped sine
/// (metrics/metrics.hpp) and kept in the report for the page's Bode plot.

namespace ctrlbench {

struct FrequencyPoint {
  double f_hz = 0.0;
  double gain = 0.0;       ///< |Y/R|
  double phase_rad = 0.0;  ///< arg(Y/R)
};

}  // namespace ctrlbench
