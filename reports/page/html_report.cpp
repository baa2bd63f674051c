#include "reports/page/html_report.hpp"

#include "core/atomic_file.hpp"
#include "reports/page/figure.hpp"
#include "reports/page/monte_carlo_figures.hpp"
#include "reports/page/timing_cdf.hpp"
#include "reports/page/tuning_figure.hpp"
#include "reports/run_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace ctrlbench::report {
namespace {

namespace fs = std::filesystem;

// One colour per controller across the page (Okabe-Ito, readable by colour-blind readers).
constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000"};

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// The columns of a trace a page plots (t_s, r_m, y_m, e_m, u_v).
struct TraceColumns {
  std::vector<double> t, r, y, e, u;
};

TraceColumns columns_of(const PlotTrace& p) {
  TraceColumns c{p.t, p.r, p.y, std::vector<double>(p.t.size()), p.u};
  for (std::size_t i = 0; i < c.e.size(); ++i) c.e[i] = p.y[i] - p.r[i];
  return c;
}

struct Curve {
  std::string title, colour;
  TraceColumns data;
};

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] * k;
  return out;
}

// One figure against time in ms: per curve `column` scaled by `scale`, after the reference
// (its column r scaled alike) when `with_reference`.
Figure time_figure(const std::vector<Curve>& curves, std::string title, std::string ylabel,
                   std::vector<double> TraceColumns::*column, double scale, bool with_reference) {
  Figure f;
  f.title = std::move(title);
  f.xlabel = "time (ms)";
  f.ylabel = std::move(ylabel);
  if (with_reference && !curves.empty()) {
    f.series.push_back({"reference", "#444444", Series::Style::dashed, 2.0, scaled(curves[0].data.t, 1e3),
                        scaled(curves[0].data.r, scale)});
  }
  for (const Curve& c : curves) {
    f.series.push_back({c.title, c.colour, Series::Style::line, 1.5, scaled(c.data.t, 1e3), scaled(c.data.*column, scale)});
  }
  return f;
}

std::string cell(const Run& run, std::string_view key) { return format_metric(run, key, "–"); }

// The closed-loop frequency response of a stepped-sine reference as a Bode plot (gain in dB,
// phase in degrees, against log f), a curve per controller from its first run.
template <class ColourOf>
void write_bode(const std::vector<const Run*>& runs, ColourOf& colour_of, const fs::path& fig, const std::string& stem,
                std::ostream& body) {
  Figure gain, phase;
  gain.title = "closed-loop frequency response y/r: gain";
  gain.ylabel = "gain (dB)";
  phase.title = "closed-loop frequency response y/r: phase";
  phase.ylabel = "phase (degrees)";
  for (const auto& [controller, run] :
       first_run_per_controller(runs, [](const Run& run) { return !run.frequency_response.empty(); })) {
    Series g{controller, colour_of(controller), Series::Style::line, 1.5, {}, {}};
    Series p = g;
    for (const FrequencyPoint& point : run->frequency_response) {
      g.x.push_back(point.f_hz);
      g.y.push_back(20.0 * std::log10(point.gain));
      p.x.push_back(point.f_hz);
      p.y.push_back(point.phase_rad * 180.0 / std::acos(-1.0));
    }
    gain.series.push_back(std::move(g));
    phase.series.push_back(std::move(p));
  }
  if (gain.series.empty()) return;
  for (Figure* f : {&gain, &phase}) {
    f->xlabel = "frequency (Hz)";
    f->log_x = true;
  }
  draw_svg(gain, fig / (stem + "_bode_gain.svg"));
  draw_svg(phase, fig / (stem + "_bode_phase.svg"));
  body << "<figure><img src=\"fig/" << stem << "_bode_gain.svg\" alt=\"Bode plot, gain\"></figure>\n"
       << "<figure><img src=\"fig/" << stem << "_bode_phase.svg\" alt=\"Bode plot, phase\"></figure>\n";
}

std::string percent(double share) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f %%", 100 * share);
  return std::isnan(share) ? std::string("–") : std::string(buf);
}

// A reference's Monte Carlo runs: per metric column the distribution over the samples, the
// win rates of the controllers on each plant in the headline metric, and that metric against
// the drawn parameter that moves it most.
template <class ColourOf>
void write_monte_carlo(const Report& r, const std::vector<const Run*>& runs, ColourOf& colour_of, const fs::path& fig,
                       const std::string& stem, std::ostream& body) {
  if (std::none_of(runs.begin(), runs.end(), [](const Run* run) { return run->samples.has_value(); })) return;
  body << "<h3>Monte Carlo: the distribution over the samples</h3>\n<div class=\"panels\">\n";
  for (const std::string_view key : metric_columns(runs)) {
    if (key == "failure_rate") continue;  // one share a run, no distribution
    const Figure f = ecdf_figure(runs, std::string(key), colour_of);
    if (f.series.empty()) continue;
    const std::string file = stem + "_ecdf_" + std::string(key) + ".svg";
    draw_svg(f, fig / file);
    body << "<figure><img src=\"fig/" << file << "\" alt=\"distribution of " << key << "\"></figure>\n";
  }
  body << "</div>\n";
  const std::string headline = headline_metric(runs);
  const char* header = metric(headline).header;
  for (const WinMatrix& m : win_matrices(r, runs, headline)) {
    body << "<p>Win rates in " << html_escape(header) << " on " << html_escape(m.group.substr(1))
         << ": the share of the samples (the same plant and noise for both) where the row's controller is better "
            "than the column's; row against column, column against row and ties add up to 100 %.</p>\n<table><tr><th>"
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
  if (const std::optional<Influence> inf = most_influential(runs, headline)) {
    const std::string file = stem + "_influence.svg";
    draw_svg(influence_figure(runs, headline, inf->parameter, colour_of), fig / file);
    char rho[32];
    body << "<p>" << html_escape(header) << " against the drawn parameter with the largest mean |Spearman rank "
         << "correlation| with it over the runs:";
    for (const auto& [parameter, mean_abs_rho] : inf->all) {
      std::snprintf(rho, sizeof rho, "%.2f", mean_abs_rho);
      body << " " << html_escape(parameter) << " " << rho << (parameter == inf->parameter ? " (shown)" : "") << ";";
    }
    body << "</p>\n<figure><img src=\"fig/" << file << "\" alt=\"" << html_escape(headline) << " against "
         << html_escape(inf->parameter) << "\"></figure>\n";
  }
}

}  // namespace

void check_page_directory(const fs::path& out_dir, const std::string& option) {
  check_result_directory(out_dir, option);
  // The page's own names inside it: a symlinked fig/ would take every figure elsewhere.
  check_result_directory(out_dir / "fig", option);
  check_result_file(out_dir / "index.html", option);
}

void write_html_report(const Report& r, const HtmlInputs& in, const fs::path& out_dir) {
  check_page_directory(out_dir, "writing");  // again: a long run may have ended long after its check
  const fs::path fig = out_dir / "fig";
  // Colours by controller label, in order of first appearance.
  std::map<std::string, std::string> colour;
  auto colour_of = [&](const std::string& controller) {
    if (!colour.count(controller)) colour[controller] = kColours[colour.size() % std::size(kColours)];
    return colour[controller];
  };
  std::vector<std::string> refs;
  for (const Run& run : r.runs) {
    colour_of(id_parts(run.id)[0]);
    const std::string ref = reference_label(run);
    if (std::find(refs.begin(), refs.end(), ref) == refs.end()) refs.push_back(ref);
  }

  std::ostringstream body;
  body << "<h1>ctrlbench: " << html_escape(r.suite.value("name", std::string("report"))) << "</h1>\n"
       << "<p>" << html_escape(r.suite.value("description", std::string())) << "</p>\n";

  for (const std::string& ref : refs) {
    std::vector<const Run*> runs;
    for (const Run& run : r.runs) {
      if (reference_label(run) == ref) runs.push_back(&run);
    }
    const std::vector<std::string_view> columns = metric_columns(runs);
    body << "<section><h2>" << html_escape(ref) << "</h2>\n<table><tr><th>run</th><th>status</th>";
    for (std::string_view key : columns) body << "<th>" << html_escape(metric(key).header) << "</th>";
    body << "<th>p50 ns</th><th>p99.9 ns</th><th>budget</th></tr>\n";
    const PlotTraces traces = in.traces ? in.traces(runs) : PlotTraces{};
    std::vector<Curve> curves;
    double dwell = 0.0;
    double step_start = 0.0, settle_max = 0.0;  // the step's instant and its slowest settling, s
    for (const Run* run : runs) {
      const bool stairs = run->metrics.count("stair_settling_time_mean_s") > 0;
      const std::string controller = id_parts(run->id)[0];
      char p50[32] = "–", p999[32] = "–";
      if (run->timing) {
        std::snprintf(p50, sizeof p50, "%.0f", run->timing->p50_ns);
        std::snprintf(p999, sizeof p999, "%.0f", run->timing->p999_ns);
      }
      const std::string verdict = budget_verdict(*run, "–");
      // The run's gains as a hover on its name; the parameters section lists them too.
      body << "<tr class=\"" << html_escape(run->status) << "\"><td title=\"" << html_escape(controller_params_text(*run))
           << "\"><span class=\"swatch\" style=\"background:" << colour_of(controller) << "\"></span>"
           << html_escape(row_label(*run)) << "</td><td>" << html_escape(run->status) << "</td>";
      for (std::string_view key : columns) body << "<td>" << cell(*run, key) << "</td>";
      body << "<td>" << p50 << "</td><td>" << p999 << "</td><td class=\"" << verdict << "\">" << verdict
           << "</td></tr>\n";
      const auto trace = traces.find(run->id);
      if (trace == traces.end()) continue;
      std::string title = row_label(*run);
      if (run->status != "ok") title += " (" + run->status + ")";
      curves.push_back({title, colour_of(controller), columns_of(trace->second)});
      if (stairs && run->params.contains("reference")) dwell = run->params["reference"].value("dwell_s", 0.0);
      const auto settle = run->metrics.find("settling_time_s");
      if (settle != run->metrics.end() && std::isfinite(settle->second)) {
        settle_max = std::max(settle_max, settle->second);
        if (run->params.contains("reference")) step_start = run->params["reference"].value("start_s", 0.0);
      }
    }
    body << "</table>\n";
    write_monte_carlo(r, runs, colour_of, fig, file_stem(ref), body);
    write_bode(runs, colour_of, fig, file_stem(ref), body);
    if (curves.empty()) {
      body << "<p>No traces for this reference.</p></section>\n";
      continue;
    }
    const std::string stem = file_stem(ref);
    draw_svg(time_figure(curves, "output over the reference", "position (µm)", &TraceColumns::y, 1e6, true),
             fig / (stem + "_y.svg"));
    draw_svg(time_figure(curves, "tracking error", "tracking error y − r (nm)", &TraceColumns::e, 1e9, false),
             fig / (stem + "_e.svg"));
    Figure magnitude = time_figure(curves, "tracking error, magnitude", "|y − r| (nm)", &TraceColumns::e, 1e9, false);
    magnitude.log_y = true;
    for (Series& s : magnitude.series) {
      for (double& v : s.y) v = v != 0 ? std::abs(v) : std::nan("");  // log scale: zero is a gap
    }
    draw_svg(magnitude, fig / (stem + "_elog.svg"));
    auto figure_tag = [&](const std::string& file, const std::string& alt) {
      body << "<figure><img src=\"fig/" << file << "\" alt=\"" << html_escape(alt) << "\"></figure>\n";
    };
    figure_tag(stem + "_y.svg", "output of every controller over " + ref);
    if (settle_max > 0) {  // the transient, which the whole run's axis squeezes into a few pixels
      Figure zoom = time_figure(curves, "the transient: three times the slowest settling", "position (µm)",
                                &TraceColumns::y, 1e6, true);
      zoom.x_range = {step_start * 1e3, (step_start + 3 * settle_max) * 1e3};
      draw_svg(zoom, fig / (stem + "_transient.svg"));
      figure_tag(stem + "_transient.svg", "zoom on the step's transient");
    }
    figure_tag(stem + "_e.svg", "tracking error");
    figure_tag(stem + "_elog.svg", "tracking error magnitude");
    if (dwell > 0) {  // a zoom on the first stairs, as in Figure 5
      Figure zoom = time_figure(curves, "the first three stairs", "position (nm)", &TraceColumns::y, 1e9, true);
      zoom.x_range = {0.0, 3 * dwell * 1e3};
      draw_svg(zoom, fig / (stem + "_zoom.svg"));
      figure_tag(stem + "_zoom.svg", "zoom on the first stairs");
    }
    // The control signal, a panel per run: on one axis a megavolt band flattens every other.
    body << "<div class=\"panels\">\n";
    for (std::size_t k = 0; k < curves.size(); ++k) {
      const std::string file = stem + "_u" + std::to_string(k) + ".svg";
      Figure u = time_figure({curves[k]}, "control signal: " + curves[k].title, "control u (V)", &TraceColumns::u, 1.0, false);
      u.key = false;
      draw_svg(u, fig / file);
      figure_tag(file, "control signal of " + curves[k].title);
    }
    body << "</div></section>\n";
  }

  // Figure 1: the open-loop hysteresis loop of each plant.
  for (const auto& [plant, loop] : in.hysteresis) {
    const std::string stem = "hysteresis_" + file_stem(plant);
    Figure f;
    f.title = "open-loop hysteresis of " + plant + ", 1 Hz (Figure 1)";
    f.xlabel = "input voltage u (V)";
    f.ylabel = "output y (µm)";
    f.key = false;
    f.series.push_back({plant, "#0072B2", Series::Style::line, 2.0, loop.u, scaled(loop.y, 1e6)});
    draw_svg(f, fig / (stem + ".svg"));
    body << "<section><h2>Hysteresis loop of " << html_escape(plant) << "</h2><figure><img src=\"fig/" << stem
         << ".svg\" alt=\"hysteresis loop\"></figure></section>\n";
  }

  // Per-step timing: the distribution of each controller's first timed run, with the budget.
  const TimedRuns timed = first_run_per_controller(r.runs, [](const Run& run) { return run.timing.has_value(); });
  if (!timed.empty()) {
    const double budget = timed.front().second->timing->budget_ns;  // the suite's, one for all runs
    draw_svg(timing_cdf(timed, colour_of, budget), fig / "timing_cdf.svg");
    body << "<section><h2>Per-step compute time</h2><p>" << html_escape(timing_cdf_caption(timed, budget))
         << "</p><figure><img src=\"fig/timing_cdf.svg\" alt=\"per-step timing\"></figure></section>\n";
  }

  // A tuned suite (ctrlbench tune): how each tuning converged, and what it changed.
  if (const std::vector<TunedRow> tuned = tuned_rows(r.suite); !tuned.empty()) {
    body << "<section><h2>Tuning</h2>\n";
    const Figure convergence = convergence_figure(r.suite, colour_of);
    if (!convergence.series.empty()) {
      draw_svg(convergence, fig / "tuning_convergence.svg");
      body << "<figure><img src=\"fig/tuning_convergence.svg\" alt=\"tuning convergence\"></figure>\n";
    }
    body << "<table><tr><th>controller</th><th>tuned</th><th>training cost</th><th>start</th>"
         << "<th>training cost</th><th>evaluations</th><th>wall time</th></tr>\n";
    auto cost_text = [](double cost, bool feasible) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%.4g", cost);
      return std::isnan(cost) ? std::string("none feasible") : std::string(buf) + (feasible ? "" : " (infeasible)");
    };
    for (const TunedRow& t : tuned) {
      char wall[32];
      std::snprintf(wall, sizeof wall, "%.1f s", t.wall_s);
      body << "<tr><td>" << html_escape(t.controller) << "</td><td style=\"text-align:left\">" << html_escape(t.params)
           << "</td><td>" << cost_text(t.cost, t.feasible) << "</td><td style=\"text-align:left\">"
           << html_escape(t.start_params) << "</td><td>" << cost_text(t.start_cost, t.start_feasible) << "</td><td>"
           << t.evaluations << " of " << t.budget << "</td><td>" << wall << "</td></tr>\n";
    }
    body << "</table></section>\n";
  }

  // The gains behind every row: each controller's parameters as its first run resolved them.
  body << "<section><h2>Parameters</h2><table><tr><th>controller</th><th>parameters</th></tr>\n";
  for (const auto& [controller, run] : first_run_per_controller(r.runs)) {
    body << "<tr><td>" << html_escape(controller) << "</td><td style=\"text-align:left\">"
         << html_escape(controller_params_text(*run)) << "</td></tr>\n";
  }
  body << "</table></section>\n";

  body << "<section><h2>Context</h2><pre>" << html_escape(r.context.dump(2)) << "</pre><h2>Suite as run</h2><pre>"
       << html_escape(r.suite.dump(2)) << "</pre></section>\n";

  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ctrlbench report</title>\n<style>\n"
     << "body{font-family:Helvetica,Arial,sans-serif;margin:2em;max-width:1100px;color:#222}\n"
     << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}\n"
     << "td:first-child{text-align:left}tr.diverged,tr.error,tr.crashed,tr.timeout{background:#fde2e2}\n"
     << "td.misses{color:#b00}td.meets{color:#070}.swatch{display:inline-block;width:12px;height:12px;margin-right:6px}\n"
     << "figure{margin:0.5em 0}img{max-width:100%}pre{background:#f6f6f6;padding:1em;overflow:auto}\n"
     << ".panels{display:grid;grid-template-columns:1fr 1fr;gap:0 1em}\n"
     << "</style></head><body>\n" << body.str()
     << "<script>\n// Reports, for a headless browser, whether every figure decoded.\nwindow.addEventListener('load', () => {\n"
     << "  const imgs = [...document.images];\n  const bad = imgs.filter(i => !i.complete || i.naturalWidth === 0).length;\n"
     << "  document.title = 'ctrlbench report: ' + imgs.length + ' figures, ' + bad + ' not decoded';\n});\n</script>\n"
     << "</body></html>\n";
  write_file_atomically(out_dir / "index.html", os.str());
}

}  // namespace ctrlbench::report
