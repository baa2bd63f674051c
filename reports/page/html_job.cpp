#include "reports/page/html_job.hpp"

#include <fstream>
#include <optional>

#include "bench/runner.hpp"
#include "core/scratch.hpp"
#include "reports/page/html_report.hpp"
#include "sim/hysteresis_loop.hpp"

namespace ctrlbench {

void render_html(const report::Report& r, const Registries& reg, const std::filesystem::path& out_dir,
                 const std::string& traces_dir, Progress& progress) {
  namespace fs = std::filesystem;
  nlohmann::json suite_json = r.suite;
  const nlohmann::json as_run = suite_json.value("as_run", nlohmann::json::object());
  suite_json.erase("as_run");
  const Suite suite = parse_suite(suite_json, "the report's suite", reg);
  bool full = false;
  std::string filter;
  try {
    full = as_run.value("full", false);
    filter = as_run.value("filter", std::string());
  } catch (const nlohmann::json::exception& e) {  // a report written by hand, or edited
    throw ConfigError(std::string("the report's suite.as_run: ") + e.what());
  }

  // Traces made only for the page are removed once it is drawn: the figures keep what they
  // show, decimated, and the page stays a few MB.
  const bool own_traces = traces_dir.empty();
  report::HtmlInputs in;
  in.traces_dir = own_traces ? out_dir / ".traces" : fs::path(traces_dir);
  std::optional<ScratchPath> scratch;  // removed on every way out, an interrupt included
  if (own_traces) {
    scratch.emplace(in.traces_dir);
    RunOptions opt;
    opt.traces_dir = in.traces_dir.string();
    opt.timing = false;
    opt.full = full;
    opt.filter = filter;
    run_suite(suite, reg, opt, progress);
  }
  // Figure 1 for every plant of the suite: 0 → 10 V → 0 at 1 Hz, the loop of the 40th period.
  fs::create_directories(in.traces_dir);
  for (const ComponentSpec& p : suite.plants) {
    auto plant = reg.plants.create(p.name, effective_params(p, full));
    const HysteresisLoop loop = measure_hysteresis_loop(*plant, 10.0, 1.0, 1e-5, 10);
    const fs::path csv = in.traces_dir / ("hysteresis_" + report::file_stem(p.display()) + ".csv");
    std::ofstream os(csv);
    loop.trace.write_csv(os, loop.last_period_begin);
    in.hysteresis.push_back({p.display(), csv});
  }
  report::write_html_report(r, in, out_dir);
  if (!own_traces) {
    for (const auto& [plant, csv] : in.hysteresis) fs::remove(csv);
  }
}

}  // namespace ctrlbench
