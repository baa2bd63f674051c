// libFuzzer target: a compare policy file (`ctrlbench compare --policy FILE`,
// compare/compare.hpp), then a comparison judged by it. A refusal is a std::invalid_argument
// or a ConfigError naming the file (exit 2); a policy that was read must judge without
// throwing; any crash or undefined behaviour is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "compare/compare.hpp"
#include "core/config_error.hpp"
#include "core/json_file.hpp"
#include "metrics/metric_table.hpp"

namespace {

namespace rep = ctrlbench::report;

// A base and a new report that differ in every metric of the table and in timing.
std::pair<rep::Report, rep::Report> two_reports() {
  rep::Report base;
  base.context = {{"host", "a"}, {"calibration_kernel_ns", 1000.0}};
  rep::Run run;
  run.id = "c/p/r";
  run.controller = "c";
  run.plant = "p";
  run.reference = "r";
  run.status = "ok";
  for (const rep::MetricInfo& m : rep::metric_table()) run.metrics[std::string(m.name)] = 1e-3;
  run.timing = rep::Timing{};
  run.timing->sketch_ns.assign(200, 10.0);
  base.runs = {run};
  rep::Report next = base;
  for (auto& [name, value] : next.runs[0].metrics) value = 2e-3;
  for (std::size_t i = 0; i < 200; ++i) next.runs[0].timing->sketch_ns[i] = 20.0 + static_cast<double>(i % 7);
  return {base, next};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto reports = two_reports();
  const std::string text(reinterpret_cast<const char*>(data), size);
  rep::Policy policy;
  try {
    policy = rep::Policy::parse(ctrlbench::parse_json_text(text, "policy.json", ctrlbench::kConfigJsonLimits),
                                "policy.json");
  } catch (const std::invalid_argument&) {
    return 0;
  } catch (const ctrlbench::ConfigError&) {
    return 0;
  }
  std::ostringstream out;
  for (const rep::Scope scope : {rep::Scope::all, rep::Scope::accuracy, rep::Scope::timing}) {
    const rep::Comparison c = rep::compare(reports.first, reports.second, policy, scope, scope == rep::Scope::all);
    rep::write_text(out, c, false);
  }
  return 0;
}
