#include <algorithm>
#include <cmath>

#include "reports/page/html_text.hpp"
#include "reports/page/page_parts.hpp"

namespace ctrlbench::report {
namespace {

// A run's trace as a curve, with its title and colour.
struct Curve {
  std::string title, colour;
  const PlotTrace* data;
};

// The curves of one reference's runs that have a trace, and what the zooms need of them.
struct Curves {
  std::vector<Curve> curves;
  double dwell = 0.0;                         // a staircase's dwell, s
  double step_start = 0.0, settle_max = 0.0;  // the step's instant and its slowest settling, s
};

// A number of the run's reference parameters, 0 where it has none (or not a finite number).
double reference_number(const Run& run, const char* key) {
  const nlohmann::json& p = run.params.at("reference");
  return p.contains(key) && p.at(key).is_number() && std::isfinite(p.at(key).get<double>()) ? p.at(key).get<double>() : 0.0;
}

Curves curves_of(const std::vector<const Run*>& runs, const PlotTraces& traces, const ColourOf& colour_of) {
  Curves c;
  for (const Run* run : runs) {
    const auto trace = traces.find(run->id);
    if (trace == traces.end()) continue;
    std::string title = row_label(*run);
    if (run->status != "ok") title += " (" + run->status + ")";
    c.curves.push_back({title, colour_of(id_parts(run->id)[0]), &trace->second});
    const bool reference = run->params.contains("reference");
    if (run->metrics.count("stair_settling_time_mean_s") > 0 && reference) {
      c.dwell = reference_number(*run, "dwell_s");
    }
    const auto settle = run->metrics.find("settling_time_s");
    if (settle != run->metrics.end() && std::isfinite(settle->second)) {
      c.settle_max = std::max(c.settle_max, settle->second);
      if (reference) c.step_start = reference_number(*run, "start_s");
    }
  }
  return c;
}

// What a figure plots of a trace: the output, the tracking error y − r, the control.
enum class Signal { y, e, u };

std::vector<double> signal(const PlotTrace& p, Signal s, double scale) {
  std::vector<double> out(p.t.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double v = s == Signal::y ? p.y[i] : s == Signal::e ? p.y[i] - p.r[i] : p.u[i];
    out[i] = v * scale;
  }
  return out;
}

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] * k;
  return out;
}

// One figure against time in ms: per curve `s` scaled by `scale`, after the reference (scaled
// alike) when `with_reference`.
Figure time_figure(const std::vector<Curve>& curves, std::string title, std::string ylabel, Signal s, double scale,
                   bool with_reference) {
  Figure f;
  f.title = std::move(title);
  f.xlabel = "time (ms)";
  f.ylabel = std::move(ylabel);
  if (with_reference && !curves.empty()) {
    f.series.push_back({"reference", "#444444", Series::Style::dashed, 2.0, scaled(curves[0].data->t, 1e3),
                        scaled(curves[0].data->r, scale)});
  }
  for (const Curve& c : curves) {
    f.series.push_back({c.title, c.colour, Series::Style::line, 1.5, scaled(c.data->t, 1e3), signal(*c.data, s, scale)});
  }
  return f;
}

void place(const Page& page, const std::string& file, const std::string& alt) {
  page.body << figure_tag(file, alt) << "\n";
}

// The output over the reference, with a zoom on a step's transient (which the whole run's axis
// squeezes into a few pixels) or on the first three stairs (as in Figure 5), and the error.
void write_output_and_error(const Curves& c, const std::string& ref, const std::string& stem, const Page& page) {
  page.draw(time_figure(c.curves, "output over the reference", "position (µm)", Signal::y, 1e6, true), stem + "_y.svg");
  page.draw(time_figure(c.curves, "tracking error", "tracking error y − r (nm)", Signal::e, 1e9, false), stem + "_e.svg");
  Figure magnitude = time_figure(c.curves, "tracking error, magnitude", "|y − r| (nm)", Signal::e, 1e9, false);
  magnitude.log_y = true;
  for (Series& s : magnitude.series) {
    for (double& v : s.y) v = v != 0 ? std::abs(v) : std::nan("");  // log scale: zero is a gap
  }
  page.draw(magnitude, stem + "_elog.svg");
  place(page, stem + "_y.svg", "output of every controller over " + ref);
  // A report's numbers are a stranger's: a zoom whose end is not finite (settling 1e308 s) is left out.
  if (c.settle_max > 0 && std::isfinite((c.step_start + 3 * c.settle_max) * 1e3)) {
    Figure zoom = time_figure(c.curves, "the transient: three times the slowest settling", "position (µm)", Signal::y,
                              1e6, true);
    zoom.x_range = {c.step_start * 1e3, (c.step_start + 3 * c.settle_max) * 1e3};
    page.draw(zoom, stem + "_transient.svg");
    place(page, stem + "_transient.svg", "zoom on the step's transient");
  }
  place(page, stem + "_e.svg", "tracking error");
  place(page, stem + "_elog.svg", "tracking error magnitude");
  if (c.dwell > 0 && std::isfinite(3 * c.dwell * 1e3)) {
    Figure zoom = time_figure(c.curves, "the first three stairs", "position (nm)", Signal::y, 1e9, true);
    zoom.x_range = {0.0, 3 * c.dwell * 1e3};
    page.draw(zoom, stem + "_zoom.svg");
    place(page, stem + "_zoom.svg", "zoom on the first stairs");
  }
}

// The control signal, a panel per run: on one axis a megavolt band flattens every other.
void write_control_panels(const std::vector<Curve>& curves, const std::string& stem, const Page& page) {
  page.body << "<div class=\"panels\">\n";
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const std::string file = stem + "_u" + std::to_string(k) + ".svg";
    Figure u = time_figure({curves[k]}, "control signal: " + curves[k].title, "control u (V)", Signal::u, 1.0, false);
    u.key = false;
    page.draw(u, file);
    place(page, file, "control signal of " + curves[k].title);
  }
  page.body << "</div>";
}

}  // namespace

void write_trace_figures(const std::string& ref, const std::vector<const Run*>& runs, const PlotTraces& traces,
                         const Page& page) {
  const Curves c = curves_of(runs, traces, page.colour_of);
  if (c.curves.empty()) {
    page.body << "<p>No traces for this reference.</p>";
    return;
  }
  const std::string stem = file_stem(ref);
  write_output_and_error(c, ref, stem, page);
  write_control_panels(c.curves, stem, page);
}

}  // namespace ctrlbench::report
