#include "reports/page/html_text.hpp"
#include "reports/page/page_parts.hpp"
#include "reports/page/timing_cdf.hpp"
#include "reports/run_table.hpp"

namespace ctrlbench::report {

void write_timing_section(const Report& r, const Page& page) {
  const TimedRuns timed = first_run_per_controller(r.runs, [](const Run& run) { return run.timing.has_value(); });
  if (timed.empty()) return;
  const double budget = timed.front().second->timing->budget_ns;  // the suite's, one for all runs
  page.draw(timing_cdf(timed, page.colour_of, budget), "timing_cdf.svg");
  page.body << "<section><h2>Per-step compute time</h2><p>" << html_escape(timing_cdf_caption(timed, budget)) << "</p>"
            << figure_tag("timing_cdf.svg", "per-step timing") << "</section>\n";
}

}  // namespace ctrlbench::report
