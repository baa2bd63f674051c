#include "lti/frequency_response.hpp"

#include <numbers>

#include <Eigen/LU>

#include "lti/conversions.hpp"

namespace ctrlbench::lti {

std::complex<double> evaluate(const StateSpace& ss, std::complex<double> v, int input) {
  const auto n = ss.a.rows();
  std::complex<double> h = ss.d(0, input);
  if (n == 0) return h;
  const Eigen::MatrixXcd m = v * Eigen::MatrixXcd::Identity(n, n) - ss.a.cast<std::complex<double>>();
  const Eigen::VectorXcd x = m.partialPivLu().solve(ss.b.col(input).cast<std::complex<double>>());
  return h + (ss.c.cast<std::complex<double>>() * x)(0, 0);
}

std::complex<double> evaluate(const Zpk& zpk, std::complex<double> v) {
  std::complex<double> h = zpk.gain;
  for (const auto& z : zpk.zeros) h *= v - z;
  for (const auto& p : zpk.poles) h /= v - p;
  return h;
}

std::complex<double> evaluate(const TransferFunction& tf, std::complex<double> v) {
  const auto horner = [v](const Polynomial& p) {
    std::complex<double> acc = 0.0;
    for (double c : p) acc = acc * v + c;
    return acc;
  };
  return horner(tf.num) / horner(tf.den);
}

std::complex<double> evaluate(const Sections& sos, std::complex<double> v) {
  std::complex<double> h = 1.0;
  for (const Section& s : sos) h *= evaluate(section_tf(s), v);
  return h;
}

std::vector<std::complex<double>> discrete_response(const StateSpace& ss, double dt, const std::vector<double>& hz,
                                                    int input) {
  std::vector<std::complex<double>> out;
  for (double f : hz) out.push_back(evaluate(ss, std::polar(1.0, 2.0 * std::numbers::pi * f * dt), input));
  return out;
}

}  // namespace ctrlbench::lti
