#pragma once
/// @file
/// A reference reached from rest: a stage starts at 0 m, and a test at an operating point
/// (a step from 50 µm, a scan about 50 µm) first moves there. The approach is a minimum-jerk
/// rise from 0 to r0 = inner.at(0).r over `approach_s`, then r0 is held for `settle_s`, then
/// the inner reference runs, shifted by T0 = approach_s + settle_s. Metrics start at T0:
/// the approach is not part of the test.

#include <memory>

#include "framework/reference.hpp"
#include "references/waveforms.hpp"

namespace ctrlbench {

class ApproachedReference final : public Reference {
 public:
  /// Throws ConfigError for negative times, and for a staircase (its metrics count stairs
  /// from t = 0).
  ApproachedReference(std::unique_ptr<Reference> inner, double approach_s, double settle_s);
  RefPoint at(double t) const noexcept override;
  double duration() const noexcept override { return t0_ + inner_->duration(); }
  std::optional<StepShape> step_shape() const override;
  std::optional<ScanShape> scan_shape() const override;
  std::optional<HoldShape> hold_shape() const override;
  std::optional<FrfShape> frf_shape() const override;
  double evaluation_start() const noexcept override { return t0_ + inner_->evaluation_start(); }

 private:
  std::unique_ptr<Reference> inner_;
  StepReference rise_;  // 0 → r0, minimum jerk over approach_s
  double t0_;
};

}  // namespace ctrlbench
