#include "reports/summary.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "reports/monte_carlo_summary.hpp"
#include "reports/run_table.hpp"

namespace ctrlbench::report {
namespace {

bool unoptimized(const Run& run) { return run.timing && run.timing->controller_optimized == false; }

// A time, marked '*' where the controller's code was built without optimisation.
std::string timing_cell(const Run& run, double Timing::*field) {
  if (!run.timing) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", (*run.timing).*field);
  return buf + std::string(unoptimized(run) ? "*" : "");
}

// A row of cells, each padded to its column's width: the first left-aligned, the rest right.
std::string row(const std::vector<std::string>& cells, const std::vector<std::size_t>& widths) {
  std::string out = "  ";
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::size_t pad = widths[i] > cells[i].size() ? widths[i] - cells[i].size() : 0;
    if (i == 0) {
      out.append(cells[i]).append(pad, ' ');
    } else {
      out.append(pad + 1, ' ').append(cells[i]);
    }
  }
  out.push_back('\n');
  return out;
}

}  // namespace

void write_summary(std::ostream& os, const Report& r) {
  std::vector<std::string> refs;
  for (const Run& run : r.runs) {
    if (std::find(refs.begin(), refs.end(), reference_label(run)) == refs.end()) refs.push_back(reference_label(run));
  }
  for (const std::string& ref : refs) {
    std::vector<const Run*> runs;
    for (const Run& run : r.runs) {
      if (reference_label(run) == ref) runs.push_back(&run);
    }
    const std::vector<std::string_view> columns = metric_columns(runs);
    std::vector<std::string> header{"run", "status"};
    for (std::string_view key : columns) header.push_back(metric(key).header);
    for (const char* h : {"p50 ns", "p99.9 ns", "budget"}) header.push_back(h);
    std::vector<std::vector<std::string>> rows;
    for (const Run* run : runs) {
      std::vector<std::string> cells{row_label(*run), run->status};
      for (std::string_view key : columns) cells.push_back(format_metric(*run, key));
      cells.push_back(timing_cell(*run, &Timing::p50_ns));
      cells.push_back(timing_cell(*run, &Timing::p999_ns));
      cells.push_back(budget_verdict(*run));
      rows.push_back(std::move(cells));
    }
    std::vector<std::size_t> widths(header.size(), 0);
    for (std::size_t i = 0; i < header.size(); ++i) {
      widths[i] = std::max<std::size_t>(header[i].size(), i == 0 ? 28 : 8);
      for (const auto& cells : rows) widths[i] = std::max(widths[i], cells[i].size());
    }
    os << "\n" << ref << "\n" << row(header, widths);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      os << row(rows[k], widths);
      if (runs[k]->status == "error") os << "      error: " << runs[k]->error << "\n";
    }
  }
  // Each controller's parameters once: the gains behind every row above.
  const RunPerController per_controller = first_run_per_controller(r.runs);
  if (!per_controller.empty()) os << "\nparameters\n";
  for (const auto& [label, run] : per_controller) os << "  " << label << ": " << controller_params_text(*run) << "\n";
  write_monte_carlo_summary(os, r);
  if (std::any_of(r.runs.begin(), r.runs.end(), unoptimized)) {
    os << "\n* step() built without optimisation (no __OPTIMIZE__: a plugin built without a build type?): its "
          "times are not comparable with optimised code; rebuild it with -DCMAKE_BUILD_TYPE=Release\n";
  }
  if (!r.runs.empty() && r.runs.front().timing) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "\nsettle: 1 %% band (staircases: mean over stairs); budget: p99.9 of step() within %.0f ns "
                  "(suite budget), judged for runs that ended ok\n",
                  r.runs.front().timing->budget_ns);
    os << line;
  }
}

}  // namespace ctrlbench::report
