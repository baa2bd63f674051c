#pragma once
/// @file
/// The shift of a metric's mean between two reports' Monte Carlo samples, with its
/// (1 − alpha) confidence interval: what `compare` judges a Monte Carlo run by.
///  - Paired, when both reports drew the same samples (same uncertainty seed, count and
///    draws: common random numbers): the differences d_i = next_i − base_i of one sample's
///    two runs, and Student's t interval of their mean with n − 1 degrees of freedom. The
///    plant-to-plant spread, common to both runs of a sample, cancels in d_i, so the interval
///    is as tight as the change's own scatter.
///  - Unpaired, otherwise: the two means are independent, the variance of their difference is
///    the sum of theirs, and Welch's interval (t with the Welch–Satterthwaite degrees of
///    freedom) holds it. Its half-width is about √(h_base² + h_next²) of the two means' own
///    half-widths, not their sum: two intervals that overlap can still show a real shift.

#include <cstddef>
#include <limits>
#include <span>

#include "core/stats/statistics.hpp"

namespace ctrlbench::stats {

struct Shift {
  bool paired = false;
  std::size_t n_base = 0, n_next = 0;  ///< samples that entered (paired: both equal the pairs)
  double base_mean = 0, next_mean = 0;
  double diff = 0;  ///< next − base
  Interval ci;      ///< of `diff`; NaN bounds when fewer than 2 samples on a side
  /// Two-sided p of the t test of diff = 0 (the interval's own test: p < alpha exactly when
  /// `ci` excludes 0); NaN where `ci` is. A zero standard error gives 0 for a nonzero diff.
  double p_value = std::numeric_limits<double>::quiet_NaN();
  bool defined() const { return ci.lo == ci.lo && ci.hi == ci.hi; }  // not NaN
  bool excludes_zero() const { return defined() && (ci.lo > 0 || ci.hi < 0); }
};

/// `base` and `next` of one length, sample i of each drawn alike. 0 < alpha < 1.
Shift paired_shift(std::span<const double> base, std::span<const double> next, double alpha);
/// Independent samples of any lengths. 0 < alpha < 1.
Shift welch_shift(std::span<const double> base, std::span<const double> next, double alpha);

}  // namespace ctrlbench::stats
