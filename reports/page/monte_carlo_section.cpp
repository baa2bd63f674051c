#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reports/page/html_text.hpp"
#include "reports/page/monte_carlo_figures.hpp"
#include "reports/page/page_parts.hpp"
#include "reports/run_table.hpp"

namespace ctrlbench::report {
namespace {

std::string percent(double share) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f %%", 100 * share);
  return std::isnan(share) ? std::string("–") : std::string(buf);
}

// Per metric column, the distribution over the samples of each run.
void write_distributions(const std::vector<const Run*>& runs, const std::string& stem, const Page& page) {
  page.body << "<h3>Monte Carlo: the distribution over the samples</h3>\n<div class=\"panels\">\n";
  for (const std::string_view key : metric_columns(runs)) {
    if (key == "failure_rate") continue;  // one share a run, no distribution
    const Figure f = ecdf_figure(runs, std::string(key), page.colour_of);
    if (f.series.empty()) continue;
    const std::string file = stem + "_ecdf_" + std::string(key) + ".svg";
    page.draw(f, file);
    page.body << figure_tag(file, "distribution of " + std::string(key)) << "\n";
  }
  page.body << "</div>\n";
}

// The win rates of the controllers on one plant, row against column.
void write_win_matrix(const WinMatrix& m, const char* header, std::ostream& body) {
  body << "<p>Win rates in " << html_escape(header) << " on " << html_escape(m.group.substr(1))
       << ": the share of the samples (the same plant and noise for both) where the row's controller is better "
          "than the column's; row against column, column against row and ties add up to 100 %. A sample that ran ok "
          "beats one that failed, and a value beats a missing one where missing is worse (a step that never settles); "
          "both failed is a tie.</p>\n<table><tr><th>"
          "wins against</th>";
  for (const std::string& label : m.labels) body << "<th>" << html_escape(label) << "</th>";
  body << "</tr>\n";
  for (std::size_t i = 0; i < m.labels.size(); ++i) {
    body << "<tr><td>" << html_escape(m.labels[i]) << "</td>";
    for (std::size_t j = 0; j < m.labels.size(); ++j) {
      const double w = m.win[i][j];
      // Shaded from white (never wins) to the page's blue (always wins).
      const int shade = std::isnan(w) ? 255 : static_cast<int>(255 - 120 * w);
      body << "<td style=\"background:rgb(" << shade << "," << shade << ",255)\">" << percent(w);
      if (m.tie[i][j] > 0) body << " (" << percent(m.tie[i][j]) << " ties)";
      body << "</td>";
    }
    body << "</tr>\n";
  }
  body << "</table>\n";
}

// The headline metric against the drawn parameter that moves it most, and every parameter's
// mean |Spearman ρ| with it.
void write_influence(const std::vector<const Run*>& runs, const std::string& headline, const Influence& inf,
                     const std::string& stem, const Page& page) {
  const std::string file = stem + "_influence.svg";
  page.draw(influence_figure(runs, headline, inf.parameter, page.colour_of), file);
  char rho[32];
  page.body << "<p>" << html_escape(metric(headline).header) << " against the drawn parameter with the largest mean "
            << "|Spearman rank correlation| with it over the runs:";
  for (const auto& [parameter, mean_abs_rho] : inf.all) {
    std::snprintf(rho, sizeof rho, "%.2f", mean_abs_rho);
    page.body << " " << html_escape(parameter) << " " << rho << (parameter == inf.parameter ? " (shown)" : "") << ";";
  }
  page.body << "</p>\n" << figure_tag(file, headline + " against " + inf.parameter) << "\n";
}

}  // namespace

void write_monte_carlo_section(const Report& r, const std::vector<const Run*>& runs, const std::string& stem,
                               const Page& page) {
  if (std::none_of(runs.begin(), runs.end(), [](const Run* run) { return run->samples.has_value(); })) return;
  write_distributions(runs, stem, page);
  const std::string headline = headline_metric(runs);
  for (const WinMatrix& m : win_matrices(r, runs, headline)) write_win_matrix(m, metric(headline).header, page.body);
  if (const std::optional<Influence> inf = most_influential(runs, headline)) write_influence(runs, headline, *inf, stem, page);
}

}  // namespace ctrlbench::report
