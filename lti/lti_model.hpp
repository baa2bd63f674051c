#pragma once
/// @file
/// The four forms a linear time-invariant system is given in (docs/lti.md), as they are read:
/// a transfer function in descending powers, zeros-poles-gain, a state space with one output,
/// second-order sections. Continuous or discrete is said beside them (lti/lti_design.hpp).

#include <array>
#include <complex>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace ctrlbench::lti {

/// Coefficients in descending powers of s or z: {1, 2, 3} is v² + 2v + 3.
using Polynomial = std::vector<double>;

struct TransferFunction {
  Polynomial num, den;  ///< den[0] ≠ 0, num no longer than den (proper)
};

struct Zpk {
  std::vector<std::complex<double>> zeros, poles;  ///< complex ones come with their conjugates
  double gain = 1.0;
};

/// One output; b has a column per input (1, or 2 for [r; y]).
struct StateSpace {
  Eigen::MatrixXd a, b, c, d;
  int order() const { return static_cast<int>(a.rows()); }
  int inputs() const { return static_cast<int>(b.cols()); }
};

/// SciPy's layout [b0, b1, b2, a0, a1, a2]: (b0·v² + b1·v + b2)/(a0·v² + a1·v + a2), which for a
/// discrete section is SciPy's (b0 + b1·z⁻¹ + b2·z⁻²)/(a0 + a1·z⁻¹ + a2·z⁻²).
using Section = std::array<double, 6>;
using Sections = std::vector<Section>;

using Form = std::variant<TransferFunction, Zpk, StateSpace, Sections>;

}  // namespace ctrlbench::lti
