// Controllers that fail in ways a plugin from elsewhere may: a constructor that throws what
// is not a std::exception, a reset that throws in the timing phase only, a step that calls
// exit(). Each must end as its case's error or crash, never as a silent run without a report.
#include <cstdlib>

#include "framework/plugin.hpp"

namespace {
using namespace ctrlbench;

struct NotAStdException {
  int code;
};

class ThrowingConstructor final : public Controller {
 public:
  explicit ThrowingConstructor(const ParamValues&) { throw 42; }
  void reset(const NominalModel&, double) override {}
  double step(const Sample&) noexcept override { return 0.0; }
};

// The simulation resets an instance once; the timing phase resets its fresh instance before
// every repetition.
class ThrowingInTiming final : public Controller {
 public:
  explicit ThrowingInTiming(const ParamValues&) {}
  void reset(const NominalModel&, double) override {
    if (++resets_ == 2) throw NotAStdException{7};
  }
  double step(const Sample&) noexcept override { return 0.0; }

 private:
  int resets_ = 0;
};

class Exiting final : public Controller {
 public:
  explicit Exiting(const ParamValues&) {}
  void reset(const NominalModel&, double) override { calls_ = 0; }
  double step(const Sample&) noexcept override {
    if (++calls_ == 100) std::exit(0);  // "success", 100 steps in
    return 0.0;
  }

 private:
  int calls_ = 0;
};
}  // namespace

CTRLBENCH_PLUGIN(registrar) {
  registrar.add_controller<ThrowingConstructor>("test_throwing_constructor", "test plugin: its constructor throws 42", {});
  registrar.add_controller<ThrowingInTiming>("test_throwing_in_timing",
                                             "test plugin: reset throws a non-std type the second time", {});
  registrar.add_controller<Exiting>("test_exiting", "test plugin: step() calls exit(0) after 100 steps", {});
}
