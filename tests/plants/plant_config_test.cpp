// Plant configuration: presets and the errors a user sees.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plant_fixtures.hpp"

namespace ctrlbench {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string error_of(const std::string& name, const nlohmann::json& params, double Ts = 1e-8) {
  try {
    testing::make_plant(name, params, Ts);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

Eigen::Vector2d pole_magnitudes(const NominalModel& m) {
  Eigen::Matrix2d a;
  a << 0, 1, -m.a0, -m.a1;
  Eigen::Vector2d p = a.eigenvalues().cwiseAbs();
  std::sort(p.data(), p.data() + 2);
  return p;
}

TEST(PlantPresets, Li2014ReadsTable1AsCoefficients) {
  auto p = testing::make_plant("li2014", nullptr, 1e-8);
  const NominalModel m = p->nominal();
  EXPECT_DOUBLE_EQ(m.a1, 1.2315e4);
  EXPECT_DOUBLE_EQ(m.a0, 1.2225e6);
  EXPECT_DOUBLE_EQ(m.b, 1.7339e-6 * 1.2225e6);
  const Eigen::Vector2d poles = pole_magnitudes(m);
  EXPECT_NEAR(poles(0), 100.07, 0.05);   // design.md §5: ≈ −100 and ≈ −12 215 1/s
  EXPECT_NEAR(poles(1), 12215, 1.0);
  EXPECT_TRUE(std::isinf(m.u_max));    // the paper bounds no voltage
}

TEST(PlantPresets, Li2014LiteralIsStiff) {
  auto p = testing::make_plant("li2014_literal", nullptr, 1e-8);
  const Eigen::Vector2d poles = pole_magnitudes(p->nominal());
  EXPECT_NEAR(poles(0), 49.6, 0.1);
  EXPECT_NEAR(poles(1), 3.011e10, 0.001e10);
}

TEST(PlantPresets, Nanopositioner100umIsTheIssuesStage) {
  auto p = testing::make_plant("nanopositioner_100um", nullptr, 50e-6);
  const NominalModel m = p->nominal();
  const double w = 2 * std::numbers::pi * 750.0;
  // A complex pair at |p| = ω, Re p = −ζω: f1 = 750 Hz, ζ = 0.01.
  Eigen::Matrix2d a;
  a << 0, 1, -m.a0, -m.a1;
  const Eigen::Vector2cd poles = a.eigenvalues();
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(std::abs(poles(i)), w, 1e-9 * w);
    EXPECT_NEAR(-poles(i).real() / std::abs(poles(i)), 0.01, 1e-12);
  }
  EXPECT_NEAR(m.b / m.a0, 1.02e-6, 1e-18);  // static gain k
  EXPECT_EQ(m.u_min, -20.0);
  EXPECT_EQ(m.u_max, 120.0);
  // A first-order amplifier makes u a state, integrated exactly (see the next test).
  EXPECT_EQ(p->plant().integrator(), "exact");

  const auto& entry = testing::plants().get("nanopositioner_100um");
  auto spec = [&](const std::string& name) -> const ParamSpec& {
    return *std::find_if(entry.specs.begin(), entry.specs.end(), [&](const ParamSpec& s) { return s.name == name; });
  };
  EXPECT_EQ(spec("alpha").default_number, 0.25);
  EXPECT_EQ(spec("beta").default_number, 0.015);
  EXPECT_EQ(spec("gamma").default_number, 0.004);
  EXPECT_EQ(spec("d").default_number, 1.02e-6);
  EXPECT_EQ(spec("slew_v_per_s").default_number, 5e4);
  EXPECT_EQ(spec("amplifier_bandwidth_hz").default_number, 1e4);
  EXPECT_EQ(spec("noise_std_m").default_number, 1e-9);
  EXPECT_NEAR(spec("quantum_m").default_number, 0.4578e-9, 0.0001e-9);  // 120 µm / 2^18
  EXPECT_EQ(spec("delay_samples").default_number, 1.0);
  EXPECT_EQ(spec("velocity").default_choice, "filtered_difference");
  // Every value it sets says where it comes from: published or assumed.
  int sourced = 0;
  for (const ParamSpec& s : entry.specs) {
    if (s.description.find("[nanopositioner_100um: ") == std::string::npos) continue;
    ++sourced;
    EXPECT_TRUE(s.description.find("published") != std::string::npos ||
                s.description.find("assumed") != std::string::npos ||
                s.description.find("calibrated") != std::string::npos ||
                s.description.find("same estimate") != std::string::npos)
        << s.name << ": " << s.description;
  }
  EXPECT_EQ(sourced, 18);
}

TEST(PlantPresets, ExactAmplifierAgreesWithOdeint) {
  // The exact integrator with a first-order amplifier against Dormand-Prince at 1e-11 on the
  // full state [x, ẋ, h, u_a], driven by a 40 Hz sine of 0..100 V held at 20 kHz (the slew
  // limit on, 2.5 V a period): they differ only in when, within a period, h's change acts on
  // x (the secant), which leaves the positions within 0.5 nm over 60 µm of travel, and the
  // resonance's ringing after each held step too.
  auto exact = testing::make_plant("nanopositioner_100um", {{"noise_std_m", 0.0}, {"quantum_m", 0.0}}, 50e-6);
  auto ode = testing::make_plant("nanopositioner_100um",
                                 {{"noise_std_m", 0.0}, {"quantum_m", 0.0}, {"integrator", "odeint_dopri5"}}, 50e-6);
  double worst = 0, range = 0;
  for (int k = 0; k < 2000; ++k) {
    const double u = 50.0 * (1 - std::cos(2 * std::numbers::pi * 40.0 * k * 50e-6));
    exact->apply(u);
    ode->apply(u);
    worst = std::max(worst, std::abs(exact->plant().position() - ode->plant().position()));
    range = std::max(range, std::abs(ode->plant().position()));
  }
  EXPECT_GT(range, 60e-6);
  EXPECT_LT(worst, 0.5e-9);
}

TEST(PlantPresets, Nanopositioner100umMeasuresWithOneSampleDelayAndQuantisation) {
  // Noise off to see the delay and the quantiser alone: the reading at k is the position at
  // k − 1, on the 18-bit grid.
  auto p = testing::make_plant("nanopositioner_100um", {{"noise_std_m", 0.0}}, 50e-6);
  const double q = 120e-6 / (1 << 18);
  std::vector<double> truth;
  for (int k = 0; k < 200; ++k) {
    truth.push_back(p->plant().position());
    const double y = p->measure().y;
    if (k >= 1) {
      EXPECT_NEAR(y, truth[k - 1], q / 2 + 1e-18);
      EXPECT_NEAR(std::remainder(y, q), 0.0, 1e-9 * q);
    }
    p->apply(10.0);
  }
}

TEST(PlantPresets, PresetParametersCanBeOverridden) {
  auto p = testing::make_plant("li2014", {{"u_max_v", 150.0}, {"u_min_v", -30.0}}, 1e-8);
  EXPECT_DOUBLE_EQ(p->nominal().u_max, 150.0);
  EXPECT_DOUBLE_EQ(p->nominal().u_min, -30.0);
}

TEST(PlantConfig, ErrorsNameFieldValueAndRange) {
  EXPECT_THAT(error_of("li2014", {{"alpha", -0.2}}),
              AllOf(HasSubstr("li2014.alpha"), HasSubstr("-0.2"), HasSubstr("(0, inf)")));
  EXPECT_THAT(error_of("li2014", {{"gamma", 0.05}}),
              AllOf(HasSubstr("bouc_wen.gamma"), HasSubstr("0.05"), HasSubstr("[-0.0364, 0.0364]")));
  EXPECT_THAT(error_of("li2014", {{"k", std::nan("")}}), AllOf(HasSubstr("li2014.k"), HasSubstr("nan")));
  EXPECT_THAT(error_of("li2014", {{"alhpa", 0.3}}),
              AllOf(HasSubstr("unknown parameter 'alhpa'"), HasSubstr("alpha")));
  EXPECT_THAT(error_of("li2014", {{"alpha", "0.3"}}),
              AllOf(HasSubstr("li2014.alpha"), HasSubstr("expected a number"), HasSubstr("string")));
  EXPECT_THAT(error_of("li2014", nullptr, -1e-8),
              AllOf(HasSubstr("Ts"), HasSubstr("-1e-08"), HasSubstr("(0, inf) s")));
  EXPECT_THAT(error_of("li2014", {{"integrator", "euler"}}),
              AllOf(HasSubstr("li2014.integrator"), HasSubstr("\"euler\""), HasSubstr("exact")));
  EXPECT_THAT(error_of("pea", nullptr), AllOf(HasSubstr("unknown plant 'pea'"), HasSubstr("li2014")));
}

TEST(PlantConfig, Linear2TakesOneFormOfParameters) {
  EXPECT_THAT(error_of("linear2", {{"xi", 0.5}, {"wn", 100.0}}), HasSubstr("linear2.k is missing"));
  EXPECT_THAT(error_of("linear2", {{"xi", 0.5}, {"wn", 100.0}, {"k", 1e-6}, {"a1", 3.0}}),
              HasSubstr("linear2.a1 cannot be combined"));
}

}  // namespace
}  // namespace ctrlbench
