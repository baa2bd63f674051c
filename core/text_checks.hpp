#pragma once
/// @file
/// Checks on text that comes from a suite, a report or a plugin before it is used as a name,
/// a label or a free-form field. Names end up in case ids, file names, tables, terminal
/// output and figures: a control character there (a newline ending a quoted string, an
/// escape sequence rewriting the terminal) or a bidirectional override (text that reads
/// other than it is) is refused where the text is read, with the field named.

#include <cstddef>
#include <string>

namespace ctrlbench {

inline constexpr std::size_t kMaxNameBytes = 128;       ///< names, labels, case-id parts
inline constexpr std::size_t kMaxFreeTextBytes = 4096;  ///< description and other free text

/// Throws ConfigError naming `field` unless `text` is valid UTF-8 of at most `max_bytes`
/// bytes with no control character (C0, DEL, C1), no line or paragraph separator and no
/// bidirectional control. `multiline` also allows newline and tab (free text).
void check_text(const std::string& text, const std::string& field, std::size_t max_bytes, bool multiline = false);

/// check_text for a name or label: non-empty, at most kMaxNameBytes, one line.
void check_name(const std::string& text, const std::string& field);

}  // namespace ctrlbench
