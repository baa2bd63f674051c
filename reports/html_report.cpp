#include "reports/html_report.hpp"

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

// gnuplot strings are single-quoted; a quote inside is doubled.
std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

long long count_rows(const fs::path& csv) {
  std::ifstream is(csv);
  long long n = -1;  // the header
  std::string line;
  while (std::getline(is, line)) ++n;
  return std::max(0LL, n);
}

void run_gnuplot(const fs::path& script) {
  const std::string cmd = "gnuplot " + gp_quote(script.string()) + " 2>" + gp_quote(script.string() + ".log");
  if (std::system(cmd.c_str()) != 0) {
    std::ifstream log(script.string() + ".log");
    std::stringstream text;
    text << log.rdbuf();
    throw std::runtime_error("gnuplot failed on " + script.string() + ": " + text.str() +
                             " (is gnuplot installed? Debian: apt-get install gnuplot-nox)");
  }
}

struct Curve {
  std::string title, colour;
  fs::path csv;
  int stride;
};

std::string header(const fs::path& svg, const std::string& xlabel, const std::string& ylabel) {
  std::ostringstream gp;
  gp << "set terminal svg size 960,380 dynamic enhanced font 'Helvetica,12' background rgb 'white'\n"
     << "set output " << gp_quote(svg.string()) << "\n"
     << "set datafile separator ','\nset grid\nset key outside right top\n"
     << "set xlabel " << gp_quote(xlabel) << "\nset ylabel " << gp_quote(ylabel) << "\n";
  return gp.str();
}

// One line per curve of column expression `y` against time in ms, after the reference drawn
// with the expression `reference` when it is not empty.
std::string plot_lines(const std::vector<Curve>& curves, const std::string& y, const std::string& reference = "") {
  std::ostringstream gp;
  gp << "plot ";
  bool first = true;
  if (!reference.empty() && !curves.empty()) {
    gp << gp_quote(curves[0].csv.string()) << " every " << curves[0].stride << "::1 using ($1*1e3):(" << reference
       << ") with lines lw 2 dt 2 lc rgb '#444444' title 'reference' noenhanced";
    first = false;
  }
  for (const Curve& c : curves) {
    gp << (first ? "" : ", \\\n     ") << gp_quote(c.csv.string()) << " every " << c.stride << "::1 using ($1*1e3):("
       << y << ") with lines lw 1.5 lc rgb '" << c.colour << "' title " << gp_quote(c.title) << " noenhanced";
    first = false;
  }
  return gp.str() + "\n";
}

void write_figure(const fs::path& dir, const std::string& name, const std::string& body) {
  const fs::path script = dir / (name + ".gp");
  std::ofstream(script) << body;
  run_gnuplot(script);
  fs::remove(script);
  fs::remove(script.string() + ".log");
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
      curves.push_back({title, colour_of(controller), csv, plot_stride(count_rows(csv))});
      if (stairs && run->params.contains("reference")) dwell = run->params["reference"].value("dwell_s", 0.0);
    }
    body << "</table>\n";
    if (curves.empty()) {
      body << "<p>No traces for this reference.</p></section>\n";
      continue;
    }
    const std::string stem = file_stem(ref);
    write_figure(fig, stem + "_y", header(fig / (stem + "_y.svg"), "time (ms)", "position (µm)") +
                                       "set title " + gp_quote("output over the reference") + " noenhanced\n" +
                                       plot_lines(curves, "$3*1e6", "$2*1e6"));
    write_figure(fig, stem + "_e", header(fig / (stem + "_e.svg"), "time (ms)", "tracking error y − r (nm)") +
                                       "set title " + gp_quote("tracking error") + " noenhanced\n" + plot_lines(curves, "$4*1e9"));
    write_figure(fig, stem + "_elog", header(fig / (stem + "_elog.svg"), "time (ms)", "|y − r| (nm)") +
                                          "set logscale y\nset format y '10^{%L}'\nset title " + gp_quote("tracking error, magnitude") +
                                          "\n" + plot_lines(curves, "abs($4)>0 ? abs($4)*1e9 : 1/0"));
    write_figure(fig, stem + "_u", header(fig / (stem + "_u.svg"), "time (ms)", "control u (V)") + "set title " +
                                       gp_quote("control signal") + " noenhanced\n" + plot_lines(curves, "$5"));
    body << "<figure><img src=\"fig/" << stem << "_y.svg\" alt=\"output of every controller over " << html_escape(ref)
         << "\"></figure>\n<figure><img src=\"fig/" << stem << "_e.svg\" alt=\"tracking error\"></figure>\n"
         << "<figure><img src=\"fig/" << stem << "_elog.svg\" alt=\"tracking error magnitude\"></figure>\n"
         << "<figure><img src=\"fig/" << stem << "_u.svg\" alt=\"control signal\"></figure>\n";
    if (dwell > 0) {  // a zoom on the first stairs, as in Figure 5
      char range[64];
      std::snprintf(range, sizeof range, "set xrange [0:%g]\n", 3 * dwell * 1e3);
      write_figure(fig, stem + "_zoom", header(fig / (stem + "_zoom.svg"), "time (ms)", "position (nm)") + range +
                                            "set title " + gp_quote("the first three stairs") + " noenhanced\n" +
                                            plot_lines(curves, "$3*1e9", "$2*1e9"));
      body << "<figure><img src=\"fig/" << stem << "_zoom.svg\" alt=\"zoom on the first stairs\"></figure>\n";
    }
    body << "</section>\n";
  }

  // Figure 1: the open-loop hysteresis loop of each plant.
  for (const auto& [plant, csv] : in.hysteresis) {
    const std::string stem = "hysteresis_" + file_stem(plant);
    write_figure(fig, stem, header(fig / (stem + ".svg"), "input voltage u (V)", "output y (µm)") + "set title " +
                                gp_quote("open-loop hysteresis of " + plant + ", 1 Hz (Figure 1)") + " noenhanced\nset key off\n" +
                                "plot " + gp_quote(csv.string()) + " every ::1 using 5:($3*1e6) with lines lw 2 lc rgb '#0072B2'\n");
    body << "<section><h2>Hysteresis loop of " << html_escape(plant) << "</h2><figure><img src=\"fig/" << stem
         << ".svg\" alt=\"hysteresis loop\"></figure></section>\n";
  }

  // Per-step timing: the CDF through the report's quantiles, per controller, with the budget.
  std::ostringstream cdf;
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
    std::string plot = "plot ";
    int block = 0;
    for (const auto& [controller, run] : timed) {
      const Timing& t = *run->timing;
      cdf << "$t" << block << " << EOD\n";
      const std::pair<double, double> points[] = {{t.min_ns, 0.0},   {t.p50_ns, 0.5},   {t.p90_ns, 0.9},
                                                  {t.p99_ns, 0.99},  {t.p999_ns, 0.999}, {t.max_ns, 1.0}};
      for (const auto& [ns, q] : points) cdf << std::max(ns, 1.0) << "," << q << "\n";
      cdf << "EOD\n";
      plot += (block ? ", \\\n     " : "") + std::string("$t") + std::to_string(block) +
              " using 1:2 with linespoints lw 2 pt 7 lc rgb '" + colour_of(controller) + "' title " + gp_quote(controller) + " noenhanced";
      ++block;
    }
    char arrow[640];
    std::snprintf(arrow, sizeof arrow, "set arrow from %g, graph 0 to %g, graph 1 nohead lw 2 lc rgb '#CC0000'\n"
                  "set label 'budget %.0f ns' at %g, graph 0.95 right offset -0.5,0 tc rgb '#CC0000'\n",
                  budget, budget, budget, budget);
    write_figure(fig, "timing_cdf", header(fig / "timing_cdf.svg", "time of one step() (ns)", "fraction of steps") +
                                        "set logscale x\nset yrange [0:1.02]\nset title " + gp_quote("per-step compute time (first run of each controller)") + "\n" +
                                        arrow + cdf.str() + plot + "\n");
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
