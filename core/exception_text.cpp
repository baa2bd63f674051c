#include "core/exception_text.hpp"

#include <exception>
#include <stdexcept>

namespace ctrlbench {

std::string current_exception_text() {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (const char* text) {
    return std::string("exception (a C string): ") + (text ? text : "null");
  } catch (const std::string& text) {
    return "exception (a std::string): " + text;
  } catch (...) {
    return "an exception of a type that is not std::exception (thrown by a plugin?)";
  }
}

}  // namespace ctrlbench
