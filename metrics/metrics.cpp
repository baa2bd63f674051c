#include "metrics/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

#include "metrics/metric_table.hpp"

namespace ctrlbench {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The RMS about the mean of n values from the sums of their deviations from a shift (and of
// their squares): the shift keeps the subtraction from cancelling the digits a deviation of
// millivolts about 49 V has.
double rms_about_mean(double sum, double sum2, double n) {
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}
}

void MetricsAccumulator::Spread::add(double e) noexcept {
  if (n == 0) e0 = e;
  min = n ? std::min(min, e) : e;
  max = n ? std::max(max, e) : e;
  const double d = e - e0;
  de += d;
  de2 += d * d;
  ++n;
}

double MetricsAccumulator::Spread::rms() const noexcept {
  return n ? rms_about_mean(de, de2, static_cast<double>(n)) : kNaN;
}

MetricsConfig metrics_config(const Reference& reference, double dt_s, long long rows) {
  MetricsConfig c;
  c.dt_s = dt_s;
  c.rows = rows;
  c.step = reference.step_shape();
  c.staircase = reference.staircase_shape();
  c.scan = reference.scan_shape();
  c.hold = reference.hold_shape();
  c.frf = reference.frf_shape();
  c.window_start_s = reference.evaluation_start();
  return c;
}

MetricsAccumulator::MetricsAccumulator(const MetricsConfig& config) : c_(config) {
  if (c_.step) {
    step_.target = c_.step->y1;
    step_.height = c_.step->y1 - c_.step->y0;
    step_.start = c_.step->t_step;
    step_.band_abs = c_.step->band_m;
  }
  // The window's first row by count, not by comparing times: k·dt against a start of 0.03 s
  // would fall on either side of it with rounding.
  skip_ = c_.window_start_s > 0 && c_.dt_s > 0
              ? std::min(c_.rows, static_cast<long long>(std::ceil(c_.window_start_s / c_.dt_s - 1e-9)))
              : 0;
  const long long in_window = c_.rows - skip_;
  tail_from_ = in_window - std::max<long long>(1, in_window / 10);
  next_stair_at_ = -std::numeric_limits<double>::infinity();
  if (c_.frf) frf_.assign(c_.frf->segments.size(), FrfSums{});
  if (c_.hold) {
    const double end = static_cast<double>(c_.rows) * c_.dt_s;
    const double length = std::max(0.0, end - c_.hold->t_start);
    hold_from_ = c_.hold->t_start + 0.5 * length;
    hold_q2_from_ = c_.hold->t_start + 0.25 * length;
    hold_q4_from_ = c_.hold->t_start + 0.75 * length;
  }
  if (c_.scan && c_.scan->half_period > 0) {
    inv_half_ = 1.0 / c_.scan->half_period;
    scan_end_ = static_cast<double>(c_.rows) * c_.dt_s;  // a ramp counts when it ends inside the run
  }
}

// The sine fit's sums for y and r over each segment's measured periods, the phase counted
// from the segment's start (where r's sine starts at phase 0).
void MetricsAccumulator::add_frf(double t, double r, double y) noexcept {
  const auto& segs = c_.frf->segments;
  while (frf_at_ < segs.size() && t >= segs[frf_at_].t_end) ++frf_at_;
  if (frf_at_ == segs.size() || t < segs[frf_at_].t_measure) return;
  const FrfSegment& seg = segs[frf_at_];
  const double th = 2.0 * std::numbers::pi * seg.f_hz * (t - seg.t_begin);
  const double c = std::cos(th), s = std::sin(th);
  FrfSums& a = frf_[frf_at_];
  a.cc += c * c;
  a.ss += s * s;
  a.cs += c * s;
  a.c += c;
  a.s += s;
  a.n += 1;
  a.yc += y * c;
  a.ys += y * s;
  a.y += y;
  a.rc += r * c;
  a.rs += r * s;
  a.r += r;
}

std::vector<FrequencyPoint> MetricsAccumulator::frequency_response() const {
  std::vector<FrequencyPoint> out;
  if (!c_.frf) return out;
  for (std::size_t i = 0; i < frf_.size(); ++i) {
    const FrfSums& a = frf_[i];
    if (a.n < 3) continue;  // not reached (a diverged or shortened run)
    // x ≈ A·cos θ + B·sin θ + C by least squares; the phasor of A·cos θ + B·sin θ is A − jB.
    Eigen::Matrix3d normal;
    normal << a.cc, a.cs, a.c, a.cs, a.ss, a.s, a.c, a.s, a.n;
    const auto lu = normal.partialPivLu();
    const Eigen::Vector3d fy = lu.solve(Eigen::Vector3d(a.yc, a.ys, a.y));
    const Eigen::Vector3d fr = lu.solve(Eigen::Vector3d(a.rc, a.rs, a.r));
    const std::complex<double> g = std::complex<double>(fy(0), -fy(1)) / std::complex<double>(fr(0), -fr(1));
    out.push_back({c_.frf->segments[i].f_hz, std::abs(g), std::arg(g)});
  }
  return out;
}

void MetricsAccumulator::add_scan(double t, double e) noexcept {
  const double x = (t - c_.scan->t_first) * inv_half_;  // ramps since the first turnaround
  if (x < 0) return;
  const double ramp = std::floor(x);
  const double frac = x - ramp;
  if (frac < 0.1 || frac > 0.9) return;  // the turnarounds: 10 % at each end of a ramp
  if (c_.scan->t_first + (ramp + 1) * c_.scan->half_period > scan_end_ * (1 + 1e-12)) return;  // cut by the end
  ++scan_n_;
  scan_e2_ += e * e;
  scan_max_ = std::max(scan_max_, std::abs(e));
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
  if (band_abs > 0 && std::abs(y - target) > band_abs) last_out_abs = t;
}

void MetricsAccumulator::add(double t, double r, double y, double u, bool saturated) noexcept {
  if (skip_ > 0) {  // before the window: moving to the operating point
    --skip_;
    return;
  }
  const double e = y - r;
  const double a = std::abs(e);
  if (n_ == 0) {
    t_first_ = t;
    u_prev_ = u;
    u0_ = u;
    r_min_ = r_max_ = r;
  }
  r_min_ = std::min(r_min_, r);
  r_max_ = std::max(r_max_, r);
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
  const double du = u - u0_;
  sum_du_ += du;
  sum_du2_ += du * du;
  tv_ += std::abs(u - u_prev_);
  u_prev_ = u;
  saturated_ += saturated;
  t_last_ = t;
  y_last_ = y;

  if (c_.step && t >= c_.step->t_step) {
    step_.add(t, y, c_.settling_band);
    if (step_.t90) post_rise_max_ = std::max(post_rise_max_, a);
  }
  if (c_.scan) add_scan(t, e);
  if (c_.frf) add_frf(t, r, y);
  if (c_.hold && t >= hold_q2_from_) {
    (t >= hold_from_ ? hold_ : hold_q2_).add(e);  // the second half, or the second quarter
    if (t >= hold_q4_from_) hold_q4_.add(e);
  }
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
  m["u_dev_rms_v"] = rms_about_mean(sum_du_, sum_du2_, n);
  const double span = t_last_ - t_first_ + dt;
  m["u_total_variation_v_per_s"] = span > 0 ? tv_ / span : 0.0;
  m["saturation_fraction"] = static_cast<double>(saturated_) / n;
  if (c_.step) {
    const Settling& s = step_;
    const bool settled = s.inside(y_last_, c_.settling_band);
    m["settling_time_s"] = settled ? std::max(0.0, s.last_out + dt - s.start) : kNaN;
    m["overshoot_pct"] = s.height != 0 ? 100.0 * s.peak / std::abs(s.height) : 0.0;
    m["rise_time_s"] = s.t10 && s.t90 ? s.t90_at - s.t10_at : kNaN;
    if (s.band_abs > 0) {
      const bool in_band = std::abs(y_last_ - s.target) <= s.band_abs;
      m["settling_time_band_s"] = in_band ? std::max(0.0, s.last_out_abs + dt - s.start) : kNaN;
    }
    m["post_rise_max_abs_error_m"] = s.t90 ? post_rise_max_ : kNaN;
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
  if (c_.scan) {
    m["scan_rmse_m"] = scan_n_ ? std::sqrt(scan_e2_ / static_cast<double>(scan_n_)) : kNaN;
    m["scan_max_abs_error_m"] = scan_n_ ? scan_max_ : kNaN;
  }
  if (c_.hold) {
    m["hold_noise_rms_m"] = hold_.rms();
    m["hold_noise_pp_m"] = hold_.n ? hold_.max - hold_.min : kNaN;
    // Spreads below a billionth of the reference's scale are round-off, not motion: a stable
    // loop without noise that settled to its last bits must not read as growing.
    const double floor = 1e-9 * reference_scale();
    const double early = std::max(hold_q2_.rms(), floor), late = std::max(hold_q4_.rms(), floor);
    m["hold_growth"] = early > 0 ? late / early : kNaN;
  }
  if (c_.frf) {
    // −3 dB: the first frequency whose gain falls below 1/√2, interpolated on log f between
    // it and the point before; NaN when the grid never falls that low or starts below.
    const std::vector<FrequencyPoint> frf = frequency_response();
    constexpr double kMinus3dB = -3.0103;  // 20·log10(1/√2)
    double peak = -std::numeric_limits<double>::infinity();
    for (const FrequencyPoint& p : frf) peak = std::max(peak, 20.0 * std::log10(p.gain));
    std::size_t below = 0;
    while (below < frf.size() && 20.0 * std::log10(frf[below].gain) >= kMinus3dB) ++below;
    double bandwidth = kNaN;
    if (below > 0 && below < frf.size()) {
      const double db0 = 20.0 * std::log10(frf[below - 1].gain);
      const double db1 = 20.0 * std::log10(frf[below].gain);
      const double w = (db0 - kMinus3dB) / (db0 - db1);
      bandwidth = frf[below - 1].f_hz * std::pow(frf[below].f_hz / frf[below - 1].f_hz, w);
    }
    m["bandwidth_hz"] = bandwidth;
    m["peak_gain_db"] = frf.empty() ? kNaN : peak;
  }
  // Every metric written is one the table describes (unit, direction, tolerance, format):
  // a new metric without an entry fails here, in every test that runs it, not silently in compare.
  for (const auto& [name, value] : m) report::metric(name);
  return m;
}

}  // namespace ctrlbench
