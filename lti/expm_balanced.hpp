#pragma once
/// @file
/// The matrix exponential of a badly scaled matrix. Eigen's scaling-and-squaring exponential
/// does not balance, and a continuous system in SI units mixes entries of 1 and 1e9 (a kHz
/// resonance's ω²): its small entries would come out with relative errors of 1e-5. Balanced
/// first by a diagonal similarity of powers of 2 (exact in floating point, as LAPACK's
/// dgebal), exponentiated, and scaled back: e^M = D·e^(D⁻¹·M·D)·D⁻¹.

#include <Eigen/Core>

namespace ctrlbench::lti {

Eigen::MatrixXd expm_balanced(const Eigen::MatrixXd& m);

}  // namespace ctrlbench::lti
