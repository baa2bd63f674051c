#pragma once
/// @file
/// The built-in waveforms. Each validates at construction (ConfigError names the field).

#include "framework/reference.hpp"

namespace ctrlbench {

/// Step of `amplitude` at `start` from `offset`; with `smoothing` > 0 a minimum-jerk (quintic)
/// rise over that time, so ṙ and r̈ stay finite. `band` > 0 adds settling into ±band (m).
class StepReference final : public Reference {
 public:
  StepReference(double amplitude, double start, double smoothing, double duration, double offset = 0.0,
                double band = 0.0);
  RefPoint at(double t) const noexcept override;
  double duration() const noexcept override { return duration_; }
  std::optional<StepShape> step_shape() const override {
    return StepShape{start_, offset_, offset_ + amplitude_, band_};
  }

 private:
  double amplitude_, start_, smoothing_, duration_, offset_, band_;
};

/// A constant position held for `duration`: what positioning noise is measured on.
class HoldReference final : public Reference {
 public:
  HoldReference(double level, double duration);
  RefPoint at(double) const noexcept override { return {level_, 0.0, 0.0}; }
  double duration() const noexcept override { return duration_; }
  std::optional<HoldShape> hold_shape() const override { return HoldShape{0.0}; }

 private:
  double level_, duration_;
};

/// Error of a step of SineReference::at_steps' recurrence, in ε = 2^-52 of the amplitude.
inline constexpr double kSineRecurrenceUlps = 2.0;

/// offset + (peak_to_peak/2)·sin(2π·f·t + phase), for `periods` periods.
class SineReference final : public Reference {
 public:
  SineReference(double peak_to_peak, double frequency, double offset, double phase, double periods);
  RefPoint at(double t) const noexcept override;
  /// Point 0 is at(t_k0), bit for bit; each next one turns the last by ω·dt (a rotation of
  /// the phasor, no sin or cos). Point i differs from at(t_i) by at most
  /// kSineRecurrenceUlps·(i + 1)·ε of its amplitude (A, A·ω, A·ω² for r, ṙ, r̈), plus
  /// at()'s own rounding of the angle, |θ_i|·ε: rounding adds up along the block, which
  /// the next block's exact restart clears (tests/references/sine_recurrence_test.cpp).
  void at_steps(long long k0, double dt, std::span<RefPoint> out) const noexcept override;
  bool reads_in_blocks() const noexcept override { return true; }
  double duration() const noexcept override { return periods_ / f_; }

 private:
  double half_, f_, offset_, phase_, periods_;
};

/// `count` stairs of `height`, each held for `dwell`; the first stair starts at t = 0.
class StaircaseReference final : public Reference {
 public:
  StaircaseReference(double height, double dwell, int count);
  RefPoint at(double t) const noexcept override;
  double duration() const noexcept override { return dwell_ * count_; }
  std::optional<StaircaseShape> staircase_shape() const override {
    return StaircaseShape{height_, dwell_, count_};
  }

 private:
  double height_, dwell_;
  int count_;
};

/// Triangle wave of `peak_to_peak` about `offset`, starting at the offset and rising.
class TriangleReference final : public Reference {
 public:
  TriangleReference(double peak_to_peak, double frequency, double offset, double periods);
  RefPoint at(double t) const noexcept override;
  double duration() const noexcept override { return periods_ / f_; }
  /// The first turnaround (the peak) a quarter period in, then one every half period.
  std::optional<ScanShape> scan_shape() const override { return ScanShape{0.25 / f_, 0.5 / f_}; }

 private:
  double pp_, f_, offset_, periods_;
};

/// The frequencies of a stepped sine: `points` log-spaced from f_min to f_max, and where
/// `band_points` > 0 that many more evenly spaced from band_min to band_max. A lightly damped
/// closed-loop resonance is a few hertz wide; a log grid of 14 points from 5 Hz to 2 kHz has
/// its neighbours 50 % apart, and on an integral loop at 0.8 of its critical gain reads −0.2 dB
/// where the peak is 12 dB (tests/metrics/stability_measures_test.cpp). The band puts points
/// where the loop's gain changes fast (around the plant's mode), so that the peak is measured.
struct SteppedSineGrid {
  double f_min = 10, f_max = 1000;
  int points = 10;
  double band_min = 0, band_max = 0;
  int band_points = 0;
  /// The frequencies, ascending, each once (two within 1e-9 of each other are one).
  std::vector<double> frequencies() const;
};

/// Stepped sine for a frequency response at the frequencies of `grid`, each a sine of
/// `peak_to_peak` about `offset` that starts at phase 0 and lasts whole periods:
/// ceil(max(settle_periods, settle_min_s·f)) to settle, then `measure_periods` to measure. r
/// is continuous (every segment begins and ends at the offset); ṙ jumps.
class SteppedSineReference final : public Reference {
 public:
  SteppedSineReference(double peak_to_peak, double offset, const SteppedSineGrid& grid, double settle_periods,
                       double settle_min_s, int measure_periods);
  RefPoint at(double t) const noexcept override;
  double duration() const noexcept override { return shape_.segments.back().t_end; }
  std::optional<FrfShape> frf_shape() const override { return shape_; }

 private:
  double half_;
  FrfShape shape_;
};

/// Linear chirp: offset + (peak_to_peak/2)·sin(2π·(f0·t + (f1 − f0)·t²/(2·T))) over T.
class ChirpReference final : public Reference {
 public:
  ChirpReference(double peak_to_peak, double f0, double f1, double offset, double duration);
  RefPoint at(double t) const noexcept override;
  double duration() const noexcept override { return duration_; }

 private:
  double half_, f0_, f1_, offset_, duration_;
};

}  // namespace ctrlbench
