#pragma once
/// @file
/// The reference interface: r, ṙ, r̈ at time t, analytic (no numerical differentiation).

namespace ctrlbench {

struct RefPoint {
  double r = 0.0;      ///< m (V when a reference shapes an open-loop input)
  double rdot = 0.0;   ///< per s
  double rddot = 0.0;  ///< per s²
};

class Reference {
 public:
  virtual ~Reference() = default;
  /// The reference at `t` (s). Derivatives are zero where the signal jumps (a step).
  virtual RefPoint at(double t) const noexcept = 0;
  /// The reference's own length, s: what a run lasts unless told otherwise.
  virtual double duration() const noexcept = 0;
};

}  // namespace ctrlbench
