#include "reports/page/tuning_figure.hpp"

#include <cmath>
#include <cstdio>

namespace ctrlbench::report {
namespace {

std::string label_of(const nlohmann::json& entry) {
  return entry.value("label", std::string()).empty() ? entry.value("name", std::string()) : entry.at("label").get<std::string>();
}

double number_at(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : NAN;
}

std::string params_text(const nlohmann::json& params) {
  std::string out;
  for (const auto& [k, v] : params.items()) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.4g", v.is_number() ? v.get<double>() : NAN);
    out += (out.empty() ? "" : ", ") + k + " = " + buf;
  }
  return out;
}

// Entries of `suite` that carry a record, with their labels.
template <class F>
void each_record(const nlohmann::json& suite, F f) {
  if (!suite.contains("controllers") || !suite.at("controllers").is_array()) return;
  for (const auto& entry : suite.at("controllers")) {
    if (entry.is_object() && entry.contains("tuning") && entry.at("tuning").is_object()) f(label_of(entry), entry.at("tuning"));
  }
}

}  // namespace

std::vector<TunedRow> tuned_rows(const nlohmann::json& suite) {
  std::vector<TunedRow> rows;
  each_record(suite, [&](const std::string& label, const nlohmann::json& rec) {
    TunedRow row;
    row.controller = label;
    const nlohmann::json& result = rec.contains("best") ? rec.at("best") : rec.value("least_violating", nlohmann::json::object());
    const nlohmann::json& start = rec.value("initial", nlohmann::json::object());
    row.params = params_text(result.value("params", nlohmann::json::object()));
    row.start_params = params_text(start.value("params", nlohmann::json::object()));
    row.feasible = rec.value("feasible", false);
    row.cost = row.feasible ? number_at(result, "cost") : NAN;
    row.start_feasible = start.value("feasible", false);
    row.start_cost = number_at(start, "cost");
    row.evaluations = rec.value("evaluations", 0LL);
    row.budget = rec.value("budget", 0LL);
    row.wall_s = number_at(rec, "wall_s");
    rows.push_back(std::move(row));
  });
  return rows;
}

Figure convergence_figure(const nlohmann::json& suite, const std::function<std::string(const std::string&)>& colour_of) {
  Figure f;
  f.title = "tuning: best feasible training cost against evaluations";
  f.xlabel = "evaluations of the training set";
  f.ylabel = "best feasible training cost";
  f.log_y = true;
  each_record(suite, [&](const std::string& label, const nlohmann::json& rec) {
    Series s{label, colour_of(label), Series::Style::line, 1.5, {}, {}};
    const auto& curve = rec.value("best_so_far", nlohmann::json::array());
    // A step at each improvement, held to the last evaluation.
    for (const auto& point : curve) {
      const double e = point.at(0).get<double>(), cost = point.at(1).get<double>();
      if (!s.y.empty()) {
        s.x.push_back(e);
        s.y.push_back(s.y.back());
      }
      s.x.push_back(e);
      s.y.push_back(cost);
    }
    if (s.y.empty()) return;  // nothing feasible: no curve
    s.x.push_back(static_cast<double>(rec.value("evaluations", 0LL)));
    s.y.push_back(s.y.back());
    f.series.push_back(std::move(s));
  });
  return f;
}

}  // namespace ctrlbench::report
