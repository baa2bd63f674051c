// Plant configuration: presets and the errors a user sees.
#include <cmath>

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
