#include <cstdio>

#include "reports/page/html_text.hpp"
#include "reports/page/page_parts.hpp"
#include "reports/run_table.hpp"

namespace ctrlbench::report {
namespace {

// A run's row: its label (its gains as a hover; the parameters section lists them too) in its
// controller's colour, its status, each metric column, step timing and the budget verdict.
void write_row(const Run& run, const std::vector<std::string_view>& columns, const Page& page) {
  char p50[32] = "–", p999[32] = "–";
  if (run.timing) {
    std::snprintf(p50, sizeof p50, "%.0f", run.timing->p50_ns);
    std::snprintf(p999, sizeof p999, "%.0f", run.timing->p999_ns);
  }
  const std::string verdict = budget_verdict(run, "–");
  page.body << "<tr class=\"" << html_escape(run.status) << "\"><td title=\"" << html_escape(controller_params_text(run))
            << "\"><span class=\"swatch\" style=\"background:" << page.colour_of(id_parts(run.id)[0]) << "\"></span>"
            << html_escape(row_label(run)) << "</td><td>" << html_escape(run.status) << "</td>";
  for (std::string_view key : columns) page.body << "<td>" << format_metric(run, key, "–") << "</td>";
  page.body << "<td>" << p50 << "</td><td>" << p999 << "</td><td class=\"" << verdict << "\">" << verdict
            << "</td></tr>\n";
}

}  // namespace

void write_runs_table(const std::vector<const Run*>& runs, const Page& page) {
  const std::vector<std::string_view> columns = metric_columns(runs);
  page.body << "<table><tr><th>run</th><th>status</th>";
  for (std::string_view key : columns) page.body << "<th>" << html_escape(metric(key).header) << "</th>";
  page.body << "<th>p50 ns</th><th>p99.9 ns</th><th>budget</th></tr>\n";
  for (const Run* run : runs) write_row(*run, columns, page);
  page.body << "</table>\n";
}

}  // namespace ctrlbench::report
