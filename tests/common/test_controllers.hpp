#pragma once
// Controllers that exist only for tests of the runner and of timing.

#include <stdexcept>

#include "bench/builtins.hpp"
#include "framework/controller.hpp"

namespace ctrlbench::testing {

/// Deliberately slow: a chain of dependent multiply-adds, about 2 µs a step.
class SlowController final : public Controller {
 public:
  void reset(const NominalModel&, double) override {}
  double step(const Sample& s) noexcept override {
    double x = s.y;
    for (int i = 0; i < 2000; ++i) x = x * 0.999999 + 1e-12;
    return -1e6 * x;
  }
};

/// Throws on reset: a case that fails with status error.
class ThrowingController final : public Controller {
 public:
  void reset(const NominalModel&, double) override { throw std::runtime_error("reset failed on purpose"); }
  double step(const Sample&) noexcept override { return 0.0; }
};

/// u = ±1 mV, the sign flipping every period: the pattern of a sampled sliding mode's u.
class AlternatingController final : public Controller {
 public:
  void reset(const NominalModel&, double) override { sign_ = 1.0; }
  double step(const Sample&) noexcept override {
    sign_ = -sign_;
    return 1e-3 * sign_;
  }

 private:
  double sign_ = 1.0;
};

/// u = u_v whatever it measures: an open loop whose steady state on linear2 is b·u_v/a0.
class ConstantController final : public Controller {
 public:
  explicit ConstantController(double u) : u_(u) {}
  void reset(const NominalModel&, double) override {}
  double step(const Sample&) noexcept override { return u_; }

 private:
  double u_;
};

/// u = 1e-3·a0/b of the model it is given: on linear2 its steady state is 1 mm times the true
/// b over the model's b, which shows whether it was given the drawn plant or the nominal one.
class ModelScaledController final : public Controller {
 public:
  void reset(const NominalModel& m, double) override { u_ = 1e-3 * m.a0 / m.b; }
  double step(const Sample&) noexcept override { return u_; }

 private:
  double u_ = 0;
};

inline Registries registries_with_test_controllers() {
  Registries r = builtin_registries();
  r.controllers.add({"slow_test", "test only: about 2 us a step", {},
                     [](const ParamValues&) { return std::make_unique<SlowController>(); }, "test"});
  r.controllers.add({"throwing_test", "test only: reset throws", {},
                     [](const ParamValues&) { return std::make_unique<ThrowingController>(); }, "test"});
  r.controllers.add({"alternating_test", "test only: u alternates every period", {},
                     [](const ParamValues&) { return std::make_unique<AlternatingController>(); }, "test"});
  r.controllers.add({"constant_test", "test only: u = u_v",
                     {ParamSpec::number("u_v", 1.0, "V", Range::any(), "the output")},
                     [](const ParamValues& p) { return std::make_unique<ConstantController>(p.number("u_v")); }, "test"});
  r.controllers.add({"model_scaled_test", "test only: u = 1e-3 a0/b of its model", {},
                     [](const ParamValues&) { return std::make_unique<ModelScaledController>(); }, "test"});
  return r;
}

}  // namespace ctrlbench::testing
