#pragma once
/// @file
/// An output must not replace one of the command's own inputs: a report written over the suite
/// it ran, a CSV over the report it exports, a page written into the directory that holds its
/// report. The same file by any path counts (`sub/../a.json`, a hard link, a symlinked parent):
/// device and inode are compared, not names.

#include <filesystem>
#include <string>

namespace ctrlbench {

/// Throws ConfigError when `output` (given as `option`) exists and is the file `input`
/// (`what` names it: "the suite file"): "-o a.json: is the suite file b.json itself; ...".
/// Does nothing when either is absent.
void refuse_replacing_input(const std::filesystem::path& output, const std::string& option,
                            const std::filesystem::path& input, const std::string& what);

/// Throws ConfigError when the output directory `dir` (given as `option`) exists and is the
/// file `input` or holds it at any depth: the files written there (a page's index.html and
/// fig/) could replace it. Does nothing when either is absent.
void refuse_directory_holding_input(const std::filesystem::path& dir, const std::string& option,
                                    const std::filesystem::path& input, const std::string& what);

}  // namespace ctrlbench
