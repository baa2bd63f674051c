#pragma once
/// @file
/// Accuracy and control metrics (design.md §7) on e = y − r, accumulated row by row so a run
/// of 1e9 steps needs no trace: the loop feeds every step, and a recorded trace can be fed
/// afterwards the same way. Keys carry their unit; a metric that does not apply to the
/// reference is absent, and one that applies but has no value (a step that never settles) is
/// NaN, written as null.

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/frequency_point.hpp"
#include "framework/reference.hpp"

namespace ctrlbench {

using Metrics = std::map<std::string, double>;

struct MetricsConfig {
  double dt_s = 0.0;        ///< time between rows
  long long rows = 0;       ///< rows that will be fed (for the steady-state tail, the last 10 %)
  std::optional<StepShape> step;
  std::optional<StaircaseShape> staircase;
  std::optional<ScanShape> scan;
  std::optional<HoldShape> hold;
  std::optional<FrfShape> frf;
  double settling_band = 0.01;  ///< fraction of the step (or stair) height
  double window_start_s = 0.0;  ///< rows before this time are not part of the test (an approach)
};

/// The metrics that apply to `reference` over `rows` rows `dt_s` apart.
MetricsConfig metrics_config(const Reference& reference, double dt_s, long long rows);

/// One point of a closed-loop frequency response: y over r at one frequency, each fitted by
/// least squares with a·cos θ + b·sin θ + c over the measured periods (the single-frequency
/// DFT made exact for a sampled window that is not a whole number of samples a period).
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const MetricsConfig& config);
  /// One row: time, reference, true position, applied input, whether the actuator limited it.
  void add(double t, double r, double y, double u, bool saturated) noexcept;
  Metrics finish() const;
  /// The stepped sine's response, one point per segment measured (empty for other references).
  std::vector<FrequencyPoint> frequency_response() const;
  /// The scale a loop's error is judged against (loop_health.hpp): the largest of the
  /// reference's peak to peak over the window, a step's height (a step at t = 0 is flat over
  /// the window) and the reference's largest |r| there (its level); 0 before any row.
  double reference_scale() const noexcept {
    if (n_ == 0) return 0.0;
    const double height = c_.step ? std::abs(c_.step->y1 - c_.step->y0) : 0.0;
    return std::max({r_max_ - r_min_, height, std::abs(r_max_), std::abs(r_min_)});
  }

 private:
  struct Settling {  // one step's (or stair's) transient
    double target = 0, height = 0, start = 0;
    double band_abs = 0;  // m; 0: no absolute band
    double last_out = -1, last_out_abs = -1, peak = 0;
    bool t10 = false, t90 = false;
    double t10_at = 0, t90_at = 0;
    void add(double t, double y, double band) noexcept;
    bool inside(double y, double band) const noexcept { return std::abs(y - target) <= band * std::abs(height); }
  };
  void add_scan(double t, double e) noexcept;
  void close_stair() noexcept;

  MetricsConfig c_;
  long long skip_ = 0;       // rows before the window still to skip
  long long tail_from_ = 0;  // first row of the steady-state tail
  double next_stair_at_ = 0;  // time the next stair begins
  long long n_ = 0, in_window_tail_ = 0, saturated_ = 0, within_half_stair_ = 0;
  double sum_e2_ = 0, sum_abs_ = 0, sum_t_abs_ = 0, max_abs_ = 0, e_at_max_ = 0, t_at_max_ = 0;
  double tail_sum_ = 0;
  double u_max_ = 0, sum_u2_ = 0, tv_ = 0, u_prev_ = 0, t_first_ = 0, t_last_ = 0;
  double y_last_ = 0;
  double r_min_ = 0, r_max_ = 0;
  Settling step_;
  double post_rise_max_ = 0;  // largest |e| once the step's output reached 90 %
  // Scan: the central 80 % of each whole ramp.
  double scan_end_ = 0, inv_half_ = 0;
  long long scan_n_ = 0;
  double scan_e2_ = 0, scan_max_ = 0;
  // e over a window of a hold, summed shifted by the window's first e so that the mean's
  // removal does not cancel digits.
  struct Spread {
    long long n = 0;
    double e0 = 0, de = 0, de2 = 0, min = 0, max = 0;
    void add(double e) noexcept;
    double rms() const noexcept;  // about the mean; NaN without a row
  };
  // Hold: its noise over the settled window, the second half of the hold (the first half may
  // still carry a slow approach's tail, which is not noise); and its growth, the spread over
  // the last quarter against that over the second: a loop past its stability limit grows
  // from the sensor noise, a stable one holds its spread.
  double hold_q2_from_ = 0, hold_from_ = 0, hold_q4_from_ = 0;  // s: the second quarter, half, last quarter
  Spread hold_, hold_q2_, hold_q4_;
  // Control effort about the operating point: u shifted by the window's first u.
  double u0_ = 0, sum_du_ = 0, sum_du2_ = 0;
  // Frequency response: the normal equations' sums of the sine fit per segment, sized at
  // construction.
  struct FrfSums {
    double cc = 0, ss = 0, cs = 0, c = 0, s = 0, n = 0;
    double yc = 0, ys = 0, y = 0, rc = 0, rs = 0, r = 0;
  };
  void add_frf(double t, double r, double y) noexcept;
  std::vector<FrfSums> frf_;
  std::size_t frf_at_ = 0;
  // Staircase: the stair under way and what finished stairs gave.
  int stair_ = -1;
  Settling stair_settling_;
  int stairs_done_ = 0, stairs_settled_ = 0;
  double stair_settle_sum_ = 0, stair_settle_max_ = 0, stair_overshoot_max_ = 0;
};

}  // namespace ctrlbench
