#pragma once
/// @file
/// The one check of the command line's floating-point options. CLI11's PositiveNumber and
/// Range compare against their bounds, and NaN compares false with every bound: `--case-timeout
/// nan` passed them and disabled the timeout. Every floating-point option of every subcommand
/// is a positive, finite number (tests/cli/number_options_test.cpp holds each to it).

#include <CLI/CLI.hpp>

namespace ctrlbench::cli {

/// Refuses what is not a number, NaN, infinities, zero and negative values, naming the value:
/// "--dt: nan is not a finite number > 0".
const CLI::Validator& positive_finite();

}  // namespace ctrlbench::cli
