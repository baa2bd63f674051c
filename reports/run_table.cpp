#include "reports/run_table.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

namespace ctrlbench::report {
namespace {

// The order of the columns, and the only metrics a table shows: the rest (integrals, where
// the largest error fell) are in the JSON for who wants them.
constexpr std::array<std::string_view, 22> kColumns{
    "settling_time_s", "settling_time_band_s", "stair_settling_time_mean_s", "overshoot_pct",
    "stair_overshoot_max_pct", "stairs_settled", "rmse_m", "max_abs_error_m", "post_rise_max_abs_error_m",
    "scan_rmse_m", "scan_max_abs_error_m", "hold_noise_rms_m", "hold_noise_pp_m", "bandwidth_hz", "peak_gain_db",
    "steady_state_error_m", "u_max_abs_v", "u_rms_v", "u_total_variation_v_per_s", "saturation_fraction",
    "within_half_stair_fraction", "failure_rate"};

}  // namespace

std::vector<std::string_view> metric_columns(const std::vector<const Run*>& runs) {
  auto carried = [&](std::string_view key) {
    return std::any_of(runs.begin(), runs.end(), [&](const Run* r) { return r->metrics.count(std::string(key)) > 0; });
  };
  std::vector<std::string_view> out;
  for (std::string_view key : kColumns) {
    // A step's largest error is the step itself: where the error after its rise is known, the
    // table shows that instead.
    if (key == "max_abs_error_m" && carried("post_rise_max_abs_error_m")) continue;
    if (carried(key)) out.push_back(key);
  }
  return out;
}

std::string budget_verdict(const Run& run, const char* none) {
  if (!run.timing || run.status != "ok") return none;
  return run.timing->meets_budget ? "meets" : "misses";
}

std::string controller_params_text(const Run& run) {
  std::string out;
  if (!run.params.is_object() || !run.params.contains("controller")) return out;
  for (const auto& [name, value] : run.params.at("controller").items()) {
    std::string text = value.dump();
    if (value.is_string()) {
      text = value.get<std::string>();
    } else if (value.is_number()) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.6g", value.get<double>());
      text = buf;
    }
    out += (out.empty() ? "" : ", ") + name + "=" + text;
  }
  return out;
}

RunPerController first_run_per_controller(const std::vector<const Run*>& runs,
                                          const std::function<bool(const Run&)>& keep) {
  RunPerController out;
  for (const Run* run : runs) {
    if (keep && !keep(*run)) continue;
    std::string label = id_parts(run->id)[0];
    const bool listed = std::any_of(out.begin(), out.end(), [&](const auto& entry) { return entry.first == label; });
    if (!listed) out.emplace_back(std::move(label), run);
  }
  return out;
}

RunPerController first_run_per_controller(const std::vector<Run>& runs, const std::function<bool(const Run&)>& keep) {
  std::vector<const Run*> all;
  all.reserve(runs.size());
  for (const Run& run : runs) all.push_back(&run);
  return first_run_per_controller(all, keep);
}

}  // namespace ctrlbench::report
