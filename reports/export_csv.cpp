#include "reports/export_csv.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/csv_cell.hpp"

namespace ctrlbench::report {
namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Every drawn parameter of the report, in name order: a column each.
std::set<std::string> drawn_parameters(const Report& r) {
  std::set<std::string> out;
  for (const Run& run : r.runs) {
    if (!run.samples) continue;
    for (const auto& [name, values] : run.samples->drawn) out.insert(name);
  }
  return out;
}

// The cells of one run and sample up to the metric: ids, labels, seed, sample, status and the
// drawn parameters (`sample` < 0: a run of the nominal plant, no sample, nothing drawn).
std::string sample_cells(const Run& run, long long sample, const std::set<std::string>& drawn) {
  const std::vector<std::string> labels = id_parts(run.id);
  const auto label = [&](std::size_t i) { return csv_text_cell(i < labels.size() ? labels[i] : std::string()); };
  std::string out = csv_text_cell(run.id) + "," + label(0) + "," + csv_text_cell(run.controller) + "," + label(1) +
                    "," + csv_text_cell(run.plant) + "," + label(2) + "," + csv_text_cell(run.reference) + "," +
                    std::to_string(run.seed) + ",";
  if (sample < 0) {
    out.append(",").append(csv_text_cell(run.status));  // append: GCC 12 warns (-Wrestrict) on "," + string
    for (std::size_t i = 0; i < drawn.size(); ++i) out += ",";
    return out;
  }
  const auto i = static_cast<std::size_t>(sample);
  out.append(std::to_string(sample)).append(",").append(csv_text_cell(run.samples->status[i]));
  for (const std::string& name : drawn) {
    const auto it = run.samples->drawn.find(name);
    out.append(",").append(it == run.samples->drawn.end() ? std::string() : number(it->second[i]));
  }
  return out;
}

// One row per metric of `values` after the sample's cells; one row without a metric where
// there is none (a run that failed before any), so that no run or sample goes missing.
void write_metric_rows(std::ostream& os, const std::string& cells, const std::map<std::string, double>& values) {
  if (values.empty()) os << cells << ",,,\n";
  for (const auto& [name, value] : values) {
    const MetricInfo* info = find_metric(name);
    os << cells << "," << csv_text_cell(name) << "," << csv_text_cell(info ? std::string(info->unit) : std::string())
       << "," << number(value) << "\n";
  }
}

}  // namespace

void write_csv(std::ostream& os, const Report& r) {
  const std::set<std::string> drawn = drawn_parameters(r);
  os << "id,controller_label,controller,plant_label,plant,reference_label,reference,seed,sample,status";
  for (const std::string& name : drawn) os << "," << csv_text_cell("drawn." + name);
  os << ",metric,unit,value\n";
  for (const Run& run : r.runs) {
    if (!run.samples) {
      write_metric_rows(os, sample_cells(run, -1, drawn), run.metrics);
      continue;
    }
    const SampleSet& s = *run.samples;
    for (std::size_t i = 0; i < s.status.size(); ++i) {
      std::map<std::string, double> values;
      for (const auto& [name, per_sample] : s.metrics) values[name] = per_sample[i];
      write_metric_rows(os, sample_cells(run, static_cast<long long>(i), drawn), values);
    }
  }
}

}  // namespace ctrlbench::report
