// Every registered controller refuses each bad value of its declared parameters, naming the
// parameter and the value, and accepts the values just inside each end of its ranges
// (tests/common/bad_params.hpp works them out from the declarations): a controller added
// later is covered by itself.
#include <memory>

#include <gtest/gtest.h>

#include "../common/bad_params.hpp"
#include "../common/test_controllers.hpp"
#include "controller_fixtures.hpp"
#include "registry_names.hpp"

namespace ctrlbench {
namespace {

class EveryControllersParameters : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryControllersParameters, RefusesEachBadValueByNameAndValue) {
  // Two unknown names at least, whatever the controller declares. lti's values are given
  // together (dt with domain z, anti_windup_gain with back_calculation): checked against the
  // declaration alone, its combinations in tests/controllers/lti_controller_test.cpp.
  EXPECT_GE(testing::check_bad_params(testing::registries().controllers, GetParam(), GetParam() != "lti"), 2);
}

INSTANTIATE_TEST_SUITE_P(Builtins, EveryControllersParameters, ::testing::ValuesIn(testing::builtin_controller_names()),
                         testing::param_name);

// The checker on a controller that declares a parameter of every kind and a range of every
// shape a new controller may declare: each refusal and acceptance it knows is tried.
TEST(BadParamsChecker, TriesEveryKindOfDeclaration) {
  ControllerRegistry registry("controller");
  registry.add({"every_kind",
                "one parameter of each kind",
                {ParamSpec::number("gain", 0.5, "V/m", Range::closed(-1.0, 1.0), "closed at both ends, with a unit"),
                 ParamSpec::number("order", 1.0, "", Range::at_least(1.0), "closed below at 1, open above"),
                 ParamSpec::number("share", 0.5, "", Range::open(0.0, 1.0), "open at both ends"),
                 ParamSpec::number("offset", 0.0, "m", Range::any(), "no finite end"),
                 ParamSpec::integer("count", 10, Range::closed(1, 1e6), "an integer closed at both ends"),
                 ParamSpec::boolean("flag", false, "a boolean"),
                 ParamSpec::choice("mode", "a", {"a", "b"}, "a choice"),
                 ParamSpec::array("coefficients", nullptr, "", "an array")},
                [](const ParamValues&) { return std::make_unique<testing::ConstantController>(0.0); }});
  // 2 unknown names; gain 2 outside + 2 inside + NaN, +-inf + a string; order 1 + 1 + 3 + 1;
  // share 2 + 2 + 3 + 1; offset 3 + 1; count 2 + 2 + 3 + a string + 1.5; flag 2; mode 3 + 1;
  // coefficients a number, an array of a string, an array too deep.
  EXPECT_EQ(testing::check_bad_params(registry, "every_kind"), 2 + 8 + 6 + 8 + 4 + 9 + 2 + 4 + 3);
}

}  // namespace
}  // namespace ctrlbench
