#include "plants/zoh_discretization.hpp"

#include <cmath>

#include <unsupported/Eigen/MatrixFunctions>

namespace ctrlbench {
namespace {

// The companion matrix is badly scaled (entries 1 and −a0 ≈ −1.5e12 for the literal reading),
// and Eigen's scaling-and-squaring exponential does not balance: its small entries come out
// with relative errors of 1e-5. In scaled coordinates [x, ẋ/√a0] the same system reads
// Ã = [[0, √a0], [−√a0, −a1]], whose exponential is accurate to rounding; e^(A·T) is
// S⁻¹·e^(Ã·T)·S with S = diag(1, 1/√a0). Inputs enter through the column [0, √a0] and are
// scaled back by 1/a0 (S·B/√a0 = [0, 1/a0]).
template <int N>
Eigen::Matrix<double, N, N> scaled_system(double a1, double a0) {
  const double w = std::sqrt(a0);
  Eigen::Matrix<double, N, N> m = Eigen::Matrix<double, N, N>::Zero();
  m(0, 1) = w;
  m(1, 0) = -w;
  m(1, 1) = -a1;
  m(1, 2) = w;
  return m;
}

Eigen::Matrix2d unscale_phi(const Eigen::Matrix2d& phi_s, double a0) {
  const double w = std::sqrt(a0);
  Eigen::Matrix2d phi = phi_s;
  phi(0, 1) = phi_s(0, 1) / w;
  phi(1, 0) = phi_s(1, 0) * w;
  return phi;
}

// Γ in original coordinates from the top-right block of the scaled exponential.
template <class Block>
auto unscale_input(const Block& g, double a0) {
  auto out = g.eval();
  out.row(0) *= 1.0 / a0;
  out.row(1) *= std::sqrt(a0) / a0;
  return out;
}

}  // namespace

ZohDiscretization discretize_zoh(double a1, double a0, double T) {
  // exp([[Ã, B̃], [0, 0]]·T) = [[Φ̃, Γ̃], [0, 1]] (Van Loan).
  const Eigen::Matrix3d e = (scaled_system<3>(a1, a0) * T).exp();
  return {unscale_phi(e.topLeftCorner<2, 2>(), a0),
          unscale_input(e.topRightCorner<2, 1>(), a0)};
}

Eigen::Vector2d exponential_input_map(double a1, double a0, double rate, double T) {
  Eigen::Matrix3d m = scaled_system<3>(a1, a0);
  m(2, 2) = -rate;
  const Eigen::Matrix3d e = (m * T).exp();
  return unscale_input(e.topRightCorner<2, 1>(), a0);
}

Eigen::Matrix2d sine_input_map(double a1, double a0, double omega, double T) {
  // The input sin θ is the first state of the oscillator q̇ = [[0, ω], [−ω, 0]]·q.
  Eigen::Matrix4d m = scaled_system<4>(a1, a0);
  m(2, 3) = omega;
  m(3, 2) = -omega;
  const Eigen::Matrix4d e = (m * T).exp();
  return unscale_input(e.topRightCorner<2, 2>(), a0);
}

}  // namespace ctrlbench
