#include "lti/discretize.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "lti/expm_balanced.hpp"

namespace ctrlbench::lti {

StateSpace c2d_zoh(const StateSpace& ss, double T) {
  const auto n = ss.a.rows(), m = ss.b.cols();
  Eigen::MatrixXd em = Eigen::MatrixXd::Zero(n + m, n + m);
  em.topLeftCorner(n, n) = ss.a * T;
  em.topRightCorner(n, m) = ss.b * T;
  const Eigen::MatrixXd e = expm_balanced(em);
  return {e.topLeftCorner(n, n), e.topRightCorner(n, m), ss.c, ss.d};
}

StateSpace c2d_foh(const StateSpace& ss, double T) {
  const auto n = ss.a.rows(), m = ss.b.cols();
  Eigen::MatrixXd em = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
  em.block(0, 0, n, n) = ss.a * T;
  em.block(0, n, n, m) = ss.b * T;
  em.block(n, n + m, m, m).setIdentity();
  const Eigen::MatrixXd e = expm_balanced(em);
  const Eigen::MatrixXd m11 = e.block(0, 0, n, n), m12 = e.block(0, n, n, m), m13 = e.block(0, n + m, n, m);
  return {m11, m12 - m13 + m11 * m13, ss.c, ss.d + ss.c * m13};
}

StateSpace c2d_tustin(const StateSpace& ss, double T, double prewarp_rad_s) {
  // Tustin with prewarp is tustin at the period whose 2/T' is ω0/tan(ω0·T/2).
  const double t = prewarp_rad_s > 0.0 ? 2.0 * std::tan(prewarp_rad_s * T / 2.0) / prewarp_rad_s : T;
  const auto n = ss.a.rows();
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd m = id - 0.5 * t * ss.a;
  const Eigen::PartialPivLU<Eigen::MatrixXd> ima(m);
  StateSpace d;
  d.a = ima.solve(id + 0.5 * t * ss.a);
  d.b = ima.solve(t * ss.b);
  d.c = Eigen::PartialPivLU<Eigen::MatrixXd>(m.transpose()).solve(ss.c.transpose()).transpose();
  d.d = ss.d + 0.5 * ss.c * d.b;
  return d;
}

Zpk c2d_matched(const Zpk& c, double T) {
  using Complex = std::complex<double>;
  Zpk d;
  for (const Complex& p : c.poles) d.poles.push_back(std::exp(p * T));
  for (const Complex& z : c.zeros) d.zeros.push_back(std::exp(z * T));
  for (std::size_t i = c.zeros.size() + 1; i < c.poles.size(); ++i) d.zeros.emplace_back(-1.0, 0.0);
  const double tol = std::sqrt(std::numeric_limits<double>::epsilon());
  double w_c = 0.0;
  const auto near = [&](const std::vector<Complex>& v) {
    for (const Complex& x : v) {
      if (std::abs(x - w_c) < tol) return true;
    }
    return false;
  };
  while (near(c.poles) || near(c.zeros)) w_c += 0.1 / T;
  const Complex w_d = std::exp(w_c * T);
  Complex k = c.gain;
  for (const Complex& z : c.zeros) k *= w_c - z;
  for (const Complex& p : c.poles) k /= w_c - p;
  for (const Complex& p : d.poles) k *= w_d - p;
  for (const Complex& z : d.zeros) k /= w_d - z;
  d.gain = k.real();
  return d;
}

}  // namespace ctrlbench::lti
