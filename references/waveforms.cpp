#include "references/waveforms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "framework/params.hpp"

namespace ctrlbench {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

StepReference::StepReference(double amplitude, double start, double smoothing, double duration, double offset,
                             double band)
    : amplitude_(amplitude), start_(start), smoothing_(smoothing), duration_(duration), offset_(offset), band_(band) {
  require_in("step.amplitude_m", amplitude, Range::any(), "m");
  require_in("step.offset_m", offset, Range::any(), "m");
  require_in("step.settle_band_m", band, Range::non_negative(), "m");
  require_in("step.start_s", start, Range::non_negative(), "s");
  require_in("step.smoothing_s", smoothing, Range::non_negative(), "s");
  require_in("step.duration_s", duration, Range::positive(), "s");
}

RefPoint StepReference::at(double t) const noexcept {
  if (t < start_) return {offset_, 0.0, 0.0};
  const double tau = smoothing_ > 0 ? (t - start_) / smoothing_ : 1.0;
  if (tau >= 1.0) return {offset_ + amplitude_, 0.0, 0.0};
  // Minimum-jerk rise 10τ³ − 15τ⁴ + 6τ⁵: ṙ and r̈ vanish at both ends.
  const double t2 = tau * tau;
  const double t3 = t2 * tau;
  const double a = amplitude_;
  const double s = smoothing_;
  return {offset_ + a * t3 * (10.0 - 15.0 * tau + 6.0 * t2), a / s * 30.0 * t2 * (1.0 - 2.0 * tau + t2),
          a / (s * s) * 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2)};
}

HoldReference::HoldReference(double level, double duration) : level_(level), duration_(duration) {
  require_in("hold.level_m", level, Range::any(), "m");
  require_in("hold.duration_s", duration, Range::positive(), "s");
}

SineReference::SineReference(double peak_to_peak, double frequency, double offset, double phase,
                             double periods)
    : half_(peak_to_peak / 2), f_(frequency), offset_(offset), phase_(phase), periods_(periods) {
  require_in("sine.peak_to_peak_m", peak_to_peak, Range::non_negative(), "m");
  require_in("sine.frequency_hz", frequency, Range::positive(), "Hz");
  require_in("sine.offset_m", offset, Range::any(), "m");
  require_in("sine.phase_rad", phase, Range::any(), "rad");
  require_in("sine.periods", periods, Range::positive());
}

RefPoint SineReference::at(double t) const noexcept {
  const double w = kTwoPi * f_;
  const double th = w * t + phase_;
  const double s = std::sin(th);
  const double c = std::cos(th);
  return {offset_ + half_ * s, half_ * w * c, -half_ * w * w * s};
}

// (c, s) → (c + c·(cos ωdt − 1) − s·sin ωdt, s + s·(cos ωdt − 1) + c·sin ωdt), with
// cos ωdt − 1 = −2·sin²(ωdt/2): the increments are small and rounded, the phasor only once a
// step by its addition, so a step adds about ε/2 to each component (the bound says 2ε).
void SineReference::at_steps(long long k0, double dt, std::span<RefPoint> out) const noexcept {
  if (out.empty()) return;
  const double w = kTwoPi * f_;
  const double th = w * (static_cast<double>(k0) * dt) + phase_;  // at()'s angle
  double s = std::sin(th);
  double c = std::cos(th);
  const double half_turn = std::sin(0.5 * w * dt);
  const double cos_m1 = -2.0 * half_turn * half_turn;
  const double sin_step = std::sin(w * dt);
  for (RefPoint& p : out) {
    p = {offset_ + half_ * s, half_ * w * c, -half_ * w * w * s};  // at()'s expressions
    const double dc = c * cos_m1 - s * sin_step;
    const double ds = s * cos_m1 + c * sin_step;
    c += dc;
    s += ds;
  }
}

StaircaseReference::StaircaseReference(double height, double dwell, int count)
    : height_(height), dwell_(dwell), count_(count) {
  require_in("staircase.stair_m", height, Range::any(), "m");
  require_in("staircase.dwell_s", dwell, Range::positive(), "s");
  require_in("staircase.count", count, Range::at_least(1));
}

RefPoint StaircaseReference::at(double t) const noexcept {
  if (t < 0) return {};
  const double stair = std::min(std::floor(t / dwell_) + 1.0, static_cast<double>(count_));
  return {height_ * stair, 0.0, 0.0};
}

TriangleReference::TriangleReference(double peak_to_peak, double frequency, double offset,
                                     double periods)
    : pp_(peak_to_peak), f_(frequency), offset_(offset), periods_(periods) {
  require_in("triangle.peak_to_peak_m", peak_to_peak, Range::non_negative(), "m");
  require_in("triangle.frequency_hz", frequency, Range::positive(), "Hz");
  require_in("triangle.offset_m", offset, Range::any(), "m");
  require_in("triangle.periods", periods, Range::positive());
}

RefPoint TriangleReference::at(double t) const noexcept {
  // Phase p in [0, 1): up from the offset to the peak over [0, ¼), down to the trough over
  // [¼, ¾), back up over [¾, 1). Slope ±2·pp·f.
  const double p = t * f_ - std::floor(t * f_);
  const double slope = 2.0 * pp_ * f_;
  if (p < 0.25) return {offset_ + 2.0 * pp_ * p, slope, 0.0};
  if (p < 0.75) return {offset_ + pp_ - 2.0 * pp_ * p, -slope, 0.0};
  return {offset_ - 2.0 * pp_ + 2.0 * pp_ * p, slope, 0.0};
}

std::vector<double> SteppedSineGrid::frequencies() const {
  std::vector<double> f;
  for (int i = 0; i < points; ++i) {
    f.push_back(points == 1 ? f_min : f_min * std::pow(f_max / f_min, static_cast<double>(i) / (points - 1)));
  }
  for (int i = 0; i < band_points; ++i) {
    f.push_back(band_points == 1 ? band_min : band_min + (band_max - band_min) * i / (band_points - 1));
  }
  std::sort(f.begin(), f.end());
  // One segment a frequency: a band point within 1e-9 of another frequency is that frequency.
  f.erase(std::unique(f.begin(), f.end(), [](double a, double b) { return b - a <= 1e-9 * b; }), f.end());
  return f;
}

SteppedSineReference::SteppedSineReference(double peak_to_peak, double offset, const SteppedSineGrid& grid,
                                           double settle_periods, double settle_min_s, int measure_periods)
    : half_(peak_to_peak / 2) {
  require_in("stepped_sine.peak_to_peak_m", peak_to_peak, Range::positive(), "m");
  require_in("stepped_sine.offset_m", offset, Range::any(), "m");
  require_in("stepped_sine.f_min_hz", grid.f_min, Range::positive(), "Hz");
  require_in("stepped_sine.f_max_hz", grid.f_max, Range::at_least(grid.f_min), "Hz");
  require_in("stepped_sine.points", grid.points, Range::closed(1, 1000));
  require_in("stepped_sine.band_points", grid.band_points, Range::closed(0, 1000));
  if (grid.band_points > 0) {
    require_in("stepped_sine.band_f_min_hz", grid.band_min, Range::positive(), "Hz");
    require_in("stepped_sine.band_f_max_hz", grid.band_max,
               grid.band_points > 1 ? Range::open(grid.band_min, std::numeric_limits<double>::infinity())
                                     : Range::at_least(grid.band_min),
               "Hz");
  }
  require_in("stepped_sine.settle_periods", settle_periods, Range::non_negative());
  require_in("stepped_sine.settle_min_s", settle_min_s, Range::non_negative(), "s");
  require_in("stepped_sine.measure_periods", measure_periods, Range::closed(1, 1e6));
  shape_.offset = offset;
  double t = 0.0;
  for (const double f : grid.frequencies()) {
    const double settle = std::ceil(std::max(settle_periods, settle_min_s * f) - 1e-9);
    FrfSegment seg;
    seg.f_hz = f;
    seg.t_begin = t;
    seg.t_measure = t + settle / f;
    seg.t_end = seg.t_measure + measure_periods / f;
    shape_.segments.push_back(seg);
    t = seg.t_end;
  }
}

RefPoint SteppedSineReference::at(double t) const noexcept {
  // The segment under way: the last that begins at or before t (the final one holds on).
  const auto& segs = shape_.segments;
  auto it = std::upper_bound(segs.begin(), segs.end(), t, [](double x, const FrfSegment& s) { return x < s.t_begin; });
  if (it == segs.begin()) return {shape_.offset, 0.0, 0.0};
  const FrfSegment& s = *(it - 1);
  if (t >= s.t_end) return {shape_.offset, 0.0, 0.0};
  const double w = kTwoPi * s.f_hz;
  const double th = w * (t - s.t_begin);
  const double sn = std::sin(th);
  return {shape_.offset + half_ * sn, half_ * w * std::cos(th), -half_ * w * w * sn};
}

ChirpReference::ChirpReference(double peak_to_peak, double f0, double f1, double offset,
                               double duration)
    : half_(peak_to_peak / 2), f0_(f0), f1_(f1), offset_(offset), duration_(duration) {
  require_in("chirp.peak_to_peak_m", peak_to_peak, Range::non_negative(), "m");
  require_in("chirp.f0_hz", f0, Range::non_negative(), "Hz");
  require_in("chirp.f1_hz", f1, Range::non_negative(), "Hz");
  require_in("chirp.offset_m", offset, Range::any(), "m");
  require_in("chirp.duration_s", duration, Range::positive(), "s");
}

RefPoint ChirpReference::at(double t) const noexcept {
  const double rate = (f1_ - f0_) / duration_;  // Hz/s
  const double th = kTwoPi * (f0_ * t + 0.5 * rate * t * t);
  const double thd = kTwoPi * (f0_ + rate * t);
  const double thdd = kTwoPi * rate;
  const double s = std::sin(th);
  const double c = std::cos(th);
  return {offset_ + half_ * s, half_ * c * thd, half_ * (c * thdd - s * thd * thd)};
}

}  // namespace ctrlbench
