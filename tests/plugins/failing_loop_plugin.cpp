// Controllers whose closed loop cannot be benchmarked: one whose output is not finite (the
// loop diverges at once: a benchmark would time a loop stopped on its first step), and one
// whose reset always throws, a value of no std::exception type.
#include <limits>

#include "framework/plugin.hpp"

namespace {
using namespace ctrlbench;

class NotFinite final : public Controller {
 public:
  explicit NotFinite(const ParamValues&) {}
  void reset(const NominalModel&, double) override {}
  double step(const Sample&) noexcept override { return std::numeric_limits<double>::quiet_NaN(); }
};

class ThrowingReset final : public Controller {
 public:
  explicit ThrowingReset(const ParamValues&) {}
  void reset(const NominalModel&, double) override { throw 7; }
  double step(const Sample&) noexcept override { return 0.0; }
};
}  // namespace

CTRLBENCH_PLUGIN(registrar) {
  registrar.add_controller<NotFinite>("test_diverging", "test plugin: its output is NaN, the loop diverges", {});
  registrar.add_controller<ThrowingReset>("test_throwing_reset", "test plugin: reset throws 7", {});
}
