#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bench/builtins.hpp"
#include "controllers/open_loop.hpp"
#include "metrics/loop_health.hpp"
#include "references/waveforms.hpp"
#include "sim/simulate.hpp"

namespace ctrlbench {
namespace {

std::unique_ptr<OpenLoopInput> constant_input(double volts) {
  return std::make_unique<OpenLoopInput>(std::make_unique<StepReference>(volts, 0.0, 0.0, 1.0));
}

TEST(Simulate, RecordsDecimatedRowsAndCountsSteps) {
  const Registries reg = builtin_registries();
  auto plant = reg.plants.create("li2014", nullptr);
  auto input = constant_input(1.0);
  const StepReference ref(1e-6, 0.0, 0.0, 1e-3);
  SimConfig sim;
  sim.dt_s = 1e-6;
  sim.decimation = 7;
  const Trace tr = simulate(*plant, *input, ref, sim);
  EXPECT_EQ(tr.steps, 1000);
  EXPECT_EQ(tr.size(), 143u);  // ceil(1000 / 7)
  EXPECT_DOUBLE_EQ(tr.t[1], 7e-6);
  EXPECT_DOUBLE_EQ(tr.u[5], 1.0);
  EXPECT_FALSE(tr.diverged);
  std::ostringstream csv;
  tr.write_csv(csv);
  EXPECT_THAT(csv.str(), ::testing::StartsWith("t_s,r_m,y_m,e_m,u_v\n0,"));
}

TEST(Simulate, MetricsAreOfTheTruePositionNotOfTheSensorsReading) {
  // Open loop, the input does not depend on the measurement: the true position is the same
  // with a noisy, quantised sensor as with the ideal one, and so must the metrics be. Noise
  // of 20 nm would otherwise dominate the RMSE and max |e| of these errors of some 100 nm.
  const Registries reg = builtin_registries();
  auto reference = reg.references.create("sine_100hz", nullptr);
  const Reference& ref = *reference;
  SimConfig sim;
  sim.dt_s = 1e-7;
  sim.duration_s = 2e-3;
  sim.seed = 3;
  auto run = [&](const nlohmann::json& sensor) {
    auto plant = reg.plants.create("li2014", sensor);
    auto input = constant_input(0.6);
    MetricsAccumulator acc(metrics_config(ref, sim.dt_s, step_count(sim, ref)));
    const Trace tr = simulate(*plant, *input, ref, sim, &acc);
    return std::make_pair(tr, acc.finish());
  };
  const auto [ideal_trace, ideal] = run(nullptr);
  const auto [noisy_trace, noisy] = run({{"noise_std_m", 2e-8}, {"quantum_m", 1e-9}});
  EXPECT_EQ(noisy_trace.y, ideal_trace.y);
  EXPECT_EQ(noisy, ideal);
  EXPECT_EQ(ideal, trace_metrics(ideal_trace, ref));  // the trace's y is the true position too
}

TEST(Simulate, ADivergingRunIsAResultNotAnError) {
  const Registries reg = builtin_registries();
  auto plant = reg.plants.create("linear2", nullptr);
  auto input = constant_input(1e12);  // drives |y| far beyond the 1 m bound
  const StepReference ref(0.0, 0.0, 0.0, 1e-2);
  SimConfig sim;
  sim.dt_s = 1e-5;
  const Trace tr = simulate(*plant, *input, ref, sim);
  EXPECT_TRUE(tr.diverged);
  EXPECT_LT(tr.steps, 1000);
  EXPECT_GT(tr.diverged_at_s, 0.0);
}

// Returns 1 V, then NaN from step `bad_from` on.
class NanAfter final : public Controller {
 public:
  explicit NanAfter(int bad_from) : bad_from_(bad_from) {}
  void reset(const NominalModel&, double) override { k_ = 0; }
  double step(const Sample&) noexcept override { return k_++ < bad_from_ ? 1.0 : std::nan(""); }

 private:
  int bad_from_, k_ = 0;
};

TEST(Simulate, ANonFiniteControllerOutputIsDivergenceWithItsCause) {
  const Registries reg = builtin_registries();
  // With amplifier limits the actuator would not let the NaN through to the plant's state:
  // the loop has to see it itself.
  auto plant = reg.plants.create("li2014", {{"u_min_v", -10.0}, {"u_max_v", 10.0}});
  NanAfter controller(40);
  const StepReference ref(1e-6, 0.0, 0.0, 1e-3);
  SimConfig sim;
  sim.dt_s = 1e-6;
  const Trace tr = simulate(*plant, controller, ref, sim);
  EXPECT_TRUE(tr.diverged);
  EXPECT_EQ(tr.cause, "controller output not finite");
  EXPECT_EQ(tr.steps, 40);
  EXPECT_DOUBLE_EQ(tr.diverged_at_s, 40e-6);
  EXPECT_TRUE(std::isfinite(plant->plant().position()));
}

TEST(Simulate, SaturationCountsTheCommandAtALimitNotOnlyTheActuatorsCut) {
  // A command exactly on the limit (a controller that clamps itself) is saturated though the
  // actuator passes it unchanged; one inside is not; one beyond is cut.
  const Registries reg = builtin_registries();
  for (const auto& [volts, want] : {std::pair{5.0, 1.0}, std::pair{4.9, 0.0}, std::pair{6.0, 1.0}, std::pair{-2.0, 1.0}}) {
    auto plant = reg.plants.create("li2014", {{"u_min_v", -2.0}, {"u_max_v", 5.0}});
    auto input = constant_input(volts);
    const StepReference ref(0.0, 0.0, 0.0, 1e-4);
    SimConfig sim;
    sim.dt_s = 1e-6;
    MetricsAccumulator acc(metrics_config(ref, sim.dt_s, step_count(sim, ref)));
    simulate(*plant, *input, ref, sim, &acc);
    EXPECT_EQ(acc.finish().at("saturation_fraction"), want) << volts << " V";
  }
}

TEST(Simulate, SaturationCountsTheSlewLimitsCutFarInsideTheVoltageLimits) {
  // 0.95 V from rest through 0.1 V a step (1e5 V/s at 1 us): the applied voltage ramps
  // 0.1, 0.2, ..., 0.9 and reaches 0.95 at the tenth step, so 9 of the 100 steps are cut, all
  // by the slew limit (the voltage limits are ±10 V). At 1e3 V/s every step is cut, and the
  // run's status says so.
  const Registries reg = builtin_registries();
  for (const auto& [slew, want] : {std::pair{1e5, 0.09}, std::pair{1e3, 1.0}}) {
    auto plant = reg.plants.create("li2014", {{"u_min_v", -10.0}, {"u_max_v", 10.0}, {"slew_v_per_s", slew}});
    auto input = constant_input(0.95);
    const StepReference ref(0.0, 0.0, 0.0, 1e-4);
    SimConfig sim;
    sim.dt_s = 1e-6;
    MetricsAccumulator acc(metrics_config(ref, sim.dt_s, step_count(sim, ref)));
    const Trace tr = simulate(*plant, *input, ref, sim, &acc);
    ASSERT_EQ(tr.size(), 100u);
    const auto cut = std::count_if(tr.u.begin(), tr.u.end(), [](double u) { return u != 0.95; });
    EXPECT_EQ(static_cast<double>(cut) / 100.0, want) << slew << " V/s";
    EXPECT_LT(*std::max_element(tr.u.begin(), tr.u.end()), 10.0);
    const Metrics m = acc.finish();
    EXPECT_DOUBLE_EQ(m.at("saturation_fraction"), want) << slew << " V/s";
    EXPECT_EQ(run_status(false, "", m, 1.0).status, want > 0.5 ? "saturated" : "ok") << slew << " V/s";
  }
}

TEST(Simulate, BadConfigurationFailsBeforeTheLoop) {
  const Registries reg = builtin_registries();
  auto plant = reg.plants.create("li2014", nullptr);
  auto input = constant_input(1.0);
  const StepReference ref(1e-6, 0.0, 0.0, 1e-3);
  SimConfig sim;
  sim.dt_s = -1e-8;
  EXPECT_THROW(simulate(*plant, *input, ref, sim), ConfigError);
  sim.dt_s = 1e-6;
  sim.decimation = 0;
  EXPECT_THROW(simulate(*plant, *input, ref, sim), ConfigError);
}

TEST(Simulate, DurationDefaultsToTheReferences) {
  const Registries reg = builtin_registries();
  auto plant = reg.plants.create("li2014", nullptr);
  auto input = constant_input(0.0);
  auto ref = reg.references.create("sine_50hz", nullptr);
  SimConfig sim;
  sim.dt_s = 1e-5;
  EXPECT_EQ(step_count(sim, *ref), 4000);  // two periods of 20 ms
  sim.duration_s = 1e-3;
  EXPECT_EQ(step_count(sim, *ref), 100);
}

}  // namespace
}  // namespace ctrlbench
