#include "core/json_field.hpp"

#include <stdexcept>

namespace ctrlbench {
namespace {

// What was found, for a message: its kind and (the start of) its text.
std::string found(const nlohmann::json& v) {
  constexpr std::size_t kMaxShown = 40;
  std::string text = v.dump();
  if (text.size() > kMaxShown) text = text.substr(0, kMaxShown) + "...";
  return std::string(v.type_name()) + " " + text;
}

}  // namespace

JsonField JsonField::at(const std::string& key) const {
  if (!object().contains(key)) throw std::runtime_error(member_path(key) + ": missing");
  return JsonField(value_.at(key), member_path(key));
}

JsonField JsonField::operator[](std::size_t i) const {
  if (i >= list().size()) fail("expected more than " + std::to_string(i) + " elements, got " + std::to_string(value_.size()));
  return JsonField(value_.at(i), path_ + "[" + std::to_string(i) + "]");
}

const nlohmann::json& JsonField::object() const {
  if (!value_.is_object()) expected("an object");
  return value_;
}

const nlohmann::json& JsonField::list() const {
  if (!value_.is_array()) expected("a list");
  return value_;
}

void JsonField::fail(const std::string& what) const {
  throw std::runtime_error((path_.empty() ? std::string("the top level") : path_) + ": " + what);
}

void JsonField::expected(const std::string& what) const { fail("expected " + what + ", got " + found(value_)); }

}  // namespace ctrlbench
