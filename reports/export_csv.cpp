#include "reports/export_csv.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

namespace ctrlbench::report {
namespace {

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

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
  for (const auto& k : drawn) os << "," << field("drawn." + k);
  for (const auto& k : metrics) os << "," << field(k);
  os << "\n";
  auto ids = [&](const Run& run) {
    os << field(run.id) << "," << field(run.controller) << "," << field(run.plant) << "," << field(run.reference) << ","
       << run.seed << ",";
  };
  for (const Run& run : r.runs) {
    if (!run.samples) {
      ids(run);
      os << "," << field(run.status);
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
      os << i << "," << field(s.status[i]);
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
