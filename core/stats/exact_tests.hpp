#pragma once
/// @file
/// Exact tests of proportions, for what a Monte Carlo gate cannot judge by values: a failure
/// rate, or how many samples have a metric at all (a step that stops settling). A handful of
/// values is no ground for a t interval; counts of n samples are exact ground for these.
///  - Fisher's exact test (Fisher 1935; Agresti 2013, §3.5.1) for two independent runs: given
///    both margins of the 2×2 table the count of the first row is hypergeometric; the two-sided
///    p sums the tables no more probable than the one observed (R's and SciPy's definition).
///  - McNemar's exact test (McNemar 1947) for two runs of the same draws: only the pairs that
///    differ carry information, and under no change each is one way or the other with
///    probability 1/2: p = min(1, 2·P(Binomial(b + c, 1/2) ≤ min(b, c))).

#include <cstddef>

namespace ctrlbench::stats {

/// Two-sided p of Fisher's exact test on [[k1, n1 − k1], [k2, n2 − k2]]: k1 of n1 against k2
/// of n2. 1 when a run has no samples. Requires k1 ≤ n1, k2 ≤ n2.
double fisher_exact_p(std::size_t k1, std::size_t n1, std::size_t k2, std::size_t n2);

/// Two-sided p of McNemar's exact test: `b` pairs changed one way, `c` the other. 1 when none
/// changed.
double mcnemar_exact_p(std::size_t b, std::size_t c);

}  // namespace ctrlbench::stats
