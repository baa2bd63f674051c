#pragma once
/// @file
/// What a model-based controller may know of the plant (what it sees at each step: framework/sample.hpp).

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

}  // namespace ctrlbench
