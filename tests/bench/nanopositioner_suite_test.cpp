// The built-in suite `nanopositioner` (docs/nanopositioner.md): every case runs to its end
// and every voltage the amplifier applies is inside its −20 … 120 V, with each controller's
// hand-derived gains, on every seed.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "bench/builtin_suites.hpp"
#include "bench/builtins.hpp"
#include "bench/suite.hpp"
#include "sim/simulate.hpp"

namespace ctrlbench {
namespace {

TEST(NanopositionerSuite, EveryCaseIsOkWithEveryAppliedVoltageInsideTheAmplifiersRange) {
  const Registries reg = builtin_registries();
  const BuiltinSuite* builtin = find_builtin_suite("nanopositioner");
  ASSERT_NE(builtin, nullptr);
  const Suite suite = parse_suite(builtin->json, "built-in suite nanopositioner", reg);
  const std::vector<Case> cases = expand_cases(suite, "");
  EXPECT_EQ(cases.size(), 5u * 8u * 3u);  // five controllers, eight references, three seeds
  EXPECT_GE(suite.sim.seeds.size(), 3u);
  EXPECT_EQ(suite.sim.dt_s, 50e-6);
  for (const Case& c : cases) {
    auto plant = reg.plants.create(suite.plants[c.plant].name, suite.plants[c.plant].params);
    auto controller = reg.controllers.create(suite.controllers[c.controller].name, suite.controllers[c.controller].params);
    auto reference = reg.references.create(suite.references[c.reference].name, suite.references[c.reference].params);
    SimConfig sim;
    sim.dt_s = suite.sim.dt_s;
    sim.seed = c.seed;
    const Trace tr = simulate(*plant, *controller, *reference, sim);  // every step recorded
    EXPECT_FALSE(tr.diverged) << c.id << ": " << tr.cause;
    ASSERT_FALSE(tr.u.empty()) << c.id;
    const auto [lo, hi] = std::minmax_element(tr.u.begin(), tr.u.end());
    EXPECT_GE(*lo, -20.0) << c.id;
    EXPECT_LE(*hi, 120.0) << c.id;
    // And the stage stays within its travel of the reference: a loop that oscillates from
    // limit to limit (a gain set for li2014, say) is ok and inside the voltages, but not this.
    double worst = 0;
    for (std::size_t i = 0; i < tr.size(); ++i) worst = std::max(worst, std::abs(tr.y[i] - tr.r[i]));
    EXPECT_LT(worst, 120e-6) << c.id;
  }
}

}  // namespace
}  // namespace ctrlbench
