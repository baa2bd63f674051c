// Super-twisting sliding mode control (Levant's second-order SMC), a continuous controller
// widely used on piezoelectric actuators, as a ctrlbench plugin.
//
// On the sliding variable s = ė0 + c·e0 (e0 = y − r), with the nominal model's equivalent
// control, b·u = a1·ẏ + a0·y + r̈ − c·ė0 − k1·|s|^½·sign(s) + v,  v̇ = −k2·sign(s),
// so that ṡ = −k1·|s|^½·sign(s) + v + F_d: s and ṡ reach zero in finite time for any F_d
// with |Ḟ_d| ≤ L when k2 > L and k1 large enough (e.g. k1 = 1.5·√L, k2 = 1.1·L). Unlike a
// first-order SMC the switching acts on u̇, not u: the voltage is continuous.
#include <algorithm>
#include <cmath>

#include "framework/plugin.hpp"

namespace {

using namespace ctrlbench;

class SuperTwisting final : public Controller {
 public:
  explicit SuperTwisting(const ParamValues& p) : c_(p.number("c")), k1_(p.number("k1")), k2_(p.number("k2")) {}

  void reset(const NominalModel& m, double Ts) override {
    a1_ = m.a1;
    a0_ = m.a0;
    b_inv_ = 1.0 / m.b;
    u_min_ = m.u_min;
    u_max_ = m.u_max;
    Ts_ = Ts;
    v_ = 0.0;
    s_ = 0.0;
  }

  double step(const Sample& x) noexcept override {
    const double e0 = x.y - x.r;
    const double e0dot = x.ydot - x.rdot;
    const double s = e0dot + c_ * e0;
    const double sign = (s > 0) - (s < 0);
    const double u = (a1_ * x.ydot + a0_ * x.y + x.rddot - c_ * e0dot - k1_ * std::sqrt(std::abs(s)) * sign + v_) * b_inv_;
    v_ -= Ts_ * k2_ * sign;  // the integral of the switching term
    s_ = s;
    return std::clamp(u, u_min_, u_max_);
  }

  std::vector<std::string> probe_names() const override { return {"s", "v"}; }
  void probes(std::span<double> out) const noexcept override {
    out[0] = s_;
    out[1] = v_;
  }

 private:
  double c_, k1_, k2_;
  double a1_ = 0, a0_ = 0, b_inv_ = 0, u_min_ = 0, u_max_ = 0, Ts_ = 0;
  double v_ = 0, s_ = 0;
};

}  // namespace

CTRLBENCH_PLUGIN(registrar) {
  registrar.add_controller<SuperTwisting>(
      "super_twisting", "super-twisting sliding mode control (plugin example)",
      {ParamSpec::number("c", 2.5e4, "1/s", Range::positive(), "sliding surface s = e0dot + c*e0"),
       ParamSpec::number("k1", 5e3, "m^0.5/s^1.5", Range::positive(), "gain on |s|^0.5 sign(s)"),
       ParamSpec::number("k2", 1e5, "m/s^3", Range::positive(), "gain of the integral of sign(s), above |dF_d/dt|")});
}
