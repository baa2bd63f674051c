#pragma once
/// @file
/// Which way a move is worse, shared by compare's deterministic and Monte Carlo judges
/// (internal to compare/).

#include <cmath>

#include "compare/compare.hpp"

namespace ctrlbench::report::judging {

/// A value as its direction judges it: a signed error counts by its size.
inline double judged_value(double x, Direction d) { return d == Direction::abs_lower ? std::abs(x) : x; }

/// The one place that says which way is worse. `delta` is new − base of the judged values
/// (judged_value: |x| for abs_lower); for two_sided any move is.
inline bool worse(Direction d, double delta) {
  switch (d) {
    case Direction::higher: return delta < 0;
    case Direction::two_sided: return true;
    default: return delta > 0;  // lower, abs_lower
  }
}

/// The verdict on a move beyond tolerance: an informational metric's is listed, never judged.
inline Verdict verdict_of(Direction d, double delta) {
  if (d == Direction::informational) return Verdict::changed;
  return worse(d, delta) ? Verdict::regressed : Verdict::improved;
}

}  // namespace ctrlbench::report::judging
