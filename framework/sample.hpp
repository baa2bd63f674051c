#pragma once
/// @file
/// What a controller sees at step k: the measurement and the reference with its derivatives.

namespace ctrlbench {

struct Sample {
  double t = 0.0;      ///< s
  double y = 0.0;      ///< measured position, m
  double ydot = 0.0;   ///< measured (or estimated) velocity, m/s
  double r = 0.0;      ///< reference, m
  double rdot = 0.0;   ///< m/s
  double rddot = 0.0;  ///< m/s²
};

}  // namespace ctrlbench
