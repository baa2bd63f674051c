#pragma once
/// @file
/// Between the forms. Nothing goes through the polynomial of a whole system unless it was
/// given as one: a zpk or sos becomes a state space section by section (each section's
/// states scaled to balance), and a transfer function is factored first (its roots, as
/// numpy.roots: the eigenvalues of its companion matrix).

#include <complex>
#include <vector>

#include "lti/lti_model.hpp"

namespace ctrlbench::lti {

/// The roots of `p` (descending powers; leading zeros ignored).
std::vector<std::complex<double>> roots(const Polynomial& p);

/// A section's numerator and denominator with leading zeros dropped and a common factor v
/// cancelled (SciPy's first-order section [b0, b1, 0, 1, a1, 0]).
TransferFunction section_tf(const Section& s);

/// Zeros, poles and gain of a transfer function or sections; of a state space's input
/// `input` (the transmission zeros, gain matched at a point away from poles and zeros).
Zpk to_zpk(const TransferFunction& tf);
Zpk to_zpk(const Sections& sos);
Zpk to_zpk(const StateSpace& ss, int input = 0);
Zpk to_zpk(const Form& form, int input = 0);

/// A state space of any form (one input, or the A/B/C/D form as given).
StateSpace to_state_space(const Form& form);
StateSpace to_state_space(const Zpk& zpk);
StateSpace to_state_space(const Sections& sos);

/// The transmission zeros of a state space's input `input`: the eigenvalues of A − B·D⁻¹·C
/// where D ≠ 0, else the finite generalized eigenvalues of the pencil [[A, B], [C, D]] − λ·[[I, 0], [0, 0]].
std::vector<std::complex<double>> transmission_zeros(const StateSpace& ss, int input = 0);

/// A one-input form (not A/B/C/D) as its sections' state spaces, first to last: in series
/// they are to_state_space(form). A substitution (tustin, matched) applied to each section is
/// applied to the whole, and keeps each section's cancellations (tustin's zeros at z = −1)
/// within the section, where they cost digits of that section only.
std::vector<StateSpace> sections_of(const Form& form);
/// `parts` in series, the first's output the second's input.
StateSpace in_series(const std::vector<StateSpace>& parts);

/// The states of `form`'s state space.
int order_of(const Form& form);

}  // namespace ctrlbench::lti
