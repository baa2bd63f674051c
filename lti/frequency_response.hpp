#pragma once
/// @file
/// A system's response at a point of the complex plane: s = jω for a continuous one, z = e^(jωT)
/// for a discrete one.

#include <complex>
#include <vector>

#include "lti/lti_model.hpp"

namespace ctrlbench::lti {

/// C·(vI − A)⁻¹·B + D for input `input`.
std::complex<double> evaluate(const StateSpace& ss, std::complex<double> v, int input = 0);
/// k·Π(v − zᵢ)/Π(v − pᵢ).
std::complex<double> evaluate(const Zpk& zpk, std::complex<double> v);
/// The product of the sections at v.
std::complex<double> evaluate(const Sections& sos, std::complex<double> v);
/// num(v)/den(v) by Horner's rule.
std::complex<double> evaluate(const TransferFunction& tf, std::complex<double> v);

/// The response of a discrete system of period `dt` at each frequency of `hz`: at e^(j·2π·f·dt).
std::vector<std::complex<double>> discrete_response(const StateSpace& ss, double dt, const std::vector<double>& hz,
                                                    int input = 0);

}  // namespace ctrlbench::lti
