#pragma once
/// @file
/// How much more memory this process may take: what is read from outside is bounded by what
/// it costs in memory, not by its size alone, so that a file of some hundred MB is refused
/// with its cause instead of ending in std::bad_alloc halfway through.

namespace ctrlbench {

/// The least of: the physical memory not yet resident in this process, and the room left under
/// the address-space and data limits (RLIMIT_AS, RLIMIT_DATA) where they are set; bytes.
double memory_available_bytes();

}  // namespace ctrlbench
