#pragma once
/// @file
/// The one exception type for bad configuration: thrown at construction, never in a hot loop.

#include <stdexcept>
#include <string>

namespace ctrlbench {

/// A configuration value that cannot be used. The message names the field, the value and
/// what was expected, e.g. "pea_bouc_wen.alpha = -0.1 is outside (0, inf)".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Formats a double for an error message: shortest form that round-trips well enough to read.
std::string format_value(double v);

}  // namespace ctrlbench
