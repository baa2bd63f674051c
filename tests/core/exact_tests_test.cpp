// Fisher's and McNemar's exact tests against SciPy 1.10.1 (scipy.stats.fisher_exact and
// binomtest(k, n, 0.5), two-sided), computed once with Debian's python3-scipy: an independent
// implementation, and the definition of "two-sided" the gate claims.
#include <gtest/gtest.h>

#include "core/stats/exact_tests.hpp"

namespace ctrlbench::stats {
namespace {

struct FisherCase {
  std::size_t k1, n1, k2, n2;
  double scipy_p;
};

TEST(FisherExact, AgreesWithScipyOnTablesSmallAndLarge) {
  const FisherCase cases[] = {
      {3, 4, 1, 4, 0.48571428571428565},        // Fisher's lady tasting tea
      {8, 10, 1, 6, 0.034965034965034975},
      {200, 200, 170, 200, 5.750302264871046e-10},  // 200/200 settle against 170/200
      {0, 50, 0, 50, 1.0},
      {12, 200, 25, 200, 0.03716882593275674},
      {5, 5, 0, 5, 0.007936507936507938},
  };
  for (const FisherCase& c : cases) {
    EXPECT_NEAR(fisher_exact_p(c.k1, c.n1, c.k2, c.n2) / c.scipy_p, 1.0, 1e-9)
        << c.k1 << "/" << c.n1 << " vs " << c.k2 << "/" << c.n2;
  }
}

TEST(FisherExact, IsSymmetricAndOneForEqualShares) {
  EXPECT_DOUBLE_EQ(fisher_exact_p(12, 200, 25, 200), fisher_exact_p(25, 200, 12, 200));
  EXPECT_DOUBLE_EQ(fisher_exact_p(12, 200, 25, 200), fisher_exact_p(188, 200, 175, 200));  // successes ↔ failures
  EXPECT_DOUBLE_EQ(fisher_exact_p(20, 100, 40, 200), 1.0);
  EXPECT_DOUBLE_EQ(fisher_exact_p(3, 10, 0, 0), 1.0);  // a run without samples says nothing
  EXPECT_THROW(fisher_exact_p(11, 10, 0, 10), std::invalid_argument);
}

TEST(McNemarExact, AgreesWithScipysBinomialTest) {
  EXPECT_NEAR(mcnemar_exact_p(0, 30) / 1.862645149230957e-09, 1.0, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(3, 14) / 0.012725830078125, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(10, 10), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(14, 3), mcnemar_exact_p(3, 14));
}

}  // namespace
}  // namespace ctrlbench::stats
