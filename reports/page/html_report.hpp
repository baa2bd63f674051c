#pragma once
/// @file
/// The comparison page a control engineer looks at first: `index.html` with the summary
/// tables, per reference the outputs over the reference, the tracking error (linear and log
/// magnitude) and the control signal of every controller, the open-loop hysteresis loop
/// (Figure 1), a per-step timing CDF per controller with the budget, and the context. Plots
/// are drawn by gnuplot (SVG terminal); the page opens from disk, with no network.

#include <filesystem>
#include <string>
#include <vector>

#include "results/report.hpp"

namespace ctrlbench::report {

struct HtmlInputs {
  /// Directory of the runs' traces, `file_stem(id).csv` (t_s, r_m, y_m, e_m, u_v, ...).
  std::filesystem::path traces_dir;
  /// Per plant label, a CSV of its open-loop hysteresis loop (columns t_s, r_m, y_m, e_m, u_v).
  std::vector<std::pair<std::string, std::filesystem::path>> hysteresis;
};

/// Writes `out_dir/index.html` and `out_dir/fig/*.svg`. Throws std::runtime_error when gnuplot
/// is missing or fails.
void write_html_report(const Report& r, const HtmlInputs& in, const std::filesystem::path& out_dir);

/// Plot points a trace of `rows` rows keeps: every `stride`-th row, about 2000 of them; odd.
int plot_stride(long long rows);

}  // namespace ctrlbench::report
