#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "controller_fixtures.hpp"
#include "controllers/bl_smc.hpp"

namespace ctrlbench {
namespace {

TEST(BlSmc, VanishingBoundaryLayerSwitchesLikeSign) {
  const double c = 2.5e4, k = 1e4;
  BlSmc ctl({c, k, 1e-15});
  const NominalModel m{1.2315e4, 1.2225e6, 2.12, -std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity()};
  ctl.reset(m, 1e-8);
  for (double e0 : {-3e-7, -1e-9, 2e-10, 5e-6}) {
    for (double e0dot : {-1e-3, 0.0, 4e-4}) {
      const double y = 1e-6 + e0, ydot = e0dot, r = 1e-6;
      const double s = e0dot + c * e0;
      if (std::abs(s) < 1e-12) continue;
      const double sign_u = (m.a1 * ydot + m.a0 * y - c * e0dot - k * (s > 0 ? 1.0 : -1.0)) / m.b;
      EXPECT_DOUBLE_EQ(ctl.step({0.0, y, ydot, r, 0.0, 0.0}), sign_u) << e0 << " " << e0dot;
    }
  }
}

TEST(BlSmc, InsideTheLayerItIsLinear) {
  // |s| < φ: u is affine in s with slope −K/(φ·b).
  BlSmc ctl({2.5e4, 1e4, 1e-3});
  ctl.reset({0.0, 1.0, 2.0, -INFINITY, INFINITY}, 1e-8);
  const double u1 = ctl.step({0, 0, 1e-4, 0, 0, 0});
  const double u2 = ctl.step({0, 0, 2e-4, 0, 0, 0});
  // Both −c·ė0 and −K·s/φ are linear in ė0 here (e0 = 0, s = ė0).
  EXPECT_NEAR(u2 - u1, (-2.5e4 * 1e-4 - 1e4 * 1e-4 / 1e-3) / 2.0, 1e-9);
}

TEST(BlSmc, Li2014StepSettlesWithoutOvershoot) {
  const auto run = testing::run_loop("bl_smc", nullptr, "li2014", nullptr, "step_4um", nullptr, 1e-8, 0.0, 10);
  // Sliding on s = ė0 + c·e0 = 0 is e0 ∝ e^(−c·t): 1 % after ln(100)/c = 0.184 ms, plus the
  // 10 µs reaching phase.
  EXPECT_NEAR(run.metrics.at("settling_time_s"), std::log(100.0) / 2.5e4, 0.015e-3);
  EXPECT_LT(run.metrics.at("overshoot_pct"), 0.01);
}

}  // namespace
}  // namespace ctrlbench
