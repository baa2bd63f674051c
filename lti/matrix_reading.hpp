#pragma once
/// @file
/// Numbers, complex numbers and matrices out of the JSON arrays of an lti entry, each refusal a
/// ConfigError naming the field (with its index), the value and what was expected.

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace ctrlbench::lti {

/// A finite number; `field` names it in the error ("lti.num[2]").
double read_finite(const nlohmann::json& v, const std::string& field);
/// An array of finite numbers.
std::vector<double> read_vector(const nlohmann::json& v, const std::string& field);
/// An array of numbers (real) or [re, im] pairs, each complex value with its conjugate in the list.
std::vector<std::complex<double>> read_complex_list(const nlohmann::json& v, const std::string& field);
/// A row-major matrix: an array of rows, each an array of `cols` finite numbers (any equal
/// count where `cols` < 0). An empty array is a matrix of no rows.
Eigen::MatrixXd read_matrix(const nlohmann::json& v, const std::string& field, int cols = -1);

}  // namespace ctrlbench::lti
