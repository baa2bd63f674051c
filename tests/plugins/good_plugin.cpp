// A well-formed test plugin: a proportional controller and a ramp reference.
#include "framework/plugin.hpp"

namespace {
using namespace ctrlbench;

class Proportional final : public Controller {
 public:
  explicit Proportional(const ParamValues& p) : kp_(p.number("kp")) {}
  void reset(const NominalModel&, double) override {}
  double step(const Sample& s) noexcept override { return kp_ * (s.r - s.y); }

 private:
  double kp_;
};

class Ramp final : public Reference {
 public:
  explicit Ramp(const ParamValues& p) : rate_(p.number("rate_m_s")) {}
  RefPoint at(double t) const noexcept override { return {rate_ * t, rate_, 0.0}; }
  double duration() const noexcept override { return 1e-3; }

 private:
  double rate_;
};
}  // namespace

CTRLBENCH_PLUGIN(registrar) {
  registrar.add_controller<Proportional>("test_proportional", "test plugin: u = kp (r - y)",
                                         {ParamSpec::number("kp", 1e6, "V/m", Range::positive(), "gain")});
  registrar.add_reference<Ramp>("test_ramp", "test plugin: r = rate t",
                                {ParamSpec::number("rate_m_s", 1e-3, "m/s", Range::any(), "slope")});
}
