// A controller whose parameter's default lies outside the range it declares: every case that
// takes the default would run with a value the declaration forbids. Its registration must fail.
#include "framework/plugin.hpp"

namespace {
using namespace ctrlbench;

class Gain final : public Controller {
 public:
  explicit Gain(const ParamValues& p) : kp_(p.number("kp")) {}
  void reset(const NominalModel&, double) override {}
  double step(const Sample& s) noexcept override { return -kp_ * s.y; }

 private:
  double kp_;
};
}  // namespace

CTRLBENCH_PLUGIN(registrar) {
  registrar.add_controller<Gain>("test_bad_default", "test plugin: kp defaults to -1 in (0, inf)",
                                 {ParamSpec::number("kp", -1.0, "V/m", Range::positive(), "gain")});
}
