#include "framework/params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

namespace ctrlbench {

std::string format_value(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

bool Range::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::to_string() const {
  return std::string(lo_open ? "(" : "[") + format_value(lo) + ", " + format_value(hi) +
         (hi_open ? ")" : "]");
}

ParamSpec ParamSpec::number(std::string name, double def, std::string unit, Range range,
                            std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::number;
  s.default_number = def;
  s.unit = std::move(unit);
  s.range = range;
  s.description = std::move(description);
  return s;
}

ParamSpec ParamSpec::integer(std::string name, long long def, Range range,
                             std::string description) {
  ParamSpec s = number(std::move(name), static_cast<double>(def), "", range,
                       std::move(description));
  s.type = ParamType::integer;
  return s;
}

ParamSpec ParamSpec::boolean(std::string name, bool def, std::string description) {
  ParamSpec s = number(std::move(name), def ? 1.0 : 0.0, "", Range::closed(0, 1),
                       std::move(description));
  s.type = ParamType::boolean;
  return s;
}

ParamSpec ParamSpec::choice(std::string name, std::string def, std::vector<std::string> choices,
                            std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::choice;
  s.default_choice = std::move(def);
  s.choices = std::move(choices);
  s.description = std::move(description);
  return s;
}

ParamSpec ParamSpec::array(std::string name, const nlohmann::json& def, std::string unit, std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::array;
  s.default_choice = def.is_null() ? std::string() : def.dump();
  s.unit = std::move(unit);
  s.description = std::move(description);
  return s;
}

std::string TuneRange::to_string() const {
  // Appended piece by piece: GCC 12 warns (-Wrestrict) on "[" + std::string.
  std::string out(1, '[');
  out += format_value(min);
  out += ", ";
  out += format_value(max);
  out += scale == TuneScale::log ? "] log" : "] linear";
  return out;
}

ParamSpec ParamSpec::tunable(double min, double max, TuneScale scale) && {
  const bool ok = type == ParamType::number && min < max && range.contains(min) && range.contains(max) &&
                  (scale == TuneScale::linear || min > 0);
  if (!ok) throw std::logic_error("parameter " + name + ": bad tuning range " + TuneRange{min, max, scale}.to_string());
  tune = TuneRange{min, max, scale};
  return std::move(*this);
}

nlohmann::json ParamSpec::default_json() const {
  switch (type) {
    case ParamType::number: return default_number;
    case ParamType::integer: return static_cast<long long>(default_number);
    case ParamType::boolean: return default_number != 0.0;
    case ParamType::choice: return default_choice;
    case ParamType::array: return default_choice.empty() ? nlohmann::json() : nlohmann::json::parse(default_choice);
  }
  return nullptr;
}

namespace {

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += sep;
    out += item;
  }
  return out;
}

// JSON writes NaN and the infinities as null; a message names them.
std::string json_kind(const nlohmann::json& v) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) return "number " + format_value(v.get<double>());
  return std::string(v.type_name()) + " " + v.dump();
}

// A refused value as a message names it: format_value's short form where that reads back as
// the value, else every digit ("0.99999999999999989 is outside [1, inf)", not "1 is outside").
std::string refused_value(double v) {
  const std::string short_form = format_value(v);
  if (!std::isfinite(v) || std::strtod(short_form.c_str(), nullptr) == v) return short_form;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// How deep an array parameter may nest: a matrix is two levels, a list of complex numbers
// ([re, im] pairs) two; three leave room for a list of matrices.
constexpr int kMaxArrayDepth = 3;

// A JSON array whose members are numbers or such arrays, nested `depth` levels at most.
bool is_number_array(const nlohmann::json& v, int depth) {
  if (!v.is_array() || depth < 1) return false;
  return std::all_of(v.begin(), v.end(),
                     [depth](const nlohmann::json& m) { return m.is_number() || is_number_array(m, depth - 1); });
}

}  // namespace

std::string ParamSpec::type_name() const {
  switch (type) {
    case ParamType::number: return "number";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "boolean";
    case ParamType::choice: return "one of " + join(choices, "|");
    case ParamType::array: return "array";
  }
  return "?";
}

const ParamValues::Value& ParamValues::at(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) {
    // A programming error (the code asks for a name it never declared), not a user error.
    throw std::logic_error(owner_ + ": parameter '" + std::string(name) + "' is not declared");
  }
  return it->second;
}

double ParamValues::number(std::string_view name) const { return at(name).number; }
long long ParamValues::integer(std::string_view name) const {
  return static_cast<long long>(at(name).number);
}
bool ParamValues::flag(std::string_view name) const { return at(name).number != 0.0; }
const std::string& ParamValues::choice(std::string_view name) const { return at(name).text; }
nlohmann::json ParamValues::array(std::string_view name) const {
  const Value& v = at(name);
  return v.text.empty() ? nlohmann::json() : nlohmann::json::parse(v.text);
}
bool ParamValues::given(std::string_view name) const { return at(name).given; }

nlohmann::json ParamValues::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, v] : values_) {
    switch (v.type) {
      case ParamType::number: out[name] = v.number; break;
      case ParamType::integer: out[name] = static_cast<long long>(v.number); break;
      case ParamType::boolean: out[name] = v.number != 0.0; break;
      case ParamType::choice: out[name] = v.text; break;
      case ParamType::array: out[name] = v.text.empty() ? nlohmann::json() : nlohmann::json::parse(v.text); break;
    }
  }
  return out;
}

ParamValues validate_params(const ParamSpecs& specs, const nlohmann::json& given,
                            std::string_view owner) {
  const std::string who(owner);
  if (!given.is_null() && !given.is_object()) {
    throw ConfigError(who + ": parameters must be a JSON object, got " + json_kind(given));
  }
  std::vector<std::string> known;
  for (const auto& s : specs) known.push_back(s.name);
  if (given.is_object()) {
    for (const auto& [key, value] : given.items()) {
      bool found = false;
      for (const auto& s : specs) found = found || s.name == key;
      if (!found) {
        throw ConfigError(who + ": unknown parameter '" + key + "'; known: " +
                          (known.empty() ? std::string("(none)") : join(known, ", ")));
      }
    }
  }

  ParamValues out;
  out.owner_ = who;
  for (const auto& s : specs) {
    ParamValues::Value v;
    v.type = s.type;
    v.number = s.default_number;
    v.text = s.default_choice;
    const std::string field = who + "." + s.name;
    if (given.is_object() && given.contains(s.name)) {
      const nlohmann::json& g = given.at(s.name);
      v.given = true;
      switch (s.type) {
        case ParamType::choice: {
          if (!g.is_string()) {
            throw ConfigError(field + ": expected " + s.type_name() + ", got " + json_kind(g));
          }
          v.text = g.get<std::string>();
          bool ok = false;
          for (const auto& c : s.choices) ok = ok || c == v.text;
          if (!ok) {
            throw ConfigError(field + " = \"" + v.text + "\" is not allowed; expected " +
                              s.type_name());
          }
          break;
        }
        case ParamType::boolean:
          if (!g.is_boolean()) {
            throw ConfigError(field + ": expected a boolean, got " + json_kind(g));
          }
          v.number = g.get<bool>() ? 1.0 : 0.0;
          break;
        case ParamType::integer:
          if (!g.is_number_integer()) {
            throw ConfigError(field + ": expected an integer, got " + json_kind(g));
          }
          v.number = static_cast<double>(g.get<long long>());
          break;
        case ParamType::array:
          if (!is_number_array(g, kMaxArrayDepth)) {
            throw ConfigError(field + ": expected an array of numbers (or of such arrays, " +
                              std::to_string(kMaxArrayDepth) + " levels at most), got " + json_kind(g));
          }
          v.text = g.dump();
          break;
        case ParamType::number:
          if (!g.is_number()) {
            throw ConfigError(field + ": expected a number" +
                              (s.unit.empty() ? "" : " in " + s.unit) + ", got " + json_kind(g));
          }
          v.number = g.get<double>();
          break;
      }
      if (s.type == ParamType::number || s.type == ParamType::integer) {
        require_in(field, v.number, s.range, s.unit);
      }
    }
    out.values_.emplace(s.name, std::move(v));
  }
  return out;
}

namespace {

// NaN is no default, for a parameter the code reads only where given (linear2's xi); an
// infinite default is its range's unbounded end, a limit that is off (u_max_v); any other
// default lies inside the range.
bool default_in_range(double d, const Range& range) {
  if (std::isnan(d)) return true;
  if (std::isinf(d)) return d < 0 ? range.lo == d : range.hi == d;
  return range.contains(d);
}

}  // namespace

void check_specs(const ParamSpecs& specs, std::string_view owner) {
  std::set<std::string_view> names;
  for (const ParamSpec& s : specs) {
    const std::string field = std::string(owner) + "." + s.name;
    if (!names.insert(s.name).second) throw ConfigError(field + ": declared twice");
    switch (s.type) {
      case ParamType::number:
      case ParamType::integer:
        if (!default_in_range(s.default_number, s.range)) {
          throw ConfigError(field + ": default " + refused_value(s.default_number) + " is outside its declared range " +
                            s.range.to_string());
        }
        if (s.type == ParamType::integer && std::trunc(s.default_number) != s.default_number) {
          throw ConfigError(field + ": default " + refused_value(s.default_number) + " is not an integer");
        }
        break;
      case ParamType::choice:
        if (std::find(s.choices.begin(), s.choices.end(), s.default_choice) == s.choices.end()) {
          throw ConfigError(field + ": default \"" + s.default_choice + "\" is not one of its choices (" +
                            join(s.choices, "|") + ")");
        }
        break;
      case ParamType::array:
        if (!s.default_choice.empty() &&
            !is_number_array(nlohmann::json::parse(s.default_choice, nullptr, false), kMaxArrayDepth)) {
          throw ConfigError(field + ": default " + s.default_choice + " is not an array of numbers");
        }
        break;
      case ParamType::boolean: break;
    }
  }
}

void require_in(std::string_view field, double value, const Range& range, std::string_view unit) {
  if (std::isfinite(value) && range.contains(value)) return;
  throw ConfigError(std::string(field) + " = " + refused_value(value) +
                    " is outside the allowed range " + range.to_string() +
                    (unit.empty() ? "" : " " + std::string(unit)));
}

std::string describe_params(const ParamSpecs& specs) {
  std::ostringstream os;
  for (const auto& s : specs) {
    os << "  " << s.name << "  (" << s.type_name();
    if (!s.unit.empty()) os << ", " << s.unit;
    os << ")  default " << s.default_json().dump();
    if (s.type == ParamType::number || s.type == ParamType::integer) {
      os << "  range " << s.range.to_string();
    }
    // What a suite's "tune" block may do with it (docs/tuning.md): only numbers are searched,
    // "declared" takes the declared range, any other number needs its min and max.
    if (s.tune) {
      os << "  tunable, declared range " << s.tune->to_string();
    } else {
      os << (s.type == ParamType::number ? "  tunable (no declared range: give min and max)" : "  not tunable");
    }
    os << "\n      " << s.description << "\n";
  }
  return os.str();
}

}  // namespace ctrlbench
