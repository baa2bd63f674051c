#pragma once
/// @file
/// The text of the exception being handled, whatever was thrown: a plugin may throw an int
/// or a type of its own, and that must become an error message, not std::terminate.

#include <string>

namespace ctrlbench {

/// Call inside a `catch (...)` block only. std::exception: its what(); a C string or a
/// std::string thrown by value: the text; anything else: says so.
std::string current_exception_text();

}  // namespace ctrlbench
