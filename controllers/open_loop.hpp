#pragma once
/// @file
/// An open-loop input source: u(t) is a waveform (a Reference read in volts), whatever the
/// plant does. It exercises plants without a feedback law, e.g. the hysteresis loop of the
/// paper's Figure 1.

#include <memory>

#include "framework/controller.hpp"
#include "framework/reference.hpp"

namespace ctrlbench {

class OpenLoopInput final : public Controller {
 public:
  explicit OpenLoopInput(std::unique_ptr<Reference> waveform) : waveform_(std::move(waveform)) {}
  void reset(const NominalModel&, double) override {}
  double step(const Sample& s) noexcept override { return waveform_->at(s.t).r; }
  const Reference& waveform() const noexcept { return *waveform_; }

 private:
  std::unique_ptr<Reference> waveform_;
};

}  // namespace ctrlbench
