#pragma once
/// @file
/// The reference interface: r, ṙ, r̈ at time t, analytic (no numerical differentiation).

#include <optional>
#include <span>
#include <vector>

namespace ctrlbench {

/// A step from y0 to y1 at t_step: what step metrics (settling, overshoot, rise) measure.
struct StepShape {
  double t_step = 0.0;  ///< s
  double y0 = 0.0;      ///< m
  double y1 = 0.0;      ///< m
  double band_m = 0.0;  ///< absolute settling band, m (0: none; settling_time_band_s)
};

/// A raster scan: straight ramps between turnarounds, the first turnaround at `t_first`, one
/// every `half_period`. Scan metrics take the central 80 % of each whole ramp.
struct ScanShape {
  double t_first = 0.0;      ///< s
  double half_period = 0.0;  ///< s
};

/// One frequency of a stepped sine: the sine starts at `t_begin`, is measured over
/// [t_measure, t_end) (whole periods, after the settle).
struct FrfSegment {
  double f_hz = 0.0;
  double t_begin = 0.0, t_measure = 0.0, t_end = 0.0;  ///< s
};

/// A stepped-sine sweep about `offset`: closed-loop frequency-response metrics apply.
struct FrfShape {
  double offset = 0.0;  ///< m
  std::vector<FrfSegment> segments;
};

/// A hold at a fixed position from `t_start` on: positioning-noise metrics apply.
struct HoldShape {
  double t_start = 0.0;  ///< s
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
  /// The reference at t_i = (k0 + i)·dt for each i < out.size(): what the closed loop reads, a
  /// block of periods at a time. This default is at(t_i), t_i computed as the loop does; a
  /// reference may override it with a recurrence whose error bound it states and tests.
  virtual void at_steps(long long k0, double dt, std::span<RefPoint> out) const noexcept {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = at(static_cast<double>(k0 + static_cast<long long>(i)) * dt);
  }
  /// True for a reference whose at_steps is cheaper than at() period by period (it overrides
  /// it): only then does the closed loop read blocks. Through the default, a block costs the
  /// same at() calls plus a buffer's stores and loads (some 25 instructions a period).
  virtual bool reads_in_blocks() const noexcept { return false; }
  /// The reference's own length, s: what a run lasts unless told otherwise.
  virtual double duration() const noexcept = 0;
  /// Set for references that are one step: step metrics apply.
  virtual std::optional<StepShape> step_shape() const { return std::nullopt; }
  /// Set for staircases: per-stair metrics apply.
  virtual std::optional<StaircaseShape> staircase_shape() const { return std::nullopt; }
  /// Set for triangle scans: scan metrics apply.
  virtual std::optional<ScanShape> scan_shape() const { return std::nullopt; }
  /// Set for holds: positioning-noise metrics apply.
  virtual std::optional<HoldShape> hold_shape() const { return std::nullopt; }
  /// Set for stepped sines: frequency-response metrics apply.
  virtual std::optional<FrfShape> frf_shape() const { return std::nullopt; }
  /// Metrics are taken from this time on (s); what comes before (moving to an operating
  /// point) is not part of the test.
  virtual double evaluation_start() const noexcept { return 0.0; }
};

}  // namespace ctrlbench
