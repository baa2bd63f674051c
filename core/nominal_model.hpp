#pragma once
/// @file
/// What a model-based controller may know of the plant, and what it sees at each step.

#include <limits>

namespace ctrlbench {

/// Nominal model ÿ = −a1·ẏ − a0·y + b·u + F_d, with F_d unknown (paper eq. (2)–(3):
/// a1 = 2ξωn, a0 = ωn², b = k·ωn²), and the actuator limits.
struct NominalModel {
  double a1 = 0.0;  ///< 1/s
  double a0 = 0.0;  ///< 1/s²
  double b = 1.0;   ///< m/(V·s²)
  double u_min = -std::numeric_limits<double>::infinity();  ///< V
  double u_max = std::numeric_limits<double>::infinity();   ///< V
};

/// What a controller sees at step k.
struct Sample {
  double t = 0.0;      ///< s
  double y = 0.0;      ///< measured position, m
  double ydot = 0.0;   ///< measured (or estimated) velocity, m/s
  double r = 0.0;      ///< reference, m
  double rdot = 0.0;   ///< m/s
  double rddot = 0.0;  ///< m/s²
};

}  // namespace ctrlbench
