#pragma once
/// @file
/// The built-in waveforms. Each validates at construction (ConfigError names the field).

#include "references/reference.hpp"

namespace ctrlbench {

/// Step of `amplitude` at `start`; with `smoothing` > 0 a minimum-jerk (quintic) rise over that
/// time, so ṙ and r̈ stay finite.
class StepReference final : public Reference {
 public:
  StepReference(double amplitude, double start, double smoothing, double duration);
  RefPoint at(double t) const noexcept override;
  double duration() const noexcept override { return duration_; }
  std::optional<StepShape> step_shape() const override { return StepShape{start_, 0.0, amplitude_}; }

 private:
  double amplitude_, start_, smoothing_, duration_;
};

/// offset + (peak_to_peak/2)·sin(2π·f·t + phase), for `periods` periods.
class SineReference final : public Reference {
 public:
  SineReference(double peak_to_peak, double frequency, double offset, double phase, double periods);
  RefPoint at(double t) const noexcept override;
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

 private:
  double pp_, f_, offset_, periods_;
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
