#include "reports/html_report.hpp"

#include "reports/figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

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

// The columns of a trace CSV (t_s, r_m, y_m, e_m, u_v, ...) a page plots, every `stride`-th row.
struct TraceColumns {
  std::vector<double> t, r, y, e, u;
};

long long count_rows(const fs::path& csv) {
  std::ifstream is(csv);
  long long n = -1;  // the header
  std::string line;
  while (std::getline(is, line)) ++n;
  return std::max(0LL, n);
}

TraceColumns read_trace(const fs::path& csv, int stride) {
  std::ifstream is(csv);
  std::string line;
  std::getline(is, line);  // the header
  TraceColumns c;
  for (long long row = 0; std::getline(is, line); ++row) {
    if (row % stride != 0) continue;
    double v[5];
    const char* at = line.c_str();
    for (double& x : v) {
      char* end = nullptr;
      x = std::strtod(at, &end);
      if (end == at) throw std::runtime_error(csv.string() + ": row " + std::to_string(row + 1) + " is not numbers");
      at = *end == ',' ? end + 1 : end;
    }
    for (auto [col, x] : {std::pair{&c.t, v[0]}, {&c.r, v[1]}, {&c.y, v[2]}, {&c.e, v[3]}, {&c.u, v[4]}}) col->push_back(x);
  }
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

std::string cell(const Run& run, const char* key) { return format_metric(run, key, "–"); }

std::string th(const char* key) { return "<th>" + html_escape(metric(key).header) + "</th>"; }

}  // namespace

// Odd, so that a signal alternating every sample (a sampled sliding mode's u) shows as the
// band it is, not as one of its two values.
int plot_stride(long long rows) { return static_cast<int>(std::max(1LL, rows / 2000) | 1); }

void write_html_report(const Report& r, const HtmlInputs& in, const fs::path& out_dir) {
  const fs::path fig = out_dir / "fig";
  fs::create_directories(fig);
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
    body << "<section><h2>" << html_escape(ref) << "</h2>\n<table><tr><th>run</th><th>status</th>" << th("settling_time_s")
         << th("overshoot_pct") << th("rmse_m") << th("max_abs_error_m") << th("u_max_abs_v")
         << "<th>p50 ns</th><th>p99.9 ns</th><th>budget</th></tr>\n";
    std::vector<Curve> curves;
    double dwell = 0.0;
    for (const Run* run : runs) {
      const bool stairs = run->metrics.count("stair_settling_time_mean_s") > 0;
      const std::string controller = id_parts(run->id)[0];
      char p50[32] = "–", p999[32] = "–";
      if (run->timing) {
        std::snprintf(p50, sizeof p50, "%.0f", run->timing->p50_ns);
        std::snprintf(p999, sizeof p999, "%.0f", run->timing->p999_ns);
      }
      const std::string verdict = run->timing ? (run->timing->meets_budget ? "meets" : "misses") : "–";
      body << "<tr class=\"" << html_escape(run->status) << "\"><td><span class=\"swatch\" style=\"background:"
           << colour_of(controller) << "\"></span>" << html_escape(row_label(*run)) << "</td><td>" << html_escape(run->status)
           << "</td><td>" << cell(*run, stairs ? "stair_settling_time_mean_s" : "settling_time_s")
           << "</td><td>" << cell(*run, stairs ? "stair_overshoot_max_pct" : "overshoot_pct")
           << "</td><td>" << cell(*run, "rmse_m") << "</td><td>" << cell(*run, "max_abs_error_m")
           << "</td><td>" << cell(*run, "u_max_abs_v") << "</td><td>" << p50 << "</td><td>" << p999
           << "</td><td class=\"" << verdict << "\">" << verdict << "</td></tr>\n";
      const fs::path csv = in.traces_dir / (file_stem(run->id) + ".csv");
      if (!fs::exists(csv)) continue;
      std::string title = row_label(*run);
      if (run->status != "ok") title += " (" + run->status + ")";
      curves.push_back({title, colour_of(controller), read_trace(csv, plot_stride(count_rows(csv)))});
      if (stairs && run->params.contains("reference")) dwell = run->params["reference"].value("dwell_s", 0.0);
    }
    body << "</table>\n";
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
    draw_svg(time_figure(curves, "control signal", "control u (V)", &TraceColumns::u, 1.0, false), fig / (stem + "_u.svg"));
    body << "<figure><img src=\"fig/" << stem << "_y.svg\" alt=\"output of every controller over " << html_escape(ref)
         << "\"></figure>\n<figure><img src=\"fig/" << stem << "_e.svg\" alt=\"tracking error\"></figure>\n"
         << "<figure><img src=\"fig/" << stem << "_elog.svg\" alt=\"tracking error magnitude\"></figure>\n"
         << "<figure><img src=\"fig/" << stem << "_u.svg\" alt=\"control signal\"></figure>\n";
    if (dwell > 0) {  // a zoom on the first stairs, as in Figure 5
      Figure zoom = time_figure(curves, "the first three stairs", "position (nm)", &TraceColumns::y, 1e9, true);
      zoom.x_range = {0.0, 3 * dwell * 1e3};
      draw_svg(zoom, fig / (stem + "_zoom.svg"));
      body << "<figure><img src=\"fig/" << stem << "_zoom.svg\" alt=\"zoom on the first stairs\"></figure>\n";
    }
    body << "</section>\n";
  }

  // Figure 1: the open-loop hysteresis loop of each plant.
  for (const auto& [plant, csv] : in.hysteresis) {
    const std::string stem = "hysteresis_" + file_stem(plant);
    const TraceColumns loop = read_trace(csv, 1);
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

  // Per-step timing: the CDF through the report's quantiles, per controller, with the budget.
  double budget = 0.0;
  std::vector<std::pair<std::string, const Run*>> timed;  // one run per controller: its first
  for (const Run& run : r.runs) {
    const std::string controller = id_parts(run.id)[0];
    if (!run.timing) continue;
    bool seen = false;
    for (const auto& t : timed) seen = seen || t.first == controller;
    if (!seen) timed.push_back({controller, &run});
    budget = run.timing->budget_ns;
  }
  if (!timed.empty()) {
    Figure f;
    f.title = "per-step compute time (first run of each controller)";
    f.xlabel = "time of one step() (ns)";
    f.ylabel = "fraction of steps";
    f.log_x = true;
    f.y_range = {0.0, 1.02};
    for (const auto& [controller, run] : timed) {
      const Timing& t = *run->timing;
      Series s{controller, colour_of(controller), Series::Style::points, 2.0, {}, {}};
      const std::pair<double, double> points[] = {{t.min_ns, 0.0},   {t.p50_ns, 0.5},   {t.p90_ns, 0.9},
                                                  {t.p99_ns, 0.99},  {t.p999_ns, 0.999}, {t.max_ns, 1.0}};
      for (const auto& [ns, q] : points) {
        s.x.push_back(std::max(ns, 1.0));
        s.y.push_back(q);
      }
      f.series.push_back(std::move(s));
    }
    char label[64];
    std::snprintf(label, sizeof label, "budget %.0f ns", budget);
    if (std::isfinite(budget) && budget > 0) f.markers.push_back({budget, label, "#CC0000"});
    draw_svg(f, fig / "timing_cdf.svg");
    body << "<section><h2>Per-step compute time</h2><p>Cumulative distribution through min, p50, p90, p99, p99.9 and max "
         << "of each controller's first run; the red line is the suite's budget.</p><figure><img src=\"fig/timing_cdf.svg\" "
         << "alt=\"per-step timing\"></figure></section>\n";
  }

  body << "<section><h2>Context</h2><pre>" << html_escape(r.context.dump(2)) << "</pre><h2>Suite as run</h2><pre>"
       << html_escape(r.suite.dump(2)) << "</pre></section>\n";

  std::ofstream os(out_dir / "index.html");
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ctrlbench report</title>\n<style>\n"
     << "body{font-family:Helvetica,Arial,sans-serif;margin:2em;max-width:1100px;color:#222}\n"
     << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}\n"
     << "td:first-child{text-align:left}tr.diverged,tr.error,tr.crashed,tr.timeout{background:#fde2e2}\n"
     << "td.misses{color:#b00}td.meets{color:#070}.swatch{display:inline-block;width:12px;height:12px;margin-right:6px}\n"
     << "figure{margin:0.5em 0}img{max-width:100%}pre{background:#f6f6f6;padding:1em;overflow:auto}\n"
     << "</style></head><body>\n" << body.str()
     << "<script>\n// Reports, for a headless browser, whether every figure decoded.\nwindow.addEventListener('load', () => {\n"
     << "  const imgs = [...document.images];\n  const bad = imgs.filter(i => !i.complete || i.naturalWidth === 0).length;\n"
     << "  document.title = 'ctrlbench report: ' + imgs.length + ' figures, ' + bad + ' not decoded';\n});\n</script>\n"
     << "</body></html>\n";
  if (!os) throw std::runtime_error("cannot write " + (out_dir / "index.html").string());
}

}  // namespace ctrlbench::report
