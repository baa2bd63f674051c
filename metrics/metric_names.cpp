#include "metrics/metric_names.hpp"

#include <algorithm>

namespace ctrlbench {

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {
        "bandwidth_hz", "error_at_max_m", "hold_noise_pp_m", "hold_noise_rms_m", "iae", "ise", "itae",
        "max_abs_error_m", "overshoot_pct", "peak_gain_db", "post_rise_max_abs_error_m", "rise_time_s",
        "rmse_m", "saturation_fraction", "scan_max_abs_error_m", "scan_rmse_m", "settling_time_band_s",
        "settling_time_s", "stair_overshoot_max_pct", "stair_settling_time_max_s", "stair_settling_time_mean_s",
        "stairs", "stairs_settled", "steady_state_error_m", "time_at_max_s", "u_max_abs_v", "u_rms_v",
        "u_total_variation_v_per_s", "within_half_stair_fraction"};
    std::sort(n.begin(), n.end());
    return n;
  }();
  return names;
}

bool is_metric_name(const std::string& name) {
  const auto& n = metric_names();
  return std::binary_search(n.begin(), n.end(), name);
}

}  // namespace ctrlbench
