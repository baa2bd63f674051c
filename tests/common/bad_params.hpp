#pragma once
// Every way a value given for a registered entry's declared parameters can be wrong, and the
// ConfigError each must raise, worked out from the declarations (framework/params.hpp): a test
// runs it over every entry of a registry, so an entry added later is checked without a list.
//
// - a number or integer just outside each finite end of its Range (the end itself where it
//   is open; the next double, or the next integer, beyond it where it is closed), NaN, and
//   +inf and -inf where the Range leaves them out: "<name>.<param> = <value> is outside the
//   allowed range <range>[ <unit>]", the value spelt so that it reads back as itself;
// - an integer given NaN or an infinity: "<name>.<param>: expected an integer, got number <value>";
// - a choice given a value it does not list: "<name>.<param> = "<value>" is not allowed;
//   expected one of a|b|c";
// - a value of the wrong JSON type: "<name>.<param>: expected <type>, got <kind> <value>";
// - a parameter it does not declare: "<name>: unknown parameter '<p>'; known: a, b, c".
// And the other side of each finite end: the value just inside it is accepted.

#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "framework/params.hpp"

namespace ctrlbench::testing {

/// The message of the ConfigError that creating `name` with `params` throws; nothing when it
/// builds (any other exception fails the test).
template <class R>
std::optional<std::string> config_error_of(const R& registry, const std::string& name, const nlohmann::json& params) {
  try {
    registry.create(name, params);
  } catch (const ConfigError& e) {
    return std::string(e.what());
  } catch (const std::exception& e) {
    ADD_FAILURE() << name << " with " << params.dump() << ": not a ConfigError: " << e.what();
    return std::string();
  }
  return std::nullopt;
}

/// True when `text` spells `v`: strtod reads all of it back as the same double (NaN as NaN).
inline bool reads_back_as(const std::string& text, double v) {
  if (text.empty()) return false;
  char* end = nullptr;
  const double back = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return false;
  return std::isnan(v) ? std::isnan(back) : back == v && std::signbit(back) == std::signbit(v);
}

/// Expects `text` to be `head`, then a spelling of `v`, then `tail`.
inline void expect_value_between(const std::string& text, const std::string& head, double v, const std::string& tail) {
  const bool framed = text.size() >= head.size() + tail.size() && text.compare(0, head.size(), head) == 0 &&
                      text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
  if (!framed) {
    ADD_FAILURE() << "message: " << text << "\n   wanted: " << head << "<" << v << ">" << tail;
    return;
  }
  const std::string value = text.substr(head.size(), text.size() - head.size() - tail.size());
  EXPECT_TRUE(reads_back_as(value, v)) << "message: " << text << "\n  the value is spelt \"" << value
                                       << "\", which does not read back as " << std::hexfloat << v;
}

/// The values just outside and just inside each finite end of a number's or an integer's range.
struct Ends {
  std::vector<double> outside, inside;
};

inline Ends ends_of(const ParamSpec& s) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const bool integer = s.type == ParamType::integer;
  Ends e;
  if (std::isfinite(s.range.lo)) {
    const double lo = integer ? (s.range.lo_open ? std::floor(s.range.lo) : std::ceil(s.range.lo) - 1) : s.range.lo;
    e.outside.push_back(s.range.lo_open || integer ? lo : std::nextafter(lo, -inf));
    e.inside.push_back(integer ? lo + 1 : s.range.lo_open ? std::nextafter(lo, inf) : lo);
  }
  if (std::isfinite(s.range.hi)) {
    const double hi = integer ? (s.range.hi_open ? std::ceil(s.range.hi) : std::floor(s.range.hi) + 1) : s.range.hi;
    e.outside.push_back(s.range.hi_open || integer ? hi : std::nextafter(hi, inf));
    e.inside.push_back(integer ? hi - 1 : s.range.hi_open ? std::nextafter(hi, -inf) : hi);
  }
  return e;
}

/// `v` as the JSON a suite gives for `s`: an integer for an integer parameter.
inline nlohmann::json as_json(const ParamSpec& s, double v) {
  if (s.type == ParamType::integer && std::isfinite(v)) return static_cast<long long>(v);
  return v;
}

inline std::string joined(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : sep) + item;
  return out;
}

/// Checks every refusal above (and the acceptance of the values just inside each end) for
/// the entry `name` of `registry`; returns how many values it tried. A value just inside an
/// end is given alone, and the entry built with it (`build_inside`), which also holds a
/// constructor's own checks to the declared range; an entry whose factory needs parameters
/// given together (linear2's xi, wn and k) checks it against the declaration alone.
template <class R>
int check_bad_params(const R& registry, const std::string& name, bool build_inside = true) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const ParamSpecs& specs = registry.get(name).specs;
  int tried = 0;
  auto refused = [&](const std::string& param, const nlohmann::json& value) {
    ++tried;
    const std::optional<std::string> e = config_error_of(registry, name, nlohmann::json{{param, value}});
    if (!e) ADD_FAILURE() << name << "." << param << " = " << value.dump() << " was accepted";
    return e.value_or("");
  };

  std::vector<std::string> names;
  for (const ParamSpec& s : specs) names.push_back(s.name);
  for (const char* unknown : {"no_such_parameter", ""}) {
    const std::string e = refused(unknown, 1.0);
    EXPECT_EQ(e, name + ": unknown parameter '" + unknown + "'; known: " + (names.empty() ? "(none)" : joined(names, ", ")));
  }

  for (const ParamSpec& s : specs) {
    SCOPED_TRACE(name + "." + s.name + " (" + s.type_name() + ")");
    const std::string field = name + "." + s.name;
    switch (s.type) {
      case ParamType::number:
      case ParamType::integer: {
        const std::string tail = " is outside the allowed range " + s.range.to_string() + (s.unit.empty() ? "" : " " + s.unit);
        const Ends ends = ends_of(s);
        for (double v : ends.outside) expect_value_between(refused(s.name, as_json(s, v)), field + " = ", v, tail);
        for (double v : ends.inside) {
          ++tried;
          const nlohmann::json given{{s.name, as_json(s, v)}};
          std::optional<std::string> e;
          if (build_inside) {
            e = config_error_of(registry, name, given);
          } else {
            try {
              validate_params(specs, given, name);
            } catch (const ConfigError& error) {
              e = error.what();
            }
          }
          EXPECT_FALSE(e) << field << " = " << given[s.name].dump() << " is inside " << s.range.to_string()
                          << " but was refused: " << e.value_or("");
        }
        for (double v : {nan, inf, -inf}) {
          if (!std::isnan(v) && s.range.contains(v)) continue;  // an end closed at infinity
          const std::string e = refused(s.name, v);
          if (s.type == ParamType::integer) {
            expect_value_between(e, field + ": expected an integer, got number ", v, "");
          } else {
            expect_value_between(e, field + " = ", v, tail);
          }
        }
        EXPECT_EQ(refused(s.name, "1"), field + ": expected " + (s.type == ParamType::integer ? "an integer" : "a number") +
                                            (s.type == ParamType::number && !s.unit.empty() ? " in " + s.unit : "") +
                                            ", got string \"1\"");
        if (s.type == ParamType::integer) {
          EXPECT_EQ(refused(s.name, 1.5), field + ": expected an integer, got number 1.5");
        }
        break;
      }
      case ParamType::boolean:
        EXPECT_EQ(refused(s.name, 1), field + ": expected a boolean, got number 1");
        EXPECT_EQ(refused(s.name, "true"), field + ": expected a boolean, got string \"true\"");
        break;
      case ParamType::array: {
        const std::string expected = field + ": expected an array of numbers (or of such arrays, 3 levels at most), got ";
        EXPECT_EQ(refused(s.name, 1), expected + "number 1");
        EXPECT_EQ(refused(s.name, nlohmann::json::array({"1"})), expected + "array [\"1\"]");
        EXPECT_EQ(refused(s.name, nlohmann::json::parse("[[[[1]]]]")), expected + "array [[[[1]]]]");
        break;
      }
      case ParamType::choice: {
        const std::string choices = joined(s.choices, "|");
        const std::vector<std::string> bad_choices = {"no_such_choice", "", s.choices.empty() ? "x" : s.choices.front() + " "};
        for (const std::string& bad : bad_choices) {
          EXPECT_EQ(refused(s.name, bad), field + " = \"" + bad + "\" is not allowed; expected one of " + choices);
        }
        EXPECT_EQ(refused(s.name, 1), field + ": expected one of " + choices + ", got number 1");
        break;
      }
    }
  }
  return tried;
}

}  // namespace ctrlbench::testing
