#pragma once
/// @file
/// The realization a loop runs: the discrete state space in the real Schur basis of its A,
/// x̃ = Uᵀ·x with A = U·T·Uᵀ (U orthogonal). The change of basis is orthogonal, so it costs
/// no accuracy; the poles sit on T's diagonal 1x1 and 2x2 blocks, where rounding a
/// coefficient moves a pole by a rounding of itself. (A direct-form polynomial's
/// coefficients move clustered poles by far more: docs/lti.md, and the 10th-order test.)
/// T is upper quasi-triangular: row i is zero left of its block.

#include <vector>

#include "lti/lti_model.hpp"

namespace ctrlbench::lti {

struct Realization {
  StateSpace ss;                ///< a = T, b = Uᵀ·B, c = C·U, d = D
  std::vector<int> row_begin;   ///< per row of a: the first column that may be non-zero
};

Realization realize(const StateSpace& discrete);

}  // namespace ctrlbench::lti
