#pragma once
/// @file
/// A loop that failed without diverging. With the amplifier's clipping and slew limit an
/// unstable loop becomes a bounded limit cycle: the state never leaves the finite range, the
/// run ends "ok", and its samples set a controller's means (ADRC's 634 % mean overshoot on
/// 1-3 % of drawn nanopositioners, median 9.9 %). So a run that ended ok is judged once more on
/// its metrics, and is a failure, counted in the failure rate like a divergence, when
/// - "saturated": its command sat at a limit for more than kSaturatedFraction of the
///   evaluation window (saturation_fraction), or
/// - "off_track": its RMS error over the window exceeds kOffTrackErrorRatio times the
///   reference's scale (MetricsAccumulator::reference_scale(): the largest of its peak to
///   peak over the window, a step's height and its level |r|): a runaway, ten times larger than
///   anything the loop was asked for. A poor loop with a standing error of a few steps' height
///   is not one; a reference at rest at 0 has no scale and is judged by the first rule alone.

#include <optional>
#include <string>

#include "metrics/metrics.hpp"

namespace ctrlbench {

inline constexpr double kSaturatedFraction = 0.5;
inline constexpr double kOffTrackErrorRatio = 10.0;

struct RunStatus {
  std::string status;  ///< "ok", "diverged", "saturated" or "off_track"
  std::string cause;   ///< the rule and the values that broke it; empty when ok
};

/// The failure of a run that ended ok, from its metrics and the reference's scale
/// (MetricsAccumulator::reference_scale()); nothing when the loop is healthy.
std::optional<RunStatus> loop_failure(const Metrics& metrics, double reference_scale_m);

/// A simulated run's status, the one judgment the runner and the tuner share: "diverged" with
/// the divergence's cause, else loop_failure()'s, else "ok".
RunStatus run_status(bool diverged, const std::string& divergence_cause, const Metrics& metrics,
                     double reference_scale_m);

}  // namespace ctrlbench
