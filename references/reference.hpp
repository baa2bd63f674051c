#pragma once
/// @file
/// The reference interface: r, ṙ, r̈ at time t, analytic (no numerical differentiation).

#include <optional>

namespace ctrlbench {

/// A step from y0 to y1 at t_step: what step metrics (settling, overshoot, rise) measure.
struct StepShape {
  double t_step = 0.0;  ///< s
  double y0 = 0.0;      ///< m
  double y1 = 0.0;      ///< m
};

/// Equal stairs of `height`, each held for `dwell`, the first at t = 0.
struct StaircaseShape {
  double height = 0.0;  ///< m
  double dwell = 0.0;   ///< s
  int count = 0;
};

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
  /// Set for references that are one step: step metrics apply.
  virtual std::optional<StepShape> step_shape() const { return std::nullopt; }
  /// Set for staircases: per-stair metrics apply.
  virtual std::optional<StaircaseShape> staircase_shape() const { return std::nullopt; }
};

}  // namespace ctrlbench
