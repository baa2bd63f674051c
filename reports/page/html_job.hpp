#pragma once
/// @file
/// `ctrlbench report` and `run --html`: gathers what the page needs (each run's trace, each
/// plant's hysteresis loop) and renders it with reports/html_report.

#include <filesystem>
#include <string>

#include "bench/progress.hpp"
#include "bench/suite.hpp"
#include "results/report.hpp"

namespace ctrlbench {

/// Writes `out_dir/index.html` (report::write_html_report). Traces come from `traces_dir` when
/// given (the run wrote them); otherwise the report's suite is simulated again, without
/// timing, into a temporary directory (`out_dir/.traces.XXXXXX`, removed when the page is
/// drawn): results are deterministic, so the traces are the report's. `out_dir` must exist
/// (report::check_page_directory).
void render_html(const report::Report& r, const Registries& registries, const std::filesystem::path& out_dir,
                 const std::string& traces_dir, Progress& progress);

}  // namespace ctrlbench
