#include <cmath>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bench/builtins.hpp"
#include "core/config_error.hpp"
#include "sim/hysteresis_loop.hpp"

namespace ctrlbench {
namespace {

TEST(HysteresisLoop, WidthOfAKnownLoop) {
  // A parallelogram loop: up along y = u, down along y = u + 1 → width 1 everywhere.
  std::vector<double> u, y;
  for (int i = 0; i <= 100; ++i) { u.push_back(i * 0.1); y.push_back(i * 0.1); }
  for (int i = 99; i >= 0; --i) { u.push_back(i * 0.1); y.push_back(i * 0.1 + 1.0); }
  const auto [width, at] = loop_width(u, y, 0, u.size(), 50);
  EXPECT_NEAR(width, 1.0, 1e-12);
  EXPECT_GT(at, 0.0);
}

TEST(HysteresisLoop, Li2014LoopIsTenToFifteenPercentWideAndCloses) {
  const Registries reg = builtin_registries();
  auto plant = reg.plants.create("li2014", nullptr);
  const HysteresisLoop loop = measure_hysteresis_loop(*plant, 10.0, 1.0, 1e-5, 10);
  // The paper's introduction: hysteresis causes 10–15 % open-loop error in a PEA's range.
  EXPECT_GT(loop.width_pct, 10.0);
  EXPECT_LT(loop.width_pct, 15.0);
  // The output stays below the linear part's k·U: hysteresis takes away, eq. (30).
  EXPECT_LT(loop.range_m, 1.7339e-6 * 10.0);
  EXPECT_LT(loop.closure_m, 1e-2 * loop.width_m);
}

// 1e9 V drives li2014 past the 1 m divergence bound within a period: there is no loop, and
// a width of 0 % of a range would be a number of nothing.
TEST(HysteresisLoop, ADivergedLoopIsAnErrorNotAMeasurement) {
  const Registries reg = builtin_registries();
  auto plant = reg.plants.create("li2014", nullptr);
  try {
    measure_hysteresis_loop(*plant, 1e9, 1.0, 1e-4, 1);
    FAIL() << "a diverged loop was measured";
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr("demo: the open loop diverged at t = "));
  }
  auto coarse = reg.plants.create("li2014", nullptr);
  EXPECT_THROW(measure_hysteresis_loop(*coarse, 10.0, 1.0, 0.6, 1), ConfigError);  // 1 row a period
}

TEST(HysteresisLoop, Nanopositioner100umLoopWidthsAreThePublishedOnes) {
  // The sources table: about 10 % of the output range for a full-range sine, about 3 % at
  // 10 % amplitude; alpha, beta, gamma were calibrated to give 10.5 % and 3 %. Full range is
  // the amplifier's 140 V (−20 … 120 V), 10 % amplitude ±12 µm of the 120 µm stroke, 24 V
  // peak-to-peak. The loop is driven 0 → U → 0, so the amplifier's limits are moved out of the
  // way; the loop does not depend on where it lies (h follows u's increments only, and the
  // linear part is linear). Slew limit, amplifier bandwidth, integrator as in the preset, at
  // 1 Hz, where neither the amplifier nor the resonance moves the loop.
  const Registries reg = builtin_registries();
  for (const auto& [amplitude, lo, hi] : {std::tuple{140.0, 9.5, 11.5}, std::tuple{24.0, 2.5, 3.5}}) {
    auto plant = reg.plants.create("nanopositioner_100um", {{"noise_std_m", 0.0}, {"quantum_m", 0.0},
                                                            {"u_min_v", -200.0}, {"u_max_v", 200.0}});
    const HysteresisLoop loop = measure_hysteresis_loop(*plant, amplitude, 1.0, 2e-4, 1, 30);
    EXPECT_GT(loop.width_pct, lo) << amplitude << " V";
    EXPECT_LT(loop.width_pct, hi) << amplitude << " V";
    EXPECT_LT(loop.range_m, 1.02e-6 * amplitude);  // hysteresis takes away, eq. (30)
    EXPECT_LT(loop.closure_m, 1e-2 * loop.width_m);
  }
}

}  // namespace
}  // namespace ctrlbench
