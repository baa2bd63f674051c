#pragma once
/// @file
/// A report's numbers in JSON: NaN and infinities have no JSON form, so they are written as
/// null and read back as NaN.

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "core/json_field.hpp"

namespace ctrlbench::report {

inline nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

inline double number(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

/// A number of a document being read, or null: NaN; anything else names the field.
inline double number(const JsonField& j) { return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>(); }

}  // namespace ctrlbench::report
