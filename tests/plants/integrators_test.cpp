// The exact discretisation against Boost.Odeint: two independent methods, one answer.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "plant_fixtures.hpp"
#include "plants/second_order_plant.hpp"

namespace ctrlbench {
namespace {

// Drives two plants with the same input and returns max |x_a − x_b| / max |x_a|.
double max_relative_gap(SampledPlant& a, SampledPlant& b, double Ts, double duration) {
  const auto n = static_cast<int>(std::lround(duration / Ts));
  double gap = 0, scale = 0;
  for (int i = 0; i < n; ++i) {
    const double t = i * Ts;
    const double u = 3.0 + 5.0 * std::sin(2 * std::numbers::pi * 700.0 * t) +
                     2.0 * std::sin(2 * std::numbers::pi * 2300.0 * t);
    a.apply(u);
    b.apply(u);
    gap = std::max(gap, std::abs(a.plant().position() - b.plant().position()));
    scale = std::max(scale, std::abs(a.plant().position()));
  }
  return gap / scale;
}

TEST(Integrators, ExactMatchesDopri5OnLi2014Over10ms) {
  const double Ts = 1e-6;
  auto exact = testing::make_plant("li2014", {{"integrator", "exact"}}, Ts);
  auto ode = testing::make_plant("li2014", {{"integrator", "odeint_dopri5"}}, Ts);
  EXPECT_EQ(exact->plant().integrator(), "exact");
  EXPECT_EQ(ode->plant().integrator(), "odeint_dopri5");
  EXPECT_LE(max_relative_gap(*exact, *ode, Ts, 10e-3), 1e-7);
}

TEST(Integrators, ExactMatchesDopri5WithEveryDisturbance) {
  // Constant, a step between two sample instants, and a sine: each exact in the ZOH map.
  const nlohmann::json d = {{"a1", 3e3}, {"a0", 4e6}, {"b", 8.0}, {"dist_const_m_s2", 2.0},
                            {"dist_step_m_s2", -5.0}, {"dist_step_time_s", 3.3333e-3},
                            {"dist_sine_m_s2", 4.0}, {"dist_sine_hz", 900.0}, {"dist_sine_phase_rad", 0.3}};
  nlohmann::json de = d, dd = d;
  de["integrator"] = "exact";
  dd["integrator"] = "odeint_dopri5";
  const double Ts = 1e-5;
  auto exact = testing::make_plant("linear2", de, Ts);
  auto ode = testing::make_plant("linear2", dd, Ts);
  EXPECT_LE(max_relative_gap(*exact, *ode, Ts, 10e-3), 1e-7);
}

TEST(Integrators, ExactMatchesRosenbrockOnTheStiffLiteralReading) {
  // Poles ≈ −49.6 and −3.0e10 1/s: an explicit method would need steps below 1e-10 s.
  const double Ts = 1e-7;
  auto exact = testing::make_plant("li2014_literal", {{"integrator", "exact"}}, Ts);
  auto ode = testing::make_plant("li2014_literal", {{"integrator", "odeint_rosenbrock4"}}, Ts);
  EXPECT_LE(max_relative_gap(*exact, *ode, Ts, 1e-3), 1e-6);
}

TEST(Integrators, AmplifierDopriAndRosenbrockAgree) {
  const double Ts = 1e-6;
  auto a = testing::make_plant("li2014", {{"amplifier_bandwidth_hz", 2e4}, {"integrator", "odeint_dopri5"}}, Ts);
  auto b = testing::make_plant("li2014", {{"amplifier_bandwidth_hz", 2e4}, {"integrator", "odeint_rosenbrock4"}}, Ts);
  EXPECT_LE(max_relative_gap(*a, *b, Ts, 5e-3), 1e-6);
}

TEST(Integrators, FastAmplifierApproachesTheIdealOne) {
  const double Ts = 1e-6;
  auto ideal = testing::make_plant("li2014", nullptr, Ts);
  auto fast = testing::make_plant("li2014", {{"amplifier_bandwidth_hz", 1e8}}, Ts);
  EXPECT_EQ(fast->plant().integrator(), "odeint_dopri5");
  // The amplifier lags by 1/(2π·1e8) s ≈ 1.6 ns, 0.16 % of a period.
  EXPECT_LE(max_relative_gap(*ideal, *fast, Ts, 5e-3), 1e-2);
}

TEST(Integrators, AutoPicksRosenbrockForTheStiffPlantWithAmplifier) {
  auto p = testing::make_plant("li2014_literal", {{"amplifier_bandwidth_hz", 1e5}}, 1e-8);
  EXPECT_EQ(p->plant().integrator(), "odeint_rosenbrock4");
  auto q = testing::make_plant("li2014_literal", nullptr, 1e-8);
  EXPECT_EQ(q->plant().integrator(), "exact");
}

TEST(Integrators, ExactWithAnAmplifierNeedsTheClosedFormOfBoucWen) {
  // Exact with a first-order amplifier takes h's jump over u_a's monotone path in a period,
  // the n = 1 closed form; another n is an error naming it (the comparison with Odeint is in
  // plant_config_test.cpp, on the nanopositioner).
  auto p = testing::make_plant("li2014", {{"amplifier_bandwidth_hz", 1e4}, {"integrator", "exact"}}, 1e-6);
  EXPECT_EQ(p->plant().integrator(), "exact");
  try {
    testing::plants().create("li2014", {{"amplifier_bandwidth_hz", 1e4}, {"integrator", "exact"}, {"n", 2.0}});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("n = 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ctrlbench
