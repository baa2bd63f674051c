#include "lti/expm_balanced.hpp"

#include <cmath>

#include <unsupported/Eigen/MatrixFunctions>

namespace ctrlbench::lti {
namespace {

// Parlett and Reinsch's iteration: scale row and column i by a power of 2 until the norms of
// the off-diagonal row and column are within a factor 2 of each other. Returns the diagonal.
Eigen::VectorXd balancing_scale(Eigen::MatrixXd& m) {
  const auto n = m.rows();
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  bool changed = true;
  for (int sweep = 0; changed && sweep < 100; ++sweep) {
    changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double col = m.col(i).lpNorm<1>() - std::abs(m(i, i));
      const double row = m.row(i).lpNorm<1>() - std::abs(m(i, i));
      if (col == 0.0 || row == 0.0) continue;
      double f = 1.0;
      double c = col;
      while (c < row / 2.0) c *= 2.0, f *= 2.0;
      while (c >= row * 2.0) c /= 2.0, f /= 2.0;
      if ((c + row / f) < 0.95 * (col + row)) {
        d(i) *= f;
        m.col(i) *= f;
        m.row(i) /= f;
        changed = true;
      }
    }
  }
  return d;
}

}  // namespace

Eigen::MatrixXd expm_balanced(const Eigen::MatrixXd& m) {
  Eigen::MatrixXd balanced = m;
  const Eigen::VectorXd d = balancing_scale(balanced);  // balanced = D⁻¹·M·D
  const Eigen::MatrixXd e = balanced.exp();
  return d.asDiagonal() * e * d.cwiseInverse().asDiagonal();
}

}  // namespace ctrlbench::lti
