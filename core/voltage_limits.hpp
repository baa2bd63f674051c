#pragma once
/// @file
/// A clamp to voltage limits: a controller's output to the nominal model's, the actuator's
/// command to its own.

#include <algorithm>
#include <limits>

namespace ctrlbench {

/// [lo, hi] (±inf: no limit on that side).
///
/// Without limits, the paper's case and every built-in plant's default, std::clamp is the
/// identity: clamp(v, lo, hi) returns v unless v < lo or hi < v, and for lo = −inf, hi = +inf
/// neither holds, whatever v is (±inf included; a NaN compares false). It still costs a max and
/// a min on the closed loop's critical path (u → plant → y → u), so apply() skips them on a
/// branch decided once, at construction: the same bits, two dependent operations fewer a
/// period.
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
