#pragma once
/// @file
/// The one way ctrlbench reads a JSON document it did not write itself (a suite, a report, a
/// compare policy, a tuning file): bounded before anything is built from it.
///  - regular files only: a directory, a FIFO or a device (/dev/zero) is refused by name,
///    without blocking on it;
///  - a size cap, checked on the file and on what is read, and a memory cap: the file's size
///    times JsonLimits::memory_per_byte within what this process may still take
///    (core/memory_budget.hpp: physical memory, RLIMIT_AS, RLIMIT_DATA);
///  - a nesting-depth cap, counted while parsing, before the tree is deep;
///  - a key twice in one object is an error (JSON leaves it undefined; silently keeping the
///    last would hide a mistake or a smuggled value).
/// Every error is a ConfigError naming the file (exit 2 at the command line).

#include <cstddef>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace ctrlbench {

struct JsonLimits {
  std::size_t max_bytes;
  int max_depth;
  /// Memory a byte of input may take while it is read: the text, the parsed tree and what is
  /// built from it. Measured at most 25 on the costliest shapes (a list of one-digit numbers:
  /// 2 bytes of text, a 16-byte JSON value and its copy; an object of short keys); a file whose
  /// size times this is more than the process may still take is refused before it is read.
  double memory_per_byte = 32;
};

/// A suite, a policy, a tuning file: hand-written, small.
inline constexpr JsonLimits kConfigJsonLimits{4u << 20, 32};
/// A report: 25 000 runs with timing sketches are some hundreds of MB.
inline constexpr JsonLimits kReportJsonLimits{std::size_t{1} << 30, 32};

/// Parses `text` from `source` (a file name, or "built-in suite x") within `limits`.
nlohmann::json parse_json_text(const std::string& text, const std::string& source, JsonLimits limits);

/// Reads and parses the file at `path` within `limits`.
nlohmann::json read_json_file(const std::filesystem::path& path, JsonLimits limits);

}  // namespace ctrlbench
