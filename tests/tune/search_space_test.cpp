// The search space's coordinates: the ends of a range at 0 and 1, a log axis's middle at the
// geometric mean, a linear one's at the arithmetic mean, and coordinate() the inverse of value().
#include <cmath>

#include <gtest/gtest.h>

#include "tune/search_space.hpp"

namespace ctrlbench::tune {
namespace {

TEST(SearchSpace, LogAndLinearAxesMapTheUnitIntervalOntoTheirRanges) {
  const SearchSpace s({{"kp", 1e3, 1e7, TuneScale::log}, {"phi", -2, 6, TuneScale::linear}});
  EXPECT_EQ(s.value(0, 0.0), 1e3);
  EXPECT_EQ(s.value(0, 1.0), 1e7);
  EXPECT_NEAR(s.value(0, 0.5), 1e5, 1e5 * 1e-12);
  EXPECT_NEAR(s.value(0, 0.25), 1e4, 1e4 * 1e-12);
  EXPECT_EQ(s.value(1, 0.0), -2.0);
  EXPECT_EQ(s.value(1, 0.5), 2.0);
  EXPECT_EQ(s.value(1, 1.0), 6.0);
  for (const double z : {0.0, 0.1, 0.37, 0.5, 0.99, 1.0}) {
    EXPECT_NEAR(s.coordinate(0, s.value(0, z)), z, 1e-12);
    EXPECT_NEAR(s.coordinate(1, s.value(1, z)), z, 1e-12);
  }
  // Outside the range: clamped to the nearer end.
  EXPECT_EQ(s.coordinate(0, 0.0), 0.0);
  EXPECT_EQ(s.coordinate(0, 1e9), 1.0);
  EXPECT_EQ(s.value(1, 7.0), 6.0);
  const auto p = s.params({0.5, 1.0});
  EXPECT_NEAR(p.at("kp").get<double>(), 1e5, 1e-7);
  EXPECT_EQ(p.at("phi").get<double>(), 6.0);
}

}  // namespace
}  // namespace ctrlbench::tune
