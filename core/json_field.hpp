#pragma once
/// @file
/// Reading a JSON document that came from outside (a report, a shard) member by member, each
/// with its path in the document: whatever is missing or of the wrong kind is a
/// std::runtime_error naming the path, what was expected and what was found
/// ("runs[3].timing.max_ns: expected a number, got string \"fast\""), never the JSON library's
/// own text (type_error, out_of_range), which names neither. The caller adds the file's name.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

class JsonField {
 public:
  /// `value` at `path` ("" for the document itself); `value` must outlive the field.
  JsonField(const nlohmann::json& value, std::string path = "") : value_(value), path_(std::move(path)) {}

  const nlohmann::json& json() const { return value_; }
  const std::string& path() const { return path_; }
  bool is_null() const { return value_.is_null(); }

  /// Whether this is an object with member `key`.
  bool has(const std::string& key) const { return value_.is_object() && value_.contains(key); }
  /// Member `key` of this object: this must be an object and have it.
  JsonField at(const std::string& key) const;
  /// Element `i` of this list: this must be a list of more than `i` elements.
  JsonField operator[](std::size_t i) const;
  /// The elements of this list (it must be one).
  std::size_t size() const { return list().size(); }
  /// This object's members, in the document's (sorted) order.
  template <class F>
  void for_each_member(F&& f) const {
    for (auto it = object().begin(); it != object().end(); ++it) f(it.key(), JsonField(it.value(), member_path(it.key())));
  }

  /// This value as a T: std::string, bool, double (any number), an integer type (an integer
  /// of its range; unsigned: not negative), a std::vector of those, or nlohmann::json.
  template <class T>
  T get() const;
  /// Member `key` as a T, or `fallback` when this object has no such member.
  template <class T>
  T get_or(const std::string& key, T fallback) const {
    return has(key) ? at(key).get<T>() : fallback;
  }

  /// Throws "PATH: what".
  [[noreturn]] void fail(const std::string& what) const;
  /// Throws "PATH: expected EXPECTED, got KIND VALUE".
  [[noreturn]] void expected(const std::string& what) const;

  const nlohmann::json& object() const;  ///< this, which must be an object
  const nlohmann::json& list() const;    ///< this, which must be a list

 private:
  std::string member_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  template <class T>
  static const char* kind_of();
  /// An integer (not 3.0) within T's range: the library's conversion would wrap or truncate.
  template <class T>
  bool fits_integer() const {
    using Limits = std::numeric_limits<T>;
    if (value_.is_number_unsigned()) return value_.get<std::uint64_t>() <= static_cast<std::uint64_t>(Limits::max());
    if (!value_.is_number_integer()) return false;
    const std::int64_t v = value_.get<std::int64_t>();  // signed: built in memory, or negative
    if (v >= 0) return static_cast<std::uint64_t>(v) <= static_cast<std::uint64_t>(Limits::max());
    return std::is_signed_v<T> && v >= static_cast<std::int64_t>(Limits::min());
  }

  const nlohmann::json& value_;
  std::string path_;
};

template <class T>
const char* JsonField::kind_of() {
  if constexpr (std::is_same_v<T, std::string>) return "a string";
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  if constexpr (std::is_floating_point_v<T>) return "a number";
  if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T> && !std::is_same_v<T, bool>) return "a non-negative integer";
  if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) return "an integer";
  return "a value";
}

template <class T>
T JsonField::get() const {
  if constexpr (std::is_same_v<T, nlohmann::json>) {
    return value_;
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!value_.is_string()) expected(kind_of<T>());
    return value_.get<std::string>();
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!value_.is_boolean()) expected(kind_of<T>());
    return value_.get<bool>();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!value_.is_number()) expected(kind_of<T>());
    return value_.get<T>();
  } else if constexpr (std::is_integral_v<T>) {
    if (!fits_integer<T>()) expected(kind_of<T>());
    return value_.get<T>();
  } else {  // std::vector<E>
    std::vector<typename T::value_type> out;
    out.reserve(size());
    for (std::size_t i = 0; i < value_.size(); ++i) out.push_back((*this)[i].template get<typename T::value_type>());
    return out;
  }
}

}  // namespace ctrlbench
