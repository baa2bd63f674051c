#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "framework/params.hpp"

namespace ctrlbench {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const ParamSpecs& specs() {
  static const ParamSpecs s = {
      ParamSpec::number("lambda", 0.85, "", Range::open(0.5, 1.0), "TSM exponent"),
      ParamSpec::number("tau", 0.01, "s", Range::positive(), "filter time constant"),
      ParamSpec::integer("count", 3, Range::closed(1, 10), "a count"),
      ParamSpec::boolean("feedforward", false, "use feedforward"),
      ParamSpec::choice("variant", "consistent", {"consistent", "as_printed"}, "reading"),
  };
  return s;
}

std::string error_of(const nlohmann::json& given) {
  try {
    validate_params(specs(), given, "tsm");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Params, DefaultsFillEveryDeclaredName) {
  const ParamValues v = validate_params(specs(), nullptr, "tsm");
  EXPECT_DOUBLE_EQ(v.number("lambda"), 0.85);
  EXPECT_EQ(v.integer("count"), 3);
  EXPECT_FALSE(v.flag("feedforward"));
  EXPECT_EQ(v.choice("variant"), "consistent");
  EXPECT_FALSE(v.given("tau"));
  EXPECT_EQ(v.to_json().size(), specs().size());
}

TEST(Params, GivenValuesOverrideDefaults) {
  const ParamValues v = validate_params(
      specs(), {{"lambda", 0.7}, {"count", 5}, {"feedforward", true}, {"variant", "as_printed"}}, "tsm");
  EXPECT_DOUBLE_EQ(v.number("lambda"), 0.7);
  EXPECT_EQ(v.integer("count"), 5);
  EXPECT_TRUE(v.flag("feedforward"));
  EXPECT_EQ(v.choice("variant"), "as_printed");
  EXPECT_TRUE(v.given("lambda"));
}

TEST(Params, OutOfRangeNamesFieldValueAndRange) {
  EXPECT_THAT(error_of({{"lambda", 1.2}}),
              AllOf(HasSubstr("tsm.lambda"), HasSubstr("1.2"), HasSubstr("(0.5, 1)")));
  EXPECT_THAT(error_of({{"tau", -0.01}}),
              AllOf(HasSubstr("tsm.tau"), HasSubstr("-0.01"), HasSubstr("(0, inf)"), HasSubstr(" s")));
  EXPECT_THAT(error_of({{"count", 11}}), AllOf(HasSubstr("tsm.count"), HasSubstr("[1, 10]")));
}

TEST(Params, OpenBoundIsExcluded) {
  EXPECT_THAT(error_of({{"lambda", 0.5}}), HasSubstr("outside"));
  EXPECT_THAT(error_of({{"lambda", 1.0}}), HasSubstr("outside"));
}

TEST(Params, NanIsRejected) {
  EXPECT_THAT(error_of({{"tau", std::nan("")}}), AllOf(HasSubstr("tsm.tau"), HasSubstr("nan")));
}

TEST(Params, UnknownKeyListsKnownOnes) {
  EXPECT_THAT(error_of({{"lamda", 0.8}}),
              AllOf(HasSubstr("unknown parameter 'lamda'"), HasSubstr("lambda, tau, count")));
}

TEST(Params, AnArrayIsGivenOrDefaultedOrAbsentAndItsShapeIsChecked) {
  const ParamSpecs arrays = {ParamSpec::array("num", nlohmann::json::array({1.0, 2.0}), "", "a polynomial"),
                             ParamSpec::array("A", nullptr, "", "a matrix, read only where given")};
  const ParamValues defaults = validate_params(arrays, nullptr, "lti");
  EXPECT_EQ(defaults.array("num"), nlohmann::json::array({1.0, 2.0}));
  EXPECT_TRUE(defaults.array("A").is_null());
  EXPECT_FALSE(defaults.given("A"));
  EXPECT_TRUE(defaults.to_json().at("A").is_null());
  const nlohmann::json matrix = nlohmann::json::parse("[[1, 0.5], [-2, 3e-9]]");
  const ParamValues given = validate_params(arrays, {{"A", matrix}}, "lti");
  EXPECT_EQ(given.array("A"), matrix);
  EXPECT_TRUE(given.given("A"));
  EXPECT_EQ(given.to_json().at("A"), matrix);
  try {
    validate_params(arrays, {{"A", nlohmann::json::parse("[[1, true]]")}}, "lti");
    ADD_FAILURE() << "a boolean in a matrix was accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "lti.A: expected an array of numbers (or of such arrays, 3 levels at most), got array [[1,true]]");
  }
  EXPECT_EQ(ParamSpec::array("x", nullptr, "", "none").default_json(), nlohmann::json());
  EXPECT_EQ(arrays[0].type_name(), "array");
  EXPECT_THROW(check_specs({ParamSpec::array("x", nlohmann::json::array({"a"}), "", "bad default")}, "lti"), ConfigError);
}

TEST(Params, WrongTypesAreNamed) {
  EXPECT_THAT(error_of({{"tau", "fast"}}),
              AllOf(HasSubstr("tsm.tau"), HasSubstr("expected a number in s"), HasSubstr("\"fast\"")));
  EXPECT_THAT(error_of({{"count", 2.5}}), HasSubstr("expected an integer"));
  EXPECT_THAT(error_of({{"feedforward", 1}}), HasSubstr("expected a boolean"));
  EXPECT_THAT(error_of({{"variant", "typo"}}),
              AllOf(HasSubstr("\"typo\""), HasSubstr("consistent|as_printed")));
  EXPECT_THAT(error_of(nlohmann::json::array()), HasSubstr("must be a JSON object"));
}

TEST(Params, RequireInNamesTheBound) {
  try {
    require_in("plant.Ts", -1e-8, Range::positive(), "s");
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "plant.Ts = -1e-08 is outside the allowed range (0, inf) s");
  }
  EXPECT_NO_THROW(require_in("x", 0.0, Range::non_negative()));
  EXPECT_THROW(require_in("x", std::numeric_limits<double>::infinity(), Range::any()), ConfigError);
}

TEST(Params, ATuningRangeIsDeclaredOnlyInsideTheAllowedOneAndListed) {
  const ParamSpec kp = ParamSpec::number("kp", 1.0, "V/m", Range::non_negative(), "gain").tunable(1e2, 1e8, TuneScale::log);
  ASSERT_TRUE(kp.tune.has_value());
  EXPECT_EQ(kp.tune->to_string(), "[100, 1e+08] log");
  EXPECT_THAT(describe_params({kp}), HasSubstr("tunable, declared range [100, 1e+08] log"));
  // Every parameter says whether a tuner may search it: a number without a declared range only
  // with a range given, anything else never.
  EXPECT_THAT(describe_params({ParamSpec::number("tau", 1.0, "s", Range::positive(), "t")}),
              HasSubstr("tunable (no declared range: give min and max)"));
  EXPECT_THAT(describe_params({ParamSpec::boolean("ff", false, "f")}), HasSubstr("(boolean)  default false  not tunable"));
  EXPECT_FALSE(specs()[0].tune.has_value());
  auto bad = [](double lo, double hi, TuneScale s) {
    return [=] { (void)ParamSpec::number("x", 1.0, "", Range::non_negative(), "x").tunable(lo, hi, s); };
  };
  EXPECT_THROW(bad(0, 1, TuneScale::log)(), std::logic_error);      // log through 0
  EXPECT_THROW(bad(2, 1, TuneScale::linear)(), std::logic_error);   // empty
  EXPECT_THROW(bad(-1, 1, TuneScale::linear)(), std::logic_error);  // outside [0, inf)
  EXPECT_NO_THROW(bad(0, 1, TuneScale::linear)());
  EXPECT_THROW((void)ParamSpec::boolean("b", false, "b").tunable(0, 1, TuneScale::linear), std::logic_error);
}

}  // namespace
}  // namespace ctrlbench
