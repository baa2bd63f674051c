#pragma once
// Controllers that exist only for tests of the runner and of timing.

#include <stdexcept>

#include "bench/builtins.hpp"
#include "controllers/controller.hpp"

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

inline Registries registries_with_test_controllers() {
  Registries r = builtin_registries();
  r.controllers.add({"slow_test", "test only: about 2 us a step", {},
                     [](const ParamValues&) { return std::make_unique<SlowController>(); }, "test"});
  r.controllers.add({"throwing_test", "test only: reset throws", {},
                     [](const ParamValues&) { return std::make_unique<ThrowingController>(); }, "test"});
  r.controllers.add({"alternating_test", "test only: u alternates every period", {},
                     [](const ParamValues&) { return std::make_unique<AlternatingController>(); }, "test"});
  return r;
}

}  // namespace ctrlbench::testing
