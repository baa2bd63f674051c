#include "core/stats/exact_tests.hpp"

#include <algorithm>
#include <stdexcept>

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/hypergeometric.hpp>

namespace ctrlbench::stats {

double fisher_exact_p(std::size_t k1, std::size_t n1, std::size_t k2, std::size_t n2) {
  if (k1 > n1 || k2 > n2) throw std::invalid_argument("fisher_exact_p: a count above its total");
  if (n1 == 0 || n2 == 0) return 1.0;
  // The first row's count given the margins: n1 draws from n1 + n2 of which k1 + k2 succeed.
  const auto total = static_cast<unsigned>(n1 + n2), successes = static_cast<unsigned>(k1 + k2);
  const boost::math::hypergeometric_distribution<double> h(successes, static_cast<unsigned>(n1), total);
  const unsigned lo = successes > n2 ? successes - static_cast<unsigned>(n2) : 0;
  const unsigned hi = std::min(successes, static_cast<unsigned>(n1));
  // Tables as probable as the observed one within rounding count as no less extreme
  // (R's fisher.test uses the same relative margin, 1e-7).
  const double observed = boost::math::pdf(h, static_cast<unsigned>(k1)) * (1 + 1e-7);
  double p = 0;
  for (unsigned x = lo; x <= hi; ++x) {
    const double px = boost::math::pdf(h, x);
    if (px <= observed) p += px;
  }
  return std::min(p, 1.0);
}

double mcnemar_exact_p(std::size_t b, std::size_t c) {
  if (b + c == 0) return 1.0;
  const boost::math::binomial_distribution<double> d(static_cast<double>(b + c), 0.5);
  return std::min(1.0, 2 * boost::math::cdf(d, static_cast<double>(std::min(b, c))));
}

}  // namespace ctrlbench::stats
