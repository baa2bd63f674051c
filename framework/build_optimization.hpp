#pragma once
/// @file
/// Whether code was compiled with optimisation (GCC's and clang's __OPTIMIZE__): the timing of
/// an unoptimised step() (a plugin built from a CMake project without a build type) is not
/// comparable with optimised built-ins, so every registry entry carries it and a report marks
/// it (docs/plugins.md).

namespace ctrlbench {

/// Whether libctrlbench itself, and so every built-in entry, was compiled with optimisation.
/// Out of line on purpose: it answers for the library, whichever code calls it.
bool library_built_optimized() noexcept;

}  // namespace ctrlbench
