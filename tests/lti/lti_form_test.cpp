// Every bad input of an lti entry is refused naming the field, the value and the bound
// (docs/lti.md); each good form reads as given.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/config_error.hpp"
#include "lti/conversions.hpp"
#include "lti/lti_form.hpp"

namespace ctrlbench::lti {
namespace {

std::string refusal(const char* fields, int inputs = 1) {
  try {
    read_form(nlohmann::json::parse(fields), "lti", inputs);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(LtiForm, ImproperTransferFunctionNamesBothDegrees) {
  EXPECT_EQ(refusal(R"({"num": [1, 2, 3], "den": [1, 5]})"),
            "lti.num: degree 2 is above the denominator's 1: the transfer function is improper");
  // Leading zeros of a numerator do not count.
  EXPECT_EQ(refusal(R"({"num": [0, 2, 3], "den": [1, 5]})"), "(accepted)");
}

TEST(LtiForm, LeadingZeroDenominatorIsRefused) {
  EXPECT_EQ(refusal(R"({"num": [1], "den": [0, 1, 5]})"),
            "lti.den[0] = 0: the leading coefficient of the denominator must not be zero");
}

TEST(LtiForm, NonFiniteNumbersAreNamedWithTheirIndex) {
  nlohmann::json f = {{"num", {1.0, std::numeric_limits<double>::infinity()}}, {"den", {1.0, 2.0}}};
  EXPECT_THROW(read_form(f, "lti"), ConfigError);
  try {
    read_form(f, "lti");
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "lti.num[1] = inf is not finite");
  }
  f = {{"zeros", nlohmann::json::array()}, {"poles", {std::nan("")}}, {"gain", 1.0}};
  try {
    read_form(f, "lti");
    ADD_FAILURE() << "NaN pole accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "lti.poles[0] = nan is not finite");
  }
  // JSON text cannot spell them (the reader refuses 1e400), but a value built in code can.
  f = {{"A", {{-std::numeric_limits<double>::infinity()}}}, {"B", {{1.0}}}, {"C", {{1.0}}}, {"D", {{0.0}}}};
  try {
    read_form(f, "lti");
    ADD_FAILURE() << "-inf in A accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "lti.A[0][0] = -inf is not finite");
  }
}

TEST(LtiForm, StateSpaceSizesAreCheckedAgainstA) {
  EXPECT_EQ(refusal(R"({"A": [[1, 2]], "B": [[1]], "C": [[1]], "D": [[0]]})"), "lti.A: 1x2, not square");
  EXPECT_EQ(refusal(R"({"A": [[1, 2], [3]], "B": [[1]], "C": [[1]], "D": [[0]]})"),
            "lti.A[1]: 1 columns, expected 2 (as row 0)");
  EXPECT_EQ(refusal(R"({"A": [[1, 0], [0, 1]], "B": [[1]], "C": [[1, 0]], "D": [[0]]})"),
            "lti.B: 1x1, expected 2x1 (A's 2 states, 1 input)");
  EXPECT_EQ(refusal(R"({"A": [[1, 0], [0, 1]], "B": [[1], [0]], "C": [[1, 0], [0, 1]], "D": [[0]]})"),
            "lti.C: 2x2, expected 1x2 (one output, A's 2 states)");
  EXPECT_EQ(refusal(R"({"A": [[1, 0], [0, 1]], "B": [[1], [0]], "C": [[1, 0]], "D": [[0, 1]]})"),
            "lti.D: 1x2, expected 1x1 (one output, 1 input)");
  EXPECT_EQ(refusal(R"({"A": [[1, 0], [0, 1]], "B": [[1], [0]], "C": [[1, 0]], "D": [[0]]})", 2),
            "lti.B: 2x1, expected 2x2 (A's 2 states, 2 inputs)");
  EXPECT_EQ(refusal(R"({"A": [[1]], "B": [[1]], "C": [[1]]})"), "lti.D: missing; the A/B/C/D form needs A, B, C and D");
}

TEST(LtiForm, UnpairedComplexZeroIsRefusedNamingTheMissingConjugate) {
  EXPECT_EQ(refusal(R"({"zeros": [[-1, 2]], "poles": [-1, -2], "gain": 3})"),
            "lti.zeros[0] = [-1, 2] has no conjugate [-1, -2] in lti.zeros: a real system's complex values come in "
            "conjugate pairs");
  // A repeated pair needs two conjugates.
  EXPECT_EQ(refusal(R"({"poles": [[-1, 2], [-1, 2], [-1, -2]], "gain": 3})"),
            "lti.poles[1] = [-1, 2] has no conjugate [-1, -2] in lti.poles: a real system's complex values come in "
            "conjugate pairs");
  EXPECT_EQ(refusal(R"({"zeros": [[-1, 2], [-1, -2]], "poles": [[-1, 2], [-1, -2], -3], "gain": 3})"), "(accepted)");
  EXPECT_EQ(refusal(R"({"zeros": [-1, -2, -3], "poles": [-1, -2], "gain": 3})"),
            "lti.zeros: 3 zeros, more than the 2 poles: the system is improper");
}

TEST(LtiForm, OrderAboveTheCapNamesOrderAndCap) {
  nlohmann::json den = nlohmann::json::array({1.0});
  for (int i = 0; i < 33; ++i) den.push_back(0.5);
  EXPECT_EQ(refusal(nlohmann::json{{"num", {1.0}}, {"den", den}}.dump().c_str()),
            "lti.den: order 33 is above the cap of 32");
  den.erase(den.end() - 1);
  EXPECT_EQ(refusal(nlohmann::json{{"num", {1.0}}, {"den", den}}.dump().c_str()), "(accepted)");
}

TEST(LtiForm, ExactlyOneFormAndAllOfIt) {
  EXPECT_EQ(refusal(R"({"num": [1], "den": [1, 1], "A": [[1]], "B": [[1]], "C": [[1]], "D": [[0]]})"),
            "lti: num/den and A/B/C/D given; give exactly one of num/den, zeros/poles/gain, A/B/C/D or sos");
  EXPECT_EQ(refusal(R"({"sos": [[1, 0, 0, 1, 0.5, 0]], "gain": 2})"),
            "lti: zeros/poles/gain and sos given; give exactly one of num/den, zeros/poles/gain, A/B/C/D or sos");
  EXPECT_EQ(refusal("{}"), "lti: no form given; give exactly one of num/den, zeros/poles/gain, A/B/C/D or sos");
  EXPECT_EQ(refusal(R"({"num": [1]})"), "lti.den: missing; the num/den form needs both");
  EXPECT_EQ(refusal(R"({"num": [1], "den": [1, 2]})", 2), "lti: 2 inputs need the A/B/C/D form, got num/den");
}

TEST(LtiForm, SectionsInSciPysLayoutIncludingFirstOrderOnes) {
  EXPECT_EQ(refusal(R"({"sos": [[1, 2, 3, 0, 1, 0.5]]})"),
            "lti.sos[0]: numerator degree 2 is above the denominator's 1: the section is improper");
  EXPECT_EQ(refusal(R"({"sos": [[1, 2, 3, 0, 0, 0]]})"), "lti.sos[0]: a0, a1 and a2 are all 0: no denominator");
  EXPECT_EQ(refusal(R"({"sos": [[1, 2, 3, 1, 0.5]]})"), "lti.sos[0]: 5 columns, expected 6");
  // SciPy's first-order section (b0 + b1 z^-1)/(1 + a1 z^-1) is one state, not two.
  const Form f = read_form(nlohmann::json::parse(R"({"sos": [[2, 1, 0, 1, -0.5, 0], [1, 0, 0.25, 1, 0.1, 0.2]]})"), "lti");
  EXPECT_EQ(order_of(f), 3);
}

TEST(LtiForm, EachFormReadsAsGiven) {
  const Form tf = read_form(nlohmann::json::parse(R"({"num": [2, 1], "den": [1, 3, 2]})"), "lti");
  ASSERT_TRUE(std::holds_alternative<TransferFunction>(tf));
  EXPECT_EQ(order_of(tf), 2);
  const Form zpk = read_form(nlohmann::json::parse(R"({"zeros": [-0.5], "poles": [-1, -2], "gain": 2})"), "lti");
  EXPECT_EQ(std::get<Zpk>(zpk).gain, 2.0);
  const Form ss = read_form(nlohmann::json::parse(R"({"A": [[0, 1], [-2, -3]], "B": [[0], [1]], "C": [[1, 2]], "D": [[0]]})"), "lti");
  EXPECT_EQ(std::get<StateSpace>(ss).a(1, 0), -2.0);
}

}  // namespace
}  // namespace ctrlbench::lti
