#pragma once
/// @file
/// Writing result files without clobbering what should not be clobbered. A result (a report,
/// a page, a document) is written to a temporary created with mkstemp (O_CREAT|O_EXCL, mode
/// 0600 widened to 0644) in the target's own directory, flushed, then renamed onto the
/// target: a reader sees the old file or the new one, never half of one, and no predictable
/// name can be pre-planted as a symlink. A target that exists and is not a regular file (a
/// symlink, a device such as /dev/full, a directory) is refused, not replaced.

#include <filesystem>
#include <string>

namespace ctrlbench {

/// Throws ConfigError (naming `option`, the path and the errno text) unless `path` can be
/// written as a result file: its directory exists (or can be created) and is writable, and
/// the path is absent or a regular file. Creates the missing directories.
void check_result_file(const std::filesystem::path& path, const std::string& option);

/// The same for a directory of results: absent (it is created) or a directory, not a
/// symlink, writable.
void check_result_directory(const std::filesystem::path& dir, const std::string& option);

/// Writes `text` to `path` atomically as above. Throws ConfigError for a target that is not
/// a regular file, OutputError (core/output_error.hpp) with the errno text for a failed
/// write; the temporary is removed on every error path.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace ctrlbench
