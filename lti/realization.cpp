#include "lti/realization.hpp"

#include <Eigen/Eigenvalues>

namespace ctrlbench::lti {

Realization realize(const StateSpace& discrete) {
  const auto n = discrete.a.rows();
  Realization r;
  if (n == 0) {
    r.ss = discrete;
    return r;
  }
  const Eigen::RealSchur<Eigen::MatrixXd> schur(discrete.a);
  const Eigen::MatrixXd& u = schur.matrixU();
  r.ss.a = schur.matrixT();
  r.ss.b = u.transpose() * discrete.b;
  r.ss.c = discrete.c * u;
  r.ss.d = discrete.d;
  r.row_begin.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool in_block = i > 0 && r.ss.a(i, i - 1) != 0.0;  // the lower row of a 2x2 block
    const Eigen::Index begin = in_block ? i - 1 : i;
    r.row_begin[static_cast<std::size_t>(i)] = static_cast<int>(begin);
    r.ss.a.row(i).head(begin).setZero();
  }
  return r;
}

}  // namespace ctrlbench::lti
