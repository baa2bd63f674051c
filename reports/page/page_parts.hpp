#pragma once
/// @file
/// The parts of the page (reports/page/html_report.hpp), in the order the page shows them;
/// each is written by its own file, reports/page/<part>.cpp. A part appends its HTML to the
/// page's body and draws its figures into fig/; what a figure shows is computed by the
/// figure modules (monte_carlo_figures, timing_cdf, tuning_figure), tested there.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "reports/page/figure.hpp"
#include "reports/page/page_traces.hpp"
#include "results/report.hpp"

namespace ctrlbench::report {

/// A controller's colour by its label, the same in every figure of the page.
using ColourOf = std::function<std::string(const std::string&)>;

/// Where a part goes: its HTML onto `body`, its figures into `fig` (the page's fig/).
struct Page {
  std::filesystem::path fig;
  ColourOf colour_of;
  std::ostream& body;
  /// Draws `f` as fig/`file` (draw_svg: atomically, never through a symlink).
  void draw(const Figure& f, const std::string& file) const;
};

/// The section of the reference `ref`: its runs' table, their Monte Carlo distributions and
/// frequency response, and the figures of their traces (`traces`, by run id; a run without
/// one has no curve); made of the four parts below (reference_section.cpp).
void write_reference_section(const Report& r, const std::string& ref, const std::vector<const Run*>& runs,
                             const PlotTraces& traces, const Page& page);
/// The table of one reference's runs: metric columns, step timing, budget verdict
/// (runs_table.cpp).
void write_runs_table(const std::vector<const Run*>& runs, const Page& page);
/// Of Monte Carlo runs: per metric the distribution over the samples, the win rates in the
/// headline metric, and that metric against the drawn parameter that moves it most; nothing
/// without samples (monte_carlo_section.cpp).
void write_monte_carlo_section(const Report& r, const std::vector<const Run*>& runs, const std::string& stem,
                               const Page& page);
/// The closed-loop Bode plot of a stepped-sine reference, a curve per controller; nothing
/// where no run measured a frequency response (bode_section.cpp).
void write_bode_section(const std::vector<const Run*>& runs, const std::string& stem, const Page& page);
/// The figures of the runs' traces: output over the reference, the transient or the first
/// stairs zoomed, the tracking error (linear and log magnitude), a control-signal panel per
/// run; "No traces" where none has a trace (trace_figures.cpp).
void write_trace_figures(const std::string& ref, const std::vector<const Run*>& runs, const PlotTraces& traces,
                         const Page& page);

/// Figure 1: the open-loop hysteresis loop of each plant, by plant label (hysteresis_section.cpp).
void write_hysteresis_sections(const std::vector<std::pair<std::string, PlotTrace>>& loops, const Page& page);
/// The per-step timing CDF of each controller's first timed run, with the budget; nothing
/// without timing (timing_section.cpp).
void write_timing_section(const Report& r, const Page& page);
/// Of a tuned suite (ctrlbench tune): the convergence and the tuned against the starting
/// gains; nothing for an untuned suite (tuning_section.cpp).
void write_tuning_section(const Report& r, const Page& page);
/// Each controller's parameters as its first run resolved them (parameters_section.cpp).
void write_parameters_section(const Report& r, const Page& page);
/// The report's context and the suite as run (context_section.cpp).
void write_context_section(const Report& r, const Page& page);

/// index.html around `body`: the head and its style, and the script that tells a headless
/// browser whether every figure decoded (page_document.cpp).
std::string page_document(const std::string& body);

}  // namespace ctrlbench::report
