#pragma once
/// @file
/// Reads the one form of an lti entry out of its given fields (docs/lti.md): num/den, or
/// zeros/poles/gain, or A/B/C/D, or sos. Every refusal is a ConfigError naming the field, the
/// value and the bound.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "lti/lti_model.hpp"

namespace ctrlbench::lti {

/// The highest order an entry may have: past it a double-precision design is rarely what a
/// lab meant, and a step's cost grows as the order squared.
inline constexpr int kMaxOrder = 32;

/// The form given in `fields` (an object holding only the given members among num, den,
/// zeros, poles, gain, A, B, C, D, sos), checked: exactly one form, complete; finite numbers;
/// proper; den's leading coefficient non-zero; conjugate pairs; A square and B, C, D of its
/// sizes with `inputs` columns (C and D one row); order ≤ kMaxOrder. `owner` prefixes each
/// field ("lti").
Form read_form(const nlohmann::json& fields, std::string_view owner, int inputs = 1);

/// True when `fields` holds a member of any form.
bool has_form(const nlohmann::json& fields);

}  // namespace ctrlbench::lti
