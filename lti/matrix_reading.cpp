#include "lti/matrix_reading.hpp"

#include <cmath>

#include "core/config_error.hpp"

namespace ctrlbench::lti {
namespace {

// Appended piece by piece: GCC 12 warns (-Wrestrict) on "[" + std::string.
std::string at(const std::string& field, std::size_t i) {
  std::string out = field;
  out += '[';
  out += std::to_string(i);
  out += ']';
  return out;
}

void require_array(const nlohmann::json& v, const std::string& field, const char* what) {
  if (!v.is_array()) throw ConfigError(field + ": expected " + std::string(what) + ", got " + v.dump());
}

// Conjugates are compared to a relative 1e-12: what an export from double precision writes.
bool conjugates(std::complex<double> a, std::complex<double> b) {
  return std::abs(a - std::conj(b)) <= 1e-12 * std::max(1.0, std::abs(a));
}

std::string pair_text(std::complex<double> z) {
  std::string out(1, '[');
  out += format_value(z.real());
  out += ", ";
  out += format_value(z.imag());
  out += ']';
  return out;
}

}  // namespace

double read_finite(const nlohmann::json& v, const std::string& field) {
  if (!v.is_number()) throw ConfigError(field + ": expected a number, got " + v.dump());
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw ConfigError(field + " = " + format_value(x) + " is not finite");
  return x;
}

std::vector<double> read_vector(const nlohmann::json& v, const std::string& field) {
  require_array(v, field, "an array of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(read_finite(v[i], at(field, i)));
  return out;
}

std::vector<std::complex<double>> read_complex_list(const nlohmann::json& v, const std::string& field) {
  require_array(v, field, "an array of numbers and [re, im] pairs");
  std::vector<std::complex<double>> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].is_array()) {
      if (v[i].size() != 2) throw ConfigError(at(field, i) + ": expected [re, im], got " + v[i].dump());
      out.emplace_back(read_finite(v[i][0], at(field, i) + "[0]"), read_finite(v[i][1], at(field, i) + "[1]"));
    } else {
      out.emplace_back(read_finite(v[i], at(field, i)), 0.0);
    }
  }
  // Each complex value takes one unused conjugate: a pair of equal values needs two conjugates.
  std::vector<bool> used(out.size(), false);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].imag() == 0.0 || used[i]) continue;
    bool found = false;
    for (std::size_t j = i + 1; j < out.size() && !found; ++j) {
      if (!used[j] && out[j].imag() != 0.0 && conjugates(out[i], out[j])) found = used[j] = true;
    }
    if (!found) {
      throw ConfigError(at(field, i) + " = " + pair_text(out[i]) + " has no conjugate " + pair_text(std::conj(out[i])) +
                        " in " + field + ": a real system's complex values come in conjugate pairs");
    }
    used[i] = true;
  }
  return out;
}

Eigen::MatrixXd read_matrix(const nlohmann::json& v, const std::string& field, int cols) {
  require_array(v, field, "a matrix (an array of rows)");
  if (v.empty()) return Eigen::MatrixXd(0, cols < 0 ? 0 : cols);
  const auto width = cols >= 0 ? static_cast<std::size_t>(cols) : (v[0].is_array() ? v[0].size() : 0);
  Eigen::MatrixXd m(static_cast<Eigen::Index>(v.size()), static_cast<Eigen::Index>(width));
  for (std::size_t i = 0; i < v.size(); ++i) {
    require_array(v[i], at(field, i), "a row (an array of numbers)");
    if (v[i].size() != width) {
      throw ConfigError(at(field, i) + ": " + std::to_string(v[i].size()) + " columns, expected " +
                        std::to_string(width) + (cols >= 0 ? "" : " (as row 0)"));
    }
    for (std::size_t j = 0; j < width; ++j) {
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = read_finite(v[i][j], at(at(field, i), j));
    }
  }
  return m;
}

}  // namespace ctrlbench::lti
