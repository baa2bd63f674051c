#pragma once
/// @file
/// The Monte Carlo half of `compare` (internal to compare/): every test that a pair of Monte
/// Carlo runs makes is collected over the whole comparison, then all are settled together
/// under one multiple-comparison correction (core/stats/multiplicity.hpp). Per metric:
///  - failure_rate: the failures, by McNemar's exact test on the same draws, else Fisher's
///    (core/stats/exact_tests.hpp);
///  - any other metric: its values, by the paired t test on the same draws, else Welch's
///    (core/stats/shift.hpp), when each side has at least kMinIntervalN values (pairs); and,
///    where an ok sample of either run lacks the value, the share of ok samples that have one,
///    by McNemar's or Fisher's exact test (fewer is worse: a step that stopped settling).
/// With fewer values than that there is no value test, and the header counts it: never a
/// comparison of raw means, which noise alone makes differ.

#include <cstddef>
#include <string>
#include <vector>

#include "compare/compare.hpp"
#include "core/stats/multiplicity.hpp"

namespace ctrlbench::report::sample_tests {

struct Test {
  Change change;  ///< complete but for p_adjusted
  double alpha;   ///< the rule's: the test rejects when its adjusted p is below it
  bool beyond_tolerance;
};

struct Tests {
  std::vector<Test> tests;
  std::size_t too_few_values = 0;  ///< metrics of a pair with fewer than kMinIntervalN values a side
};

/// The tests of `metric` between two Monte Carlo runs; `paired`: they drew the same samples.
void add(const Run& b, const Run& n, bool paired, const std::string& metric, const Rule& rule, Tests& out);

/// Adjusts the p-values together. A test that rejects and exceeds its tolerance becomes a
/// change; one that exceeds its tolerance without rejecting counts as within the noise. Fills
/// the comparison's Monte Carlo counts.
void settle(const Tests& t, stats::Correction correction, Comparison& c);

}  // namespace ctrlbench::report::sample_tests
