// Holm's and Benjamini-Hochberg's adjusted p-values: by hand on a small set, and by their
// defining error rates on simulated null p-values.
#include <algorithm>
#include <vector>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_01.hpp>
#include <gtest/gtest.h>

#include "core/stats/multiplicity.hpp"

namespace ctrlbench::stats {
namespace {

TEST(Multiplicity, HolmAndBhByHand) {
  const std::vector<double> p = {0.01, 0.04, 0.03, 0.005};
  // Holm, ascending 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1: 0.02, 0.03, 0.06, 0.04 → running max.
  const std::vector<double> holm = adjust_p_values(p, Correction::holm);
  EXPECT_DOUBLE_EQ(holm[3], 0.02);
  EXPECT_DOUBLE_EQ(holm[0], 0.03);
  EXPECT_DOUBLE_EQ(holm[2], 0.06);
  EXPECT_DOUBLE_EQ(holm[1], 0.06);  // never below a smaller p's
  // BH, m·p/rank: 0.02, 0.02, 0.04, 0.04 → running min from the top.
  const std::vector<double> bh = adjust_p_values(p, Correction::benjamini_hochberg);
  EXPECT_DOUBLE_EQ(bh[3], 0.02);
  EXPECT_DOUBLE_EQ(bh[0], 0.02);
  EXPECT_DOUBLE_EQ(bh[2], 0.04);
  EXPECT_DOUBLE_EQ(bh[1], 0.04);
  EXPECT_EQ(adjust_p_values(p, Correction::none), p);
  EXPECT_DOUBLE_EQ(adjust_p_values(std::vector<double>{0.6, 0.7}, Correction::holm)[0], 1.0);  // capped at 1
  EXPECT_THROW(adjust_p_values(std::vector<double>{0.1, -0.1}, Correction::holm), std::invalid_argument);
}

TEST(Multiplicity, WordsRoundTrip) {
  for (const Correction c : {Correction::holm, Correction::benjamini_hochberg, Correction::none}) {
    Correction back = Correction::none;
    ASSERT_TRUE(parse_correction(to_string(c), back));
    EXPECT_EQ(back, c);
  }
  Correction c = Correction::holm;
  EXPECT_FALSE(parse_correction("bonferroni", c));
}

// 1000 null tests a family, 2000 families: without a correction nearly every family has a
// false alarm at alpha = 0.05; Holm keeps the share of families with any at most alpha (3
// binomial standard deviations of slack), and BH, all nulls true, too (its FDR is then the FWER).
TEST(Multiplicity, HolmKeepsTheFamilyWiseErrorAtAlphaUnderTheNull) {
  constexpr int kFamilies = 2000, kTests = 1000;
  constexpr double kAlpha = 0.05;
  boost::random::mt19937_64 engine(20261220);
  boost::random::uniform_01<double> u;
  int any_raw = 0, any_holm = 0, any_bh = 0;
  std::vector<double> p(kTests);
  for (int f = 0; f < kFamilies; ++f) {
    for (double& x : p) x = u(engine);
    auto any_below = [&](const std::vector<double>& q) {
      return std::any_of(q.begin(), q.end(), [&](double x) { return x < kAlpha; });
    };
    any_raw += any_below(p);
    any_holm += any_below(adjust_p_values(p, Correction::holm));
    any_bh += any_below(adjust_p_values(p, Correction::benjamini_hochberg));
  }
  const double slack = 3 * std::sqrt(kAlpha * (1 - kAlpha) / kFamilies);
  EXPECT_EQ(any_raw, kFamilies);
  EXPECT_LE(any_holm / double(kFamilies), kAlpha + slack);
  EXPECT_GT(any_holm / double(kFamilies), kAlpha - slack);  // and is not needlessly blunt
  EXPECT_LE(any_bh / double(kFamilies), kAlpha + slack);
}

}  // namespace
}  // namespace ctrlbench::stats
