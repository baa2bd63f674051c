#include "reports/summary.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace ctrlbench::report {
namespace {

std::string timing_cell(const Run& run, double Timing::*field) {
  if (!run.timing) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", (*run.timing).*field);
  return buf;
}

const char* header(std::string_view key) { return metric(key).header; }

}  // namespace

void write_summary(std::ostream& os, const Report& r) {
  std::vector<std::string> refs;
  for (const Run& run : r.runs) {
    const std::string ref = reference_label(run);
    bool seen = false;
    for (const auto& x : refs) seen = seen || x == ref;
    if (!seen) refs.push_back(ref);
  }
  char line[256];
  for (const std::string& ref : refs) {
    os << "\n" << ref << "\n";
    std::snprintf(line, sizeof line, "  %-28s %-8s %10s %10s %12s %12s %10s %8s %8s %7s\n", "run", "status",
                  header("settling_time_s"), header("overshoot_pct"), header("rmse_m"), header("max_abs_error_m"),
                  header("u_max_abs_v"), "p50 ns", "p99 ns", "budget");
    os << line;
    for (const Run& run : r.runs) {
      if (reference_label(run) != ref) continue;
      const bool stairs = run.metrics.count("stair_settling_time_mean_s") > 0;
      const std::string settle = format_metric(run, stairs ? "stair_settling_time_mean_s" : "settling_time_s");
      const std::string overshoot = format_metric(run, stairs ? "stair_overshoot_max_pct" : "overshoot_pct");
      const std::string budget = run.timing ? (run.timing->meets_budget ? "meets" : "misses") : "-";
      std::snprintf(line, sizeof line, "  %-28s %-8s %10s %10s %12s %12s %10s %8s %8s %7s\n", row_label(run).c_str(),
                    run.status.c_str(), settle.c_str(), overshoot.c_str(), format_metric(run, "rmse_m").c_str(),
                    format_metric(run, "max_abs_error_m").c_str(), format_metric(run, "u_max_abs_v").c_str(),
                    timing_cell(run, &Timing::p50_ns).c_str(), timing_cell(run, &Timing::p99_ns).c_str(),
                    budget.c_str());
      os << line;
      if (run.status == "error") os << "      error: " << run.error << "\n";
    }
  }
  if (!r.runs.empty() && r.runs.front().timing) {
    const Timing& t = *r.runs.front().timing;
    std::snprintf(line, sizeof line,
                  "\nsettle: 1 %% band (staircases: mean over stairs); budget: p99.9 of step() within %.0f ns "
                  "(suite budget)\n",
                  t.budget_ns);
    os << line;
  }
}

}  // namespace ctrlbench::report
