#include "metrics/loop_health.hpp"

#include <cstdio>

namespace ctrlbench {
namespace {

double value_of(const Metrics& m, const char* name) {
  const auto it = m.find(name);
  return it == m.end() ? 0.0 : it->second;
}

}  // namespace

std::optional<RunStatus> loop_failure(const Metrics& m, double scale) {
  char cause[200];
  const double saturated = value_of(m, "saturation_fraction");
  if (saturated > kSaturatedFraction) {
    std::snprintf(cause, sizeof cause, "the command sat at a limit %.3g %% of the window (more than %.3g %%)",
                  100 * saturated, 100 * kSaturatedFraction);
    return RunStatus{"saturated", cause};
  }
  const double rmse = value_of(m, "rmse_m");
  if (scale > 0 && rmse > kOffTrackErrorRatio * scale) {
    std::snprintf(cause, sizeof cause,
                  "RMS error %.3g m over the window, more than %.3g times the reference's scale of %.3g m", rmse,
                  kOffTrackErrorRatio, scale);
    return RunStatus{"off_track", cause};
  }
  return std::nullopt;
}

RunStatus run_status(bool diverged, const std::string& divergence_cause, const Metrics& metrics, double scale) {
  if (diverged) return {"diverged", divergence_cause};
  // A limit cycle never diverges: judged on its metrics.
  if (auto failure = loop_failure(metrics, scale)) return std::move(*failure);
  return {"ok", ""};
}

}  // namespace ctrlbench
