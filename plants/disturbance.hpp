#pragma once
/// @file
/// An additive disturbance F_d(t) (m/s²) on the plant's acceleration, eq. (2):
/// constant + step + sine, each optional.

#include <cmath>
#include <numbers>

namespace ctrlbench {

struct Disturbance {
  double constant = 0.0;     ///< m/s²
  double step = 0.0;         ///< m/s², added from step_time on
  double step_time = 0.0;    ///< s
  double sine = 0.0;         ///< amplitude, m/s²
  double sine_hz = 0.0;      ///< Hz
  double sine_phase = 0.0;   ///< rad

  double at(double t) const noexcept {
    double f = constant + (t >= step_time ? step : 0.0);
    if (sine != 0.0) f += sine * std::sin(2.0 * std::numbers::pi * sine_hz * t + sine_phase);
    return f;
  }
};

}  // namespace ctrlbench
