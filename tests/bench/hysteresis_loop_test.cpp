#include <cmath>

#include <gtest/gtest.h>

#include "bench/builtins.hpp"
#include "bench/hysteresis_loop.hpp"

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

}  // namespace
}  // namespace ctrlbench
