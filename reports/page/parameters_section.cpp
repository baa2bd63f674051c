#include "reports/page/html_text.hpp"
#include "reports/page/page_parts.hpp"
#include "reports/run_table.hpp"

namespace ctrlbench::report {

void write_parameters_section(const Report& r, const Page& page) {
  page.body << "<section><h2>Parameters</h2><table><tr><th>controller</th><th>parameters</th></tr>\n";
  for (const auto& [controller, run] : first_run_per_controller(r.runs)) {
    page.body << "<tr><td>" << html_escape(controller) << "</td><td style=\"text-align:left\">"
              << html_escape(controller_params_text(*run)) << "</td></tr>\n";
  }
  page.body << "</table></section>\n";
}

}  // namespace ctrlbench::report
