#include "references/approach.hpp"

#include "framework/params.hpp"

namespace ctrlbench {

ApproachedReference::ApproachedReference(std::unique_ptr<Reference> inner, double approach_s, double settle_s)
    : inner_(std::move(inner)),
      rise_(inner_->at(0.0).r, 0.0, approach_s, approach_s + settle_s + 1.0),
      t0_(approach_s + settle_s) {
  require_in("approach_s", approach_s, Range::non_negative(), "s");
  require_in("settle_s", settle_s, Range::non_negative(), "s");
  if (inner_->staircase_shape()) {
    throw ConfigError("approach_s, settle_s: a staircase counts its stairs from t = 0 and cannot be approached");
  }
}

RefPoint ApproachedReference::at(double t) const noexcept {
  if (t < t0_) return rise_.at(t);  // the rise, then r0 held
  return inner_->at(t - t0_);
}

std::optional<StepShape> ApproachedReference::step_shape() const {
  auto s = inner_->step_shape();
  if (s) s->t_step += t0_;
  return s;
}

std::optional<ScanShape> ApproachedReference::scan_shape() const {
  auto s = inner_->scan_shape();
  if (s) s->t_first += t0_;
  return s;
}

std::optional<HoldShape> ApproachedReference::hold_shape() const {
  auto s = inner_->hold_shape();
  if (s) s->t_start += t0_;
  return s;
}

std::optional<FrfShape> ApproachedReference::frf_shape() const {
  auto s = inner_->frf_shape();
  if (s) {
    for (FrfSegment& seg : s->segments) {
      seg.t_begin += t0_;
      seg.t_measure += t0_;
      seg.t_end += t0_;
    }
  }
  return s;
}

}  // namespace ctrlbench
