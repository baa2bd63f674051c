#include "controllers/tsm_smdo.hpp"

#include <algorithm>
#include <cmath>

#include "controllers/terminal_powers.hpp"
#include "core/params.hpp"

namespace ctrlbench {

TsmSmdo::TsmSmdo(const TsmSmdoParams& p) : p_(p) {
  const char* who = p.observer ? "tsm_smdo." : "tsm.";
  auto field = [who](const char* name) { return std::string(who) + name; };
  require_in(field("mu"), p.mu, Range::positive());
  require_in(field("lambda"), p.lambda, Range::open(0.5, 1.0));
  require_in(field("rho"), p.rho, Range::open(0.0, 1.0));
  require_in(field("k0"), p.k0, Range::positive(), "1/s");
  require_in(field("k1"), p.k1, Range::positive(), "1/s");
  require_in(field("k2"), p.k2, Range::positive());
  require_in(field("delta"), p.delta, Range::positive(), "m");
  if (p.observer) {
    require_in(field("tau"), p.tau, Range::positive(), "s");
    require_in(field("d_eps"), p.d_eps, Range::positive(), "m/s^2");
  }
}

void TsmSmdo::reset(const NominalModel& m, double Ts) {
  require_in("tsm.Ts", Ts, Range::positive(), "s");
  require_in("tsm.model.b", std::abs(m.b), Range::positive(), "m/(V s^2)");
  a1_ = m.a1;
  a0_ = m.a0;
  b_ = m.b;
  b_inv_ = 1.0 / m.b;
  u_min_ = m.u_min;
  u_max_ = m.u_max;
  Ts_ = Ts;
  mu_lambda_ = p_.mu * p_.lambda;
  delta_pow_ = std::pow(p_.delta, p_.lambda - 1.0);
  rho_is_half_ = p_.rho == 0.5;
  // Exact discretisation of τ·v̇_eq = v − v_eq over one period (eq. 20).
  filter_gain_ = p_.observer ? -std::expm1(-Ts / p_.tau) : 0.0;
  i1_ = i2_ = z_ = f_hat_ = 0.0;
  s_ = sigma_ = e_ = 0.0;
}

double TsmSmdo::step(const Sample& x) noexcept {
  const double e0 = x.y - x.r;        // eq. (8)
  const double e0dot = x.ydot - x.rdot;
  i1_ += Ts_ * e0;
  double e, edot, k0_term;
  if (p_.as_printed) {
    // eq. (9) as printed: e = ė01 + k0·e02 with ė01 = e0, ė02 = e01; eq. (12) without k0.
    i2_ += Ts_ * i1_;
    e = e0 + p_.k0 * i2_;
    edot = e0dot + p_.k0 * i1_;
    k0_term = 0.0;
  } else {
    e = e0 + p_.k0 * i1_;
    edot = e0dot + p_.k0 * e0;
    k0_term = p_.k0 * e0dot;
  }
  const TerminalPowers pw = terminal_powers(std::abs(e), p_.lambda, p_.delta, delta_pow_);
  const double s = edot + p_.mu * std::copysign(pw.abs_pow_lambda, e);  // eq. (10)
  const double ebar = pw.guarded_pow_lambda_m1 * edot;                  // eq. (14)
  const double a = -a1_ * x.ydot - a0_ * x.y + k0_term + mu_lambda_ * ebar - x.rddot;
  const double reach = p_.k1 * s + p_.k2 * reaching_power(s, p_.rho, rho_is_half_);
  const double u = std::clamp((-a - reach - f_hat_) * b_inv_, u_min_, u_max_);  // eq. (22)

  if (p_.observer) {
    // eq. (15)–(21): σ = s + z, v = (D+ε)·sign(σ), ż = −A − b·u − v, v_eq low-passed.
    const double sigma = s + z_;
    const double v = sigma > 0 ? p_.d_eps : (sigma < 0 ? -p_.d_eps : 0.0);
    z_ += Ts_ * (-a - b_ * u - v);
    f_hat_ += filter_gain_ * (v - f_hat_);
    sigma_ = sigma;
  }
  s_ = s;
  e_ = e;
  return u;
}

std::vector<std::string> TsmSmdo::probe_names() const {
  if (p_.observer) return {"s", "e_aux", "sigma", "f_hat"};
  return {"s", "e_aux"};
}

void TsmSmdo::probes(std::span<double> out) const noexcept {
  out[0] = s_;
  out[1] = e_;
  if (p_.observer) {
    out[2] = sigma_;
    out[3] = f_hat_;
  }
}

}  // namespace ctrlbench
