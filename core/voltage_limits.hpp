#pragma once
/// @file
/// A controller's clamp of its output to the nominal model's voltage limits.

#include <algorithm>
#include <limits>

namespace ctrlbench {

/// [lo, hi], as the nominal model gives them (±inf: no limit).
///
/// Without limits, the paper's case and every built-in plant's default, std::clamp is the
/// identity: clamp(v, −inf, +inf) returns v for every v, ±inf and NaN included (no comparison
/// with ±inf is true for a v it would cut). It still costs a max and a min on the closed loop's
/// critical path (u → plant → y → u), so apply() skips them on a branch decided once, at
/// construction: the same bits, two dependent operations fewer a period.
class VoltageLimits {
 public:
  VoltageLimits() = default;
  VoltageLimits(double lo, double hi) noexcept
      : lo_(lo), hi_(hi), none_(lo == -std::numeric_limits<double>::infinity() &&
                                hi == std::numeric_limits<double>::infinity()) {}

  double lo() const noexcept { return lo_; }
  double hi() const noexcept { return hi_; }
  double apply(double u) const noexcept { return none_ ? u : std::clamp(u, lo_, hi_); }

 private:
  double lo_ = -std::numeric_limits<double>::infinity();
  double hi_ = std::numeric_limits<double>::infinity();
  bool none_ = true;
};

}  // namespace ctrlbench
