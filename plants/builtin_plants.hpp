#pragma once
/// @file
/// The built-in plants: `linear2` (eq. (3)), `pea_bouc_wen` (eq. (30)–(31)) and its presets
/// `li2014` (Table 1 read as coefficients, the default) and `li2014_literal` (read literally),
/// and `nanopositioner_100um`, a realistic stage (docs/nanopositioner.md).

#include <numbers>

#include "framework/registries.hpp"

namespace ctrlbench {

/// Table 1 of the paper.
namespace table1 {
inline constexpr double xi = 1.2315e4;
inline constexpr double wn = 1.2225e6;
inline constexpr double k = 1.7339e-6;   ///< m/V
inline constexpr double alpha = 0.3575;
inline constexpr double beta = 0.0364;
inline constexpr double gamma = 0.0272;
}  // namespace table1

/// The `nanopositioner_100um` stage (docs/nanopositioner.md, the nanopositioner sources table).
namespace nanopositioner {
inline constexpr double omega = 2 * std::numbers::pi * 750.0;  ///< first resonance, rad/s
inline constexpr double zeta = 0.01;
inline constexpr double k = 1.02e-6;        ///< static gain, m/V
inline constexpr double range_m = 120e-6;   ///< sensor range (18-bit ADC over it)
inline constexpr double velocity_filter_hz = 2e3;  ///< cut-off of the filtered difference
inline constexpr double dt_s = 50e-6;       ///< servo period, 20 kHz
}  // namespace nanopositioner

void register_builtin_plants(PlantRegistry& registry);

}  // namespace ctrlbench
