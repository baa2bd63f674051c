#include "metrics/loop_health.hpp"

#include <cstdio>

namespace ctrlbench {
namespace {

double value_of(const Metrics& m, const char* name) {
  const auto it = m.find(name);
  return it == m.end() ? 0.0 : it->second;
}

}  // namespace

std::optional<LoopFailure> loop_failure(const Metrics& m, double scale) {
  char cause[200];
  const double saturated = value_of(m, "saturation_fraction");
  if (saturated > kSaturatedFraction) {
    std::snprintf(cause, sizeof cause, "the command sat at a limit %.3g %% of the window (more than %.3g %%)",
                  100 * saturated, 100 * kSaturatedFraction);
    return LoopFailure{"saturated", cause};
  }
  const double rmse = value_of(m, "rmse_m");
  if (scale > 0 && rmse > kOffTrackErrorRatio * scale) {
    std::snprintf(cause, sizeof cause,
                  "RMS error %.3g m over the window, more than %.3g times the reference's scale of %.3g m", rmse,
                  kOffTrackErrorRatio, scale);
    return LoopFailure{"off_track", cause};
  }
  return std::nullopt;
}

}  // namespace ctrlbench
