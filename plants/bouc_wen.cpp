#include "plants/bouc_wen.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <boost/numeric/odeint.hpp>

#include "framework/params.hpp"

namespace ctrlbench {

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
  // From h ≥ −h_sat, a rising input reaches 0 after at most q0 = log1p(c·h_sat/(α·d))/c
  // (c = β − γ; h_sat/(α·d) when c = 0), then needs c·q > kExpm1IsMinusOneBeyond on the
  // branch towards the bound (c = β + γ). The margins (1e-9 relative on h_sat, 1e-6 on q)
  // cover the rounding of h near the bound and of these constants.
  h_sat_ = bound_ * (1 + 1e-9);
  const double c = p.beta - p.gamma;
  const double q0 = c > 0 ? std::log1p(c * h_sat_ / ad_) / c : h_sat_ / ad_;
  q_sat_ = closed_form_ ? (q0 + kExpm1IsMinusOneBeyond / (p.beta + p.gamma)) * (1 + 1e-6)
                        : std::numeric_limits<double>::infinity();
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
