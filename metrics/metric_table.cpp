#include "metrics/metric_table.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace ctrlbench::report {
namespace {

// Accuracy is deterministic: the relative tolerance absorbs the last bits another compiler
// or flag may change, the absolute one the values that are zero up to rounding (an error of
// 1e-15 m is far below any sensor). A real change is orders of magnitude larger.
constexpr double kRel = 1e-6;
// The integrals' floors are the metre floor over a microsecond: a floor of 1e-24 m²·s (as
// once) swallowed a 1.5x change of a sine's ISE of 1e-27 m²·s.
constexpr double kMetres = 1e-15;       // m
constexpr double kIae = 1e-21;          // m·s
constexpr double kIse = 1e-36;          // m²·s
constexpr double kItae = 1e-27;         // m·s²
constexpr double kOther = 1e-12;

constexpr std::array kTable{
    MetricInfo{"rmse_m", "m", Direction::lower, kRel, kMetres, "RMSE nm", 1e9, "%.4g", "root mean square of e = y - r", Origin::accumulator, Missing::undefined},
    MetricInfo{"max_abs_error_m", "m", Direction::lower, kRel, kMetres, "max|e| nm", 1e9, "%.4g", "largest |e|", Origin::accumulator, Missing::undefined},
    MetricInfo{"error_at_max_m", "m", Direction::abs_lower, kRel, kMetres, "e at max nm", 1e9, "%.4g",
               "the signed e where |e| is largest", Origin::accumulator, Missing::undefined},
    MetricInfo{"time_at_max_s", "s", Direction::informational, kRel, kOther, "t at max ms", 1e3, "%.4g",
               "when |e| is largest", Origin::accumulator, Missing::undefined},
    MetricInfo{"iae", "m*s", Direction::lower, kRel, kIae, "IAE nm*s", 1e9, "%.4g", "integral of |e|", Origin::accumulator, Missing::undefined},
    MetricInfo{"ise", "m^2*s", Direction::lower, kRel, kIse, "ISE nm^2*s", 1e18, "%.4g", "integral of e^2", Origin::accumulator, Missing::undefined},
    MetricInfo{"itae", "m*s^2", Direction::lower, kRel, kItae, "ITAE nm*s^2", 1e9, "%.4g", "integral of t*|e|", Origin::accumulator, Missing::undefined},
    MetricInfo{"u_max_abs_v", "V", Direction::lower, kRel, kOther, "u_max V", 1.0, "%.3g", "largest |u| applied", Origin::accumulator, Missing::undefined},
    MetricInfo{"u_rms_v", "V", Direction::lower, kRel, kOther, "u_rms V", 1.0, "%.3g",
               "root mean square of u (with its operating point: not the effort)", Origin::accumulator, Missing::undefined},
    MetricInfo{"u_dev_rms_v", "V", Direction::lower, kRel, kOther, "u_dev V", 1.0, "%.3g",
               "RMS of u about its mean over the window: the control effort", Origin::accumulator, Missing::undefined},
    MetricInfo{"u_total_variation_v_per_s", "V/s", Direction::lower, kRel, kOther, "TV(u) V/s", 1.0, "%.3g",
               "sum of |u_k - u_k-1| per second: chattering", Origin::accumulator, Missing::undefined},
    MetricInfo{"saturation_fraction", "1", Direction::lower, kRel, kOther, "saturated %", 100.0, "%.3g",
               "fraction of steps the commanded u was at or beyond a limit (controller clamp or amplifier)", Origin::accumulator, Missing::undefined},
    MetricInfo{"settling_time_s", "s", Direction::lower, kRel, kOther, "settle ms", 1e3, "%.4g",
               "step: last exit from the 1 % band", Origin::accumulator, Missing::worst},
    MetricInfo{"overshoot_pct", "%", Direction::lower, kRel, kOther, "overshoot%", 1.0, "%.3g",
               "step: peak beyond the target, % of the step", Origin::accumulator, Missing::undefined},
    MetricInfo{"rise_time_s", "s", Direction::lower, kRel, kOther, "rise ms", 1e3, "%.4g", "step: 10 % to 90 %", Origin::accumulator, Missing::worst},
    MetricInfo{"settling_time_band_s", "s", Direction::lower, kRel, kOther, "settle band ms", 1e3, "%.4g",
               "step: last exit from the absolute band settle_band_m", Origin::accumulator, Missing::worst},
    MetricInfo{"post_rise_max_abs_error_m", "m", Direction::lower, kRel, kMetres, "max|e| after rise nm", 1e9, "%.4g",
               "step: largest |e| once the output first reached 90 % of the step", Origin::accumulator, Missing::undefined},
    MetricInfo{"steady_state_error_m", "m", Direction::abs_lower, kRel, kMetres, "e_ss nm", 1e9, "%.4g",
               "mean e over the last 10 %", Origin::accumulator, Missing::undefined},
    MetricInfo{"stairs", "1", Direction::two_sided, 0.0, 0.0, "stairs", 1.0, "%.0f", "staircase: stairs run", Origin::accumulator, Missing::undefined},
    MetricInfo{"stairs_settled", "1", Direction::higher, 0.0, 0.0, "settled", 1.0, "%.0f",
               "staircase: stairs that settled", Origin::accumulator, Missing::undefined},
    MetricInfo{"stair_settling_time_mean_s", "s", Direction::lower, kRel, kOther, "settle ms", 1e3, "%.4g",
               "staircase: mean settling time of the settled stairs", Origin::accumulator, Missing::worst},
    MetricInfo{"stair_settling_time_max_s", "s", Direction::lower, kRel, kOther, "settle max ms", 1e3, "%.4g",
               "staircase: longest settling time", Origin::accumulator, Missing::worst},
    MetricInfo{"stair_overshoot_max_pct", "%", Direction::lower, kRel, kOther, "overshoot%", 1.0, "%.3g",
               "staircase: largest overshoot, % of a stair", Origin::accumulator, Missing::undefined},
    MetricInfo{"within_half_stair_fraction", "1", Direction::higher, kRel, kOther, "within half %", 100.0, "%.3g",
               "staircase: fraction of steps within half a stair of r", Origin::accumulator, Missing::undefined},
    MetricInfo{"scan_rmse_m", "m", Direction::lower, kRel, kMetres, "scan RMS nm", 1e9, "%.4g",
               "triangle scan: RMS of e over the central 80 % of each whole ramp", Origin::accumulator, Missing::undefined},
    MetricInfo{"scan_max_abs_error_m", "m", Direction::lower, kRel, kMetres, "scan max nm", 1e9, "%.4g",
               "triangle scan: largest |e| over the central 80 % of each whole ramp", Origin::accumulator, Missing::undefined},
    MetricInfo{"hold_noise_rms_m", "m", Direction::lower, kRel, kMetres, "hold RMS nm", 1e9, "%.4g",
               "hold: RMS of e (true position) about its mean over the hold's second half", Origin::accumulator, Missing::undefined},
    MetricInfo{"hold_noise_pp_m", "m", Direction::lower, kRel, kMetres, "hold p-p nm", 1e9, "%.4g",
               "hold: peak-to-peak of e over the hold's second half", Origin::accumulator, Missing::undefined},
    MetricInfo{"hold_growth", "1", Direction::lower, kRel, kOther, "hold growth", 1.0, "%.3g",
               "hold: RMS of e about its mean over the hold's last quarter over that of its second quarter, "
               "each at least 1e-9 of the reference's scale (about 1 for a stable loop; well above 1 for one "
               "that grows past its stability limit: hold long enough for it to show)", Origin::accumulator,
               Missing::undefined},
    MetricInfo{"bandwidth_hz", "Hz", Direction::higher, kRel, kOther, "bandwidth Hz", 1.0, "%.4g",
               "stepped sine: -3 dB frequency of the closed loop y/r", Origin::accumulator, Missing::undefined},
    MetricInfo{"peak_gain_db", "dB", Direction::lower, kRel, kOther, "peak gain dB", 1.0, "%.3g",
               "stepped sine: largest closed-loop gain |y/r|", Origin::accumulator, Missing::undefined},
    MetricInfo{"failure_rate", "1", Direction::lower, 0.0, 0.0, "fail %", 100.0, "%.3g",
               "Monte Carlo: share of the samples whose status is not ok", Origin::samples, Missing::undefined},
};

constexpr std::array<std::string_view, 6> kDirectionNames{"lower", "higher", "abs_lower", "two_sided",
                                                           "informational", "ignore"};

}  // namespace

std::span<const MetricInfo> metric_table() { return kTable; }

const MetricInfo* find_metric(std::string_view name) {
  for (const MetricInfo& m : kTable) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

const MetricInfo& metric(std::string_view name) {
  const MetricInfo* m = find_metric(name);
  if (!m) throw std::logic_error("metric " + std::string(name) + " is not in metrics/metric_table.cpp");
  return *m;
}

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const MetricInfo& m : kTable) {
      if (m.origin == Origin::accumulator) n.emplace_back(m.name);
    }
    std::sort(n.begin(), n.end());
    return n;
  }();
  return names;
}

bool is_metric_name(const std::string& name) {
  const auto& n = metric_names();
  return std::binary_search(n.begin(), n.end(), name);
}

std::string_view to_string(Direction d) { return kDirectionNames[static_cast<std::size_t>(d)]; }

bool parse_direction(std::string_view text, Direction& out) {
  for (std::size_t i = 0; i < kDirectionNames.size(); ++i) {
    if (kDirectionNames[i] == text) {
      out = static_cast<Direction>(i);
      return true;
    }
  }
  return false;
}

}  // namespace ctrlbench::report
