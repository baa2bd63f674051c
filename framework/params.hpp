#pragma once
/// @file
/// Declared parameters: every tunable value of a controller, plant or reference is declared
/// once (name, default, unit, allowed range, one-line description). The declaration drives
/// validation at construction, listings, and later tuning.

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/config_error.hpp"

namespace ctrlbench {

/// An interval of allowed values; each end open or closed.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true;
  bool hi_open = true;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, true}; }

  bool contains(double v) const;
  /// "(0.5, 1)", "[0, inf)"
  std::string to_string() const;
};

/// array: a JSON array of numbers or of such arrays (a polynomial, a matrix row-major), its
/// shape checked by what reads it; its default (JSON text) may be empty: none, read only where
/// given.
enum class ParamType { number, integer, boolean, choice, array };

/// How a tuner moves along a parameter: in equal steps of the value (linear) or of its
/// logarithm (log: a gain known only to a decade or so).
enum class TuneScale { linear, log };

/// The interval a tuner searches when a suite says `"tune": "declared"`: wider than any one
/// plant's good values, narrower than the allowed range (which may reach 0 or infinity).
struct TuneRange {
  double min = 0.0;
  double max = 0.0;
  TuneScale scale = TuneScale::linear;
  /// "[1, 100] log"
  std::string to_string() const;
};

/// The declaration of one parameter.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::number;
  double default_number = 0.0;         ///< number, integer and boolean (0/1) defaults
  std::string default_choice;          ///< choice default; an array's as JSON text ("" for none)
  std::vector<std::string> choices;    ///< allowed values of a choice
  std::string unit;                    ///< SI unit, "" when dimensionless
  Range range;                         ///< allowed values of number and integer
  std::string description;             ///< one line
  std::optional<TuneRange> tune;       ///< set for parameters a tuner may search (numbers only)

  static ParamSpec number(std::string name, double def, std::string unit, Range range,
                          std::string description);
  static ParamSpec integer(std::string name, long long def, Range range, std::string description);
  static ParamSpec boolean(std::string name, bool def, std::string description);
  static ParamSpec choice(std::string name, std::string def, std::vector<std::string> choices,
                          std::string description);
  /// An array parameter; `def` is its default (null: none, the parameter is read only where given).
  static ParamSpec array(std::string name, const nlohmann::json& def, std::string unit, std::string description);

  /// This spec, declared tunable over [min, max]. Throws std::logic_error for a range that is
  /// empty, outside `range`, or log through 0 (a declaration is code, not user input).
  ParamSpec tunable(double min, double max, TuneScale scale) &&;

  /// The default as JSON.
  nlohmann::json default_json() const;
  /// "number", "integer", "boolean", "array" or "one of a|b|c".
  std::string type_name() const;
};

using ParamSpecs = std::vector<ParamSpec>;

/// Validated parameter values: every declared name is present (given or default).
class ParamValues {
 public:
  double number(std::string_view name) const;
  long long integer(std::string_view name) const;
  bool flag(std::string_view name) const;
  const std::string& choice(std::string_view name) const;
  /// An array parameter's value (given or default), null where it has neither.
  nlohmann::json array(std::string_view name) const;
  /// True when the value was given rather than defaulted.
  bool given(std::string_view name) const;

  /// Every value, resolved (defaults filled in), as a JSON object.
  nlohmann::json to_json() const;

 private:
  friend ParamValues validate_params(const ParamSpecs&, const nlohmann::json&, std::string_view);
  struct Value {
    double number = 0.0;
    std::string text;  ///< a choice's text; an array's JSON text ("" for none)
    ParamType type = ParamType::number;
    bool given = false;
  };
  const Value& at(std::string_view name) const;
  std::map<std::string, Value, std::less<>> values_;
  std::string owner_;
};

/// Checks `given` (a JSON object, or null for all defaults) against `specs`.
/// Throws ConfigError naming `owner.field`, the value and the allowed range for an unknown
/// key, a wrong type, a non-finite number or a value out of range.
ParamValues validate_params(const ParamSpecs& specs, const nlohmann::json& given,
                            std::string_view owner);

/// Checks a declaration, for what registers it (a plugin's is not the project's code): throws
/// ConfigError naming `owner.name` for a name declared twice, a number or integer default that
/// lies outside its range (an integer's not whole; NaN is "no default", for a parameter read
/// only where given; an infinity is allowed as the range's unbounded end: a limit that is off),
/// a choice default that is not one of its choices.
void check_specs(const ParamSpecs& specs, std::string_view owner);

/// Throws ConfigError "field = value is outside the allowed range (lo, hi) unit" unless
/// `value` is finite and inside `range`. For checks in constructors used directly from code.
void require_in(std::string_view field, double value, const Range& range,
                std::string_view unit = "");

/// Human-readable table of specs (name, type, default, unit, range, description).
std::string describe_params(const ParamSpecs& specs);

}  // namespace ctrlbench
