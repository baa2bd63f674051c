#pragma once
/// @file
/// A shared library checked before dlopen maps it. The dynamic loader maps a library's
/// segments as the program headers describe them; a file cut short (a partial download or
/// copy) still maps, and the first access past its end is a SIGBUS inside dlopen, which no
/// error handling can catch. So the headers are read first and every part they name must lie
/// within the file.

#include <string>

namespace ctrlbench {

/// Throws ConfigError naming `path` and the part that is missing or malformed unless `path`
/// is a regular file holding a complete ELF shared object of this machine's class and byte
/// order: the ELF header, the program headers, every loadable segment's file bytes and the
/// section headers lie within the file.
void check_elf_file(const std::string& path);

}  // namespace ctrlbench
