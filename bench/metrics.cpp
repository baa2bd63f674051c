#include "bench/metrics.hpp"

#include <cmath>
#include <limits>

#include "reports/metric_table.hpp"

namespace ctrlbench {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

MetricsConfig metrics_config(const Reference& reference, double dt_s, long long rows) {
  MetricsConfig c;
  c.dt_s = dt_s;
  c.rows = rows;
  c.step = reference.step_shape();
  c.staircase = reference.staircase_shape();
  return c;
}

MetricsAccumulator::MetricsAccumulator(const MetricsConfig& config) : c_(config) {
  if (c_.step) step_ = {c_.step->y1, c_.step->y1 - c_.step->y0, c_.step->t_step};
  tail_from_ = c_.rows - std::max<long long>(1, c_.rows / 10);
  next_stair_at_ = -std::numeric_limits<double>::infinity();
}

// Settling is the last time |y − target| left the band, measured from the transient's start;
// the peak is the largest excursion past the target in the direction of the step.
void MetricsAccumulator::Settling::add(double t, double y, double band) noexcept {
  const double dir = height >= 0 ? 1.0 : -1.0;
  const double progress = (y - (target - height)) * dir;
  const double h = std::abs(height);
  if (!t10 && progress >= 0.1 * h) {
    t10 = true;
    t10_at = t;
  }
  if (!t90 && progress >= 0.9 * h) {
    t90 = true;
    t90_at = t;
  }
  peak = std::max(peak, (y - target) * dir);
  if (!inside(y, band)) last_out = t;
}

void MetricsAccumulator::add(double t, double r, double y, double u, bool saturated) noexcept {
  const double e = y - r;
  const double a = std::abs(e);
  if (n_ == 0) {
    t_first_ = t;
    u_prev_ = u;
  }
  sum_e2_ += e * e;
  sum_abs_ += a;
  sum_t_abs_ += t * a;
  if (a > max_abs_) {
    max_abs_ = a;
    e_at_max_ = e;
    t_at_max_ = t;
  }
  if (n_ >= tail_from_) {
    tail_sum_ += e;
    ++in_window_tail_;
  }
  u_max_ = std::max(u_max_, std::abs(u));
  sum_u2_ += u * u;
  tv_ += std::abs(u - u_prev_);
  u_prev_ = u;
  saturated_ += saturated;
  t_last_ = t;
  y_last_ = y;

  if (c_.step && t >= c_.step->t_step) step_.add(t, y, c_.settling_band);
  if (c_.staircase) {
    const StaircaseShape& s = *c_.staircase;
    if (t >= next_stair_at_ && stair_ < s.count - 1) {  // a new stair: checked without a division
      if (stair_ >= 0) close_stair();
      stair_ = std::min(static_cast<int>(std::floor(t / s.dwell)), s.count - 1);
      stair_settling_ = {r, s.height, stair_ * s.dwell};
      next_stair_at_ = (stair_ + 1) * s.dwell;
    }
    stair_settling_.add(t, y, c_.settling_band);
    within_half_stair_ += a <= 0.5 * std::abs(s.height);
  }
  ++n_;
}

void MetricsAccumulator::close_stair() noexcept {
  ++stairs_done_;
  stair_overshoot_max_ = std::max(stair_overshoot_max_, stair_settling_.peak / std::abs(stair_settling_.height));
  if (stair_settling_.inside(y_last_, c_.settling_band)) {
    const double settle = std::max(0.0, stair_settling_.last_out + c_.dt_s - stair_settling_.start);
    ++stairs_settled_;
    stair_settle_sum_ += settle;
    stair_settle_max_ = std::max(stair_settle_max_, settle);
  }
}

Metrics MetricsAccumulator::finish() const {
  Metrics m;
  if (n_ == 0) return m;
  const double dt = c_.dt_s;
  const double n = static_cast<double>(n_);
  m["rmse_m"] = std::sqrt(sum_e2_ / n);
  m["max_abs_error_m"] = max_abs_;
  m["error_at_max_m"] = e_at_max_;
  m["time_at_max_s"] = t_at_max_;
  m["iae"] = sum_abs_ * dt;
  m["ise"] = sum_e2_ * dt;
  m["itae"] = sum_t_abs_ * dt;
  m["u_max_abs_v"] = u_max_;
  m["u_rms_v"] = std::sqrt(sum_u2_ / n);
  const double span = t_last_ - t_first_ + dt;
  m["u_total_variation_v_per_s"] = span > 0 ? tv_ / span : 0.0;
  m["saturation_fraction"] = static_cast<double>(saturated_) / n;
  if (c_.step) {
    const Settling& s = step_;
    const bool settled = s.inside(y_last_, c_.settling_band);
    m["settling_time_s"] = settled ? std::max(0.0, s.last_out + dt - s.start) : kNaN;
    m["overshoot_pct"] = s.height != 0 ? 100.0 * s.peak / std::abs(s.height) : 0.0;
    m["rise_time_s"] = s.t10 && s.t90 ? s.t90_at - s.t10_at : kNaN;
    m["steady_state_error_m"] = in_window_tail_ ? tail_sum_ / static_cast<double>(in_window_tail_) : 0.0;
  }
  if (c_.staircase) {
    // The stair under way is closed as if the run ended there.
    MetricsAccumulator last = *this;
    if (last.stair_ >= 0) last.close_stair();
    m["stairs"] = last.stairs_done_;
    m["stairs_settled"] = last.stairs_settled_;
    m["stair_settling_time_mean_s"] =
        last.stairs_settled_ ? last.stair_settle_sum_ / last.stairs_settled_ : kNaN;
    m["stair_settling_time_max_s"] = last.stairs_settled_ ? last.stair_settle_max_ : kNaN;
    m["stair_overshoot_max_pct"] = 100.0 * last.stair_overshoot_max_;
    m["within_half_stair_fraction"] = static_cast<double>(within_half_stair_) / n;
    m["steady_state_error_m"] = in_window_tail_ ? tail_sum_ / static_cast<double>(in_window_tail_) : 0.0;
  }
  // Every metric written is one the table describes (unit, direction, tolerance, format):
  // a new metric without an entry fails here, in every test that runs it, not silently in compare.
  for (const auto& [name, value] : m) report::metric(name);
  return m;
}

Metrics trace_metrics(const Trace& tr, const Reference& reference) {
  const double dt = tr.size() > 1 ? tr.t[1] - tr.t[0] : 0.0;
  MetricsAccumulator acc(metrics_config(reference, dt, static_cast<long long>(tr.size())));
  for (std::size_t i = 0; i < tr.size(); ++i) acc.add(tr.t[i], tr.r[i], tr.y[i], tr.u[i], false);
  return acc.finish();
}

}  // namespace ctrlbench
