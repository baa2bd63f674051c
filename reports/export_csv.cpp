#include "reports/export_csv.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "core/csv_cell.hpp"

namespace ctrlbench::report {
namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

void write_csv(std::ostream& os, const Report& r) {
  std::set<std::string> drawn, metrics;
  for (const Run& run : r.runs) {
    if (run.samples) {
      for (const auto& [k, v] : run.samples->drawn) drawn.insert(k);
      for (const auto& [k, v] : run.samples->metrics) metrics.insert(k);
    } else {
      for (const auto& [k, v] : run.metrics) metrics.insert(k);
    }
  }
  os << "id,controller,plant,reference,seed,sample,status";
  for (const auto& k : drawn) os << "," << csv_text_cell("drawn." + k);
  for (const auto& k : metrics) os << "," << csv_text_cell(k);
  os << "\n";
  auto ids = [&](const Run& run) {
    os << csv_text_cell(run.id) << "," << csv_text_cell(run.controller) << "," << csv_text_cell(run.plant) << "," << csv_text_cell(run.reference) << ","
       << run.seed << ",";
  };
  for (const Run& run : r.runs) {
    if (!run.samples) {
      ids(run);
      os << "," << csv_text_cell(run.status);
      for (std::size_t i = 0; i < drawn.size(); ++i) os << ",";
      for (const auto& k : metrics) {
        const auto it = run.metrics.find(k);
        os << "," << (it == run.metrics.end() ? "" : number(it->second));
      }
      os << "\n";
      continue;
    }
    const SampleSet& s = *run.samples;
    for (std::size_t i = 0; i < s.status.size(); ++i) {
      ids(run);
      os << i << "," << csv_text_cell(s.status[i]);
      for (const auto& k : drawn) {
        const auto it = s.drawn.find(k);
        os << "," << (it == s.drawn.end() ? "" : number(it->second[i]));
      }
      for (const auto& k : metrics) {
        const auto it = s.metrics.find(k);
        os << "," << (it == s.metrics.end() ? "" : number(it->second[i]));
      }
      os << "\n";
    }
  }
}

}  // namespace ctrlbench::report
