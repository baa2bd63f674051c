// The realization the loop runs keeps a 10th-order controller's response at its resonances,
// where the same system as a direct-form polynomial does not.
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "lti/conversions.hpp"
#include "lti/frequency_response.hpp"
#include "lti/realization.hpp"

namespace ctrlbench::lti {
namespace {

using Complex = std::complex<double>;

// Five lightly damped pole pairs at 500..580 Hz and five notch zero pairs between them, at
// 100 kHz: the clustered poles of a resonance-damping controller.
struct TenthOrder {
  double T = 1e-5;
  Zpk zpk;
  std::vector<double> resonances_hz;
};

TenthOrder tenth_order() {
  TenthOrder t;
  t.zpk.gain = 1.0;
  for (int k = 0; k < 5; ++k) {
    const double f = 500.0 + 20.0 * k, zeta = 0.002;
    const double theta = 2.0 * std::numbers::pi * f * t.T;
    const Complex p = std::polar(std::exp(-zeta * theta), theta);
    const Complex z = std::polar(std::exp(-0.2 * zeta * theta), theta * (1.0 + 0.01));
    t.zpk.poles.insert(t.zpk.poles.end(), {p, std::conj(p)});
    t.zpk.zeros.insert(t.zpk.zeros.end(), {z, std::conj(z)});
    t.resonances_hz.push_back(f);
  }
  return t;
}

// The coefficients of Π(z − rᵢ) in double: what a direct-form realization stores.
Polynomial expanded(const std::vector<Complex>& r) {
  std::vector<Complex> c{1.0};
  for (const Complex& x : r) {
    c.push_back(0.0);
    for (std::size_t i = c.size() - 1; i > 0; --i) c[i] -= x * c[i - 1];
  }
  Polynomial out;
  for (const Complex& v : c) out.push_back(v.real());
  return out;
}

// Evaluated in long double, so that what is lost is the coefficients' rounding alone.
Complex horner_long(const Polynomial& p, Complex z) {
  std::complex<long double> acc = 0.0L, zz(z.real(), z.imag());
  for (double c : p) acc = acc * zz + static_cast<long double>(c);
  return {static_cast<double>(acc.real()), static_cast<double>(acc.imag())};
}

TEST(Realization, TenthOrderKeepsItsResonancesWhereTheDirectFormLosesThem) {
  const TenthOrder t = tenth_order();
  const Realization r = realize(to_state_space(t.zpk));
  ASSERT_EQ(r.ss.order(), 10);
  const Polynomial num = expanded(t.zpk.zeros), den = expanded(t.zpk.poles);
  double worst_realized = 0.0, best_direct = INFINITY;
  for (double f : t.resonances_hz) {
    const Complex z = std::polar(1.0, 2.0 * std::numbers::pi * f * t.T);
    const Complex exact = evaluate(t.zpk, z);
    worst_realized = std::max(worst_realized, std::abs(evaluate(r.ss, z) - exact) / std::abs(exact));
    best_direct = std::min(best_direct, std::abs(horner_long(num, z) / horner_long(den, z) - exact) / std::abs(exact));
  }
  EXPECT_LT(worst_realized, 1e-6);
  EXPECT_GT(best_direct, 1e-6);
  std::printf("10th order at its resonances: realization max relative error %.3g, direct form min %.3g\n",
              worst_realized, best_direct);
}

TEST(Realization, IsAnOrthogonalChangeOfBasisWithTheRowsItSkipsZero) {
  const TenthOrder t = tenth_order();
  const StateSpace ss = to_state_space(t.zpk);
  const Realization r = realize(ss);
  for (double f : {10.0, 510.0, 3000.0, 40000.0}) {
    const Complex z = std::polar(1.0, 2.0 * std::numbers::pi * f * t.T);
    EXPECT_LT(std::abs(evaluate(r.ss, z) - evaluate(ss, z)) / std::abs(evaluate(ss, z)), 1e-10) << f;
  }
  for (int i = 0; i < r.ss.order(); ++i) {
    for (int j = 0; j < r.row_begin[static_cast<std::size_t>(i)]; ++j) EXPECT_EQ(r.ss.a(i, j), 0.0);
    EXPECT_GE(r.row_begin[static_cast<std::size_t>(i)], i - 1);
  }
}

}  // namespace
}  // namespace ctrlbench::lti
