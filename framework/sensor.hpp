#pragma once
/// @file
/// The sensor stage: what the controller measures of the plant. Delay (in samples), Gaussian
/// noise (seeded per case), quantisation; velocity exact (as in the paper) or estimated from
/// the measured position. All off by default: the paper's ideal sensor.

#include <cstdint>
#include <string>
#include <vector>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>

#include "framework/params.hpp"

namespace ctrlbench {

enum class VelocitySource {
  exact,                ///< the plant's velocity (delayed like the position, noise-free)
  filtered_difference,  ///< backward difference of y through a first-order low-pass
  levant,               ///< Levant's robust exact differentiator (first order, λ1 = 1.5, λ0 = 1.1)
};

struct SensorConfig {
  double noise_std_m = 0.0;
  double quantum_m = 0.0;        ///< quantisation step; 0: none
  int delay_samples = 0;
  VelocitySource velocity = VelocitySource::exact;
  double velocity_filter_hz = 1e5;    ///< cut-off of filtered_difference
  double levant_lipschitz = 1e3;      ///< L ≥ |ÿ| bound for levant, m/s²
};

struct Measurement {
  double y = 0.0;     ///< m
  double ydot = 0.0;  ///< m/s
};

class Sensor {
 public:
  explicit Sensor(const SensorConfig& c);
  /// Sizes the delay line and seeds the noise: the same seed gives the same samples.
  void reset(double Ts, std::uint64_t seed);
  /// One reading of the true position `x` and velocity `xdot`. No allocation.
  Measurement measure(double x, double xdot) noexcept {
    if (ideal_) return {x, xdot};  // the paper's sensor: the hot loop's common case
    return measure_real(x, xdot);
  }
  const SensorConfig& config() const noexcept { return c_; }

 private:
  Measurement measure_real(double x, double xdot) noexcept;

  SensorConfig c_;
  bool ideal_ = true;
  double Ts_ = 0.0;
  // Boost.Random: std::normal_distribution's numbers differ between standard libraries, and a
  // suite must give the same numbers with each.
  boost::random::mt19937_64 rng_;
  boost::random::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<Measurement> line_;  // ring buffer of delay_samples + 1 true readings
  std::size_t head_ = 0;
  bool first_ = true;
  double y_prev_ = 0.0;
  double v_ = 0.0;              // velocity estimate
  double z0_ = 0.0;             // Levant's position estimate
  double filter_gain_ = 1.0;
};

/// Parameters noise_std_m, quantum_m, delay_samples, velocity, velocity_filter_hz,
/// levant_lipschitz_m_s2.
ParamSpecs sensor_specs();
SensorConfig sensor_config(const ParamValues& p);

}  // namespace ctrlbench
