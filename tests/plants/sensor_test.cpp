#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "framework/sensor.hpp"

namespace ctrlbench {
namespace {

std::vector<double> readings(const SensorConfig& c, std::uint64_t seed, int n) {
  Sensor s(c);
  s.reset(1e-6, seed);
  std::vector<double> y;
  for (int i = 0; i < n; ++i) y.push_back(s.measure(1e-6 * i, 0.0).y);
  return y;
}

TEST(Sensor, SameSeedSameNoiseDifferentSeedDifferentNoise) {
  SensorConfig c;
  c.noise_std_m = 1e-9;
  const auto a = readings(c, 11, 1000);
  const auto b = readings(c, 11, 1000);
  const auto d = readings(c, 12, 1000);
  EXPECT_EQ(a, b);
  int same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a[i] == d[i];
  EXPECT_EQ(same, 0);
}

TEST(Sensor, NoiseHasTheRequestedStandardDeviation) {
  SensorConfig c;
  c.noise_std_m = 2e-9;
  Sensor s(c);
  s.reset(1e-6, 3);
  const int n = 100000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double e = s.measure(0.0, 0.0).y;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  // Standard error of the s.d. estimate is σ/√(2n) ≈ 0.22 % of σ: 5 of them.
  EXPECT_NEAR(sd, 2e-9, 2e-9 * 0.011);
  EXPECT_NEAR(mean, 0.0, 5 * 2e-9 / std::sqrt(n));
}

TEST(Sensor, QuantisesToMultiplesOfTheStep) {
  SensorConfig c;
  c.quantum_m = 1e-9;
  Sensor s(c);
  s.reset(1e-6, 0);
  for (double x : {0.2e-9, 0.6e-9, 1.49e-9, -2.7e-9, 123.4e-9}) {
    const double y = s.measure(x, 0.0).y;
    EXPECT_NEAR(y / 1e-9, std::round(x / 1e-9), 1e-9);
    EXPECT_LE(std::abs(y - x), 0.5e-9 + 1e-18);
  }
}

TEST(Sensor, DelaysByWholeSamples) {
  SensorConfig c;
  c.delay_samples = 3;
  Sensor s(c);
  s.reset(1e-6, 0);
  for (int i = 0; i < 20; ++i) {
    const Measurement m = s.measure(i * 1.0, i * 10.0);
    const double expected = i >= 3 ? i - 3.0 : 0.0;
    EXPECT_DOUBLE_EQ(m.y, expected);
    EXPECT_DOUBLE_EQ(m.ydot, 10 * expected);
  }
}

// Velocity estimates of x = A sin ωt against the true velocity, after a settling time.
double velocity_error(VelocitySource source) {
  SensorConfig c;
  c.velocity = source;
  c.velocity_filter_hz = 2e4;
  c.levant_lipschitz = 2.0 * 1e-6 * std::pow(2 * std::numbers::pi * 50, 2);
  Sensor s(c);
  const double Ts = 1e-6, A = 1e-6, w = 2 * std::numbers::pi * 50;
  s.reset(Ts, 0);
  double worst = 0;
  for (int i = 0; i < 40000; ++i) {
    const double t = i * Ts;
    const Measurement m = s.measure(A * std::sin(w * t), A * w * std::cos(w * t));
    if (t > 0.01) worst = std::max(worst, std::abs(m.ydot - A * w * std::cos(w * t)));
  }
  return worst / (A * w);
}

TEST(Sensor, VelocityEstimatesFollowTheTrueVelocity) {
  EXPECT_EQ(velocity_error(VelocitySource::exact), 0.0);
  // A first-order filter at 20 kHz lags a 50 Hz signal by ≈ 50/2e4 rad: 0.25 % plus the
  // half-sample of the backward difference.
  EXPECT_LT(velocity_error(VelocitySource::filtered_difference), 0.01);
  // Levant's differentiator converges in finite time to a band set by L·Ts.
  EXPECT_LT(velocity_error(VelocitySource::levant), 0.05);
}

}  // namespace
}  // namespace ctrlbench
