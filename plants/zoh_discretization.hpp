#pragma once
/// @file
/// Exact discretisation of ẍ + a1·ẋ + a0·x = w under a held input w (zero-order hold), by
/// matrix exponential, once per run: x[k+1] = Φ·x[k] + Γ·w[k]. Exact at any period, so the
/// stiff literal reading of Table 1 (fast pole ≈ −3.0e10 1/s) needs no small step.

#include <Eigen/Core>

namespace ctrlbench {

struct ZohDiscretization {
  Eigen::Matrix2d phi;    ///< e^(A·T), state [x, ẋ]
  Eigen::Vector2d gamma;  ///< ∫₀ᵀ e^(A·τ) dτ · [0; 1]
};

/// Φ and Γ of the companion form A = [[0, 1], [−a0, −a1]] over period T.
ZohDiscretization discretize_zoh(double a1, double a0, double T);

/// The contribution to x[k+1] of the input w(t) = e^(−rate·(t − t_k)) over one period: the
/// upper-right column of the exponential of the system augmented with q̇ = −rate·q.
Eigen::Vector2d exponential_input_map(double a1, double a0, double rate, double T);

/// The map from the oscillator state q(t_k) = [sin θ_k, cos θ_k] of a sine input
/// w(t) = sin(θ_k + ω·(t − t_k)) to its exact contribution to x[k+1]: the upper-right block of
/// the exponential of the system augmented with the oscillator q̇ = [[0, ω], [−ω, 0]]·q.
Eigen::Matrix2d sine_input_map(double a1, double a0, double omega, double T);

}  // namespace ctrlbench
