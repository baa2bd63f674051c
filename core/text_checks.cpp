#include "core/text_checks.hpp"

#include <cstdio>

#include "core/config_error.hpp"

namespace ctrlbench {
namespace {

// Decodes one UTF-8 code point at `i` (advancing it); -1 for an invalid sequence.
long decode(const std::string& s, std::size_t& i) {
  const auto b0 = static_cast<unsigned char>(s[i++]);
  if (b0 < 0x80) return b0;
  int extra = 0;
  long cp = 0;
  if ((b0 & 0xE0) == 0xC0) {
    extra = 1;
    cp = b0 & 0x1F;
  } else if ((b0 & 0xF0) == 0xE0) {
    extra = 2;
    cp = b0 & 0x0F;
  } else if ((b0 & 0xF8) == 0xF0) {
    extra = 3;
    cp = b0 & 0x07;
  } else {
    return -1;
  }
  for (int k = 0; k < extra; ++k) {
    if (i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) return -1;
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  }
  static constexpr long kMin[] = {0, 0x80, 0x800, 0x10000};
  if (cp < kMin[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return -1;  // overlong, surrogate
  return cp;
}

bool refused(long cp, bool multiline) {
  if (multiline && (cp == '\n' || cp == '\t')) return false;
  return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F) || cp == 0x2028 || cp == 0x2029 ||
         (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069) || cp == 0x200E || cp == 0x200F ||
         cp == 0x061C;
}

}  // namespace

void check_text(const std::string& text, const std::string& field, std::size_t max_bytes, bool multiline) {
  if (text.size() > max_bytes) {
    throw ConfigError(field + ": " + std::to_string(text.size()) + " bytes, more than the " + std::to_string(max_bytes) +
                      " allowed");
  }
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t at = i;
    const long cp = decode(text, i);
    if (cp < 0) throw ConfigError(field + ": not valid UTF-8 at byte " + std::to_string(at));
    if (refused(cp, multiline)) {
      char code[16];
      std::snprintf(code, sizeof code, "U+%04lX", cp);
      throw ConfigError(field + ": control character " + code + " at byte " + std::to_string(at) +
                        "; names, labels and descriptions are printable text");
    }
  }
}

void check_name(const std::string& text, const std::string& field) {
  if (text.empty()) throw ConfigError(field + ": empty; expected a name");
  check_text(text, field, kMaxNameBytes);
}

}  // namespace ctrlbench
