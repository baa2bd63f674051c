#include "framework/sensor.hpp"

#include <cmath>
#include <numbers>

namespace ctrlbench {

Sensor::Sensor(const SensorConfig& c) : c_(c) {
  require_in("plant.noise_std_m", c.noise_std_m, Range::non_negative(), "m");
  require_in("plant.quantum_m", c.quantum_m, Range::non_negative(), "m");
  require_in("plant.delay_samples", c.delay_samples, Range::non_negative());
  require_in("plant.velocity_filter_hz", c.velocity_filter_hz, Range::positive(), "Hz");
  require_in("plant.levant_lipschitz_m_s2", c.levant_lipschitz, Range::positive(), "m/s^2");
  ideal_ = c.noise_std_m == 0 && c.quantum_m == 0 && c.delay_samples == 0 &&
           c.velocity == VelocitySource::exact;
}

void Sensor::reset(double Ts, std::uint64_t seed) {
  Ts_ = Ts;
  rng_.seed(seed);
  normal_.reset();
  line_.assign(static_cast<std::size_t>(c_.delay_samples) + 1, Measurement{});
  head_ = 0;
  first_ = true;
  y_prev_ = 0.0;
  v_ = 0.0;
  z0_ = 0.0;
  filter_gain_ = -std::expm1(-2.0 * std::numbers::pi * c_.velocity_filter_hz * Ts);
}

Measurement Sensor::measure_real(double x, double xdot) noexcept {
  // The delay line holds the last delay_samples + 1 true readings; the oldest is read out.
  line_[head_] = {x, xdot};
  if (++head_ == line_.size()) head_ = 0;
  const Measurement truth = line_[head_];

  double y = truth.y;
  if (c_.noise_std_m > 0) y += c_.noise_std_m * normal_(rng_);
  if (c_.quantum_m > 0) y = c_.quantum_m * std::round(y / c_.quantum_m);

  double ydot = truth.ydot;
  switch (c_.velocity) {
    case VelocitySource::exact:
      break;
    case VelocitySource::filtered_difference: {
      const double raw = first_ ? 0.0 : (y - y_prev_) / Ts_;
      v_ += filter_gain_ * (raw - v_);
      ydot = v_;
      break;
    }
    case VelocitySource::levant: {
      if (first_) z0_ = y;
      // ż0 = −λ1·√L·|e|^½·sgn(e) + z1,  ż1 = −λ0·L·sgn(e),  e = z0 − y; explicit Euler.
      const double e = z0_ - y;
      const double sgn = (e > 0) - (e < 0);
      const double z0dot = -1.5 * std::sqrt(c_.levant_lipschitz * std::abs(e)) * sgn + v_;
      v_ += Ts_ * (-1.1 * c_.levant_lipschitz * sgn);
      z0_ += Ts_ * z0dot;
      ydot = v_;
      break;
    }
  }
  first_ = false;
  y_prev_ = y;
  return {y, ydot};
}

ParamSpecs sensor_specs() {
  return {
      ParamSpec::number("noise_std_m", 0.0, "m", Range::non_negative(),
                        "standard deviation of Gaussian position noise (seeded per case)"),
      ParamSpec::number("quantum_m", 0.0, "m", Range::non_negative(),
                        "position quantisation step (0: none)"),
      ParamSpec::integer("delay_samples", 0, Range::closed(0, 1e6),
                         "measurement delay in control periods"),
      ParamSpec::choice("velocity", "exact", {"exact", "filtered_difference", "levant"},
                        "velocity the controller sees: exact (paper) or estimated from y"),
      ParamSpec::number("velocity_filter_hz", 1e5, "Hz", Range::positive(),
                        "cut-off of the filtered difference"),
      ParamSpec::number("levant_lipschitz_m_s2", 1e3, "m/s^2", Range::positive(),
                        "acceleration bound L of the robust exact differentiator"),
  };
}

SensorConfig sensor_config(const ParamValues& p) {
  SensorConfig c;
  c.noise_std_m = p.number("noise_std_m");
  c.quantum_m = p.number("quantum_m");
  c.delay_samples = static_cast<int>(p.integer("delay_samples"));
  const std::string& v = p.choice("velocity");
  c.velocity = v == "levant"                ? VelocitySource::levant
               : v == "filtered_difference" ? VelocitySource::filtered_difference
                                            : VelocitySource::exact;
  c.velocity_filter_hz = p.number("velocity_filter_hz");
  c.levant_lipschitz = p.number("levant_lipschitz_m_s2");
  return c;
}

}  // namespace ctrlbench
