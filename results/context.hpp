#pragma once
/// @file
/// The context block of a report (as Google Benchmark's): where and with what it ran.

#include <nlohmann/json.hpp>

namespace ctrlbench::report {

/// date (UTC, ISO 8601), host, cpu, cores, compiler, flags, build_type, ctrlbench_version,
/// git_sha (at configure time).
nlohmann::json build_context();

}  // namespace ctrlbench::report
