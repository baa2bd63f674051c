#include "plants/bouc_wen.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <boost/numeric/odeint.hpp>

#include "core/params.hpp"

namespace ctrlbench {
namespace {

// (1 − e^(−x))/x for x ≥ 0: the exact gain of dh/dq = a − c·h over q, divided by q.
// A ZOH input at a short period moves by small increments (x ≈ 1e-5 in closed loop at
// 10 ns), where the series 1 − x/2 + x²/6 − x³/24 + x⁴/120 is exact to rounding
// (remainder ≤ x⁵/720 < 2e-18 below 1e-3) and costs a few multiply-adds instead of an
// expm1 and a division. It sits on the loop's critical path (u → h → x → y → u), so it is
// evaluated in Estrin's form, three operations deep instead of Horner's eight.
double one_minus_exp_ratio(double x) noexcept {
  if (x < 1e-3) {
    constexpr double c1 = -1.0 / 2, c2 = 1.0 / 6, c3 = -1.0 / 24, c4 = 1.0 / 120;
    const double x2 = x * x;
    return (1.0 + c1 * x) + x2 * ((c2 + c3 * x) + x2 * c4);
  }
  return -std::expm1(-x) / x;
}
// log(1 + x)/x, continuous at 0.
double log1p_ratio(double x) noexcept { return x == 0.0 ? 1.0 : std::log1p(x) / x; }

}  // namespace

BoucWen::BoucWen(const BoucWenParams& p) : p_(p) {
  require_in("bouc_wen.alpha", p.alpha, Range::positive());
  require_in("bouc_wen.d", p.d, Range::positive(), "m/V");
  require_in("bouc_wen.beta", p.beta, Range::positive());
  // |γ| ≤ β keeps h bounded for every input (β − γ ≥ 0 on the branch towards zero).
  require_in("bouc_wen.gamma", p.gamma, Range::closed(-p.beta, p.beta), "(|gamma| <= beta)");
  require_in("bouc_wen.n", p.n, Range::at_least(1.0));
  ad_ = p.alpha * p.d;
  bound_ = std::pow(ad_ / (p.beta + p.gamma), 1.0 / p.n);
  closed_form_ = p.n == 1.0;
}

// dh/dq = α·d − β·h − γ·|h| for q ≥ 0 (increasing input, n = 1). On h < 0 the decay rate is
// c = β − γ ≥ 0 and h rises through zero after q0 = log(1 − c·h/(α·d))/c; on h ≥ 0 it is
// β + γ and h approaches the bound α·d/(β + γ).
double BoucWen::rise(double h, double q) const noexcept {
  if (h < 0.0) {
    const double c = p_.beta - p_.gamma;
    // h rises monotonically, so it has not crossed zero iff the end value is still negative;
    // only a crossing needs q0 (and its logarithm).
    const double end = h + (ad_ - c * h) * q * one_minus_exp_ratio(c * q);
    if (end < 0.0) return end;
    const double q0 = (-h / ad_) * log1p_ratio(-c * h / ad_);
    q = std::max(q - q0, 0.0);
    h = 0.0;
  }
  const double c = p_.beta + p_.gamma;
  return h + (ad_ - c * h) * q * one_minus_exp_ratio(c * q);
}

double BoucWen::jump_closed_form(double h, double du) const noexcept {
  if (du > 0.0) return rise(h, du);
  if (du < 0.0) return -rise(-h, -du);  // the law is odd in (h, u)
  return h;
}

double BoucWen::slope(double h, double direction) const noexcept {
  const double ahn = std::pow(std::abs(h), p_.n);
  const double hn1 = p_.n == 1.0 ? h : std::copysign(ahn, h);  // h·|h|^(n−1)
  return ad_ - (direction >= 0 ? 1.0 : -1.0) * p_.beta * hn1 - p_.gamma * ahn;
}

double BoucWen::rate(double h, double udot) const noexcept { return udot * slope(h, udot); }

double BoucWen::rate_dh(double h, double udot) const noexcept {
  const double a = std::abs(h);
  const double dn = p_.n * (p_.n == 1.0 ? 1.0 : std::pow(a, p_.n - 1.0));  // d|h|^n/d|h|
  const double s = udot >= 0 ? 1.0 : -1.0;
  const double sh = h >= 0 ? 1.0 : -1.0;
  return udot * (-s * p_.beta * dn - p_.gamma * dn * sh);
}

double BoucWen::jump_odeint(double h, double du) const noexcept {
  if (du == 0.0) return h;
  namespace odeint = boost::numeric::odeint;
  using State = std::array<double, 1>;
  const double s = du > 0 ? 1.0 : -1.0;
  auto system = [&](const State& x, State& dxdq, double) { dxdq[0] = slope(x[0], s) * s; };
  const double tol = 1e-12;
  auto stepper = odeint::make_controlled<odeint::runge_kutta_dopri5<State>>(tol * bound_, tol);
  State x{h};
  const double q = std::abs(du);
  odeint::integrate_adaptive(stepper, system, x, 0.0, q, q / 8);
  return x[0];
}

}  // namespace ctrlbench
