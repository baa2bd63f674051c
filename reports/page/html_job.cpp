#include "reports/page/html_job.hpp"

#include <sstream>

#include "bench/runner.hpp"
#include "core/atomic_file.hpp"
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

  // What the page reads but does not keep (the runs' traces when the run wrote none, each
  // plant's hysteresis loop) goes to a directory of its own, made by mkdtemp: never into one
  // of the user's (an existing .traces, the run's --traces), never through a planted symlink,
  // and removed on every way out, an interrupt included. The figures keep what they show,
  // decimated, and the page stays a few MB.
  const ScratchPath scratch(make_scratch_directory(out_dir, ".traces"));
  report::HtmlInputs in;
  in.traces_dir = traces_dir.empty() ? scratch.path() : fs::path(traces_dir);
  if (traces_dir.empty()) {
    RunOptions opt;
    opt.traces_dir = scratch.path().string();
    opt.timing = false;
    opt.full = full;
    opt.filter = filter;
    run_suite(suite, reg, opt, progress);
  }
  // Figure 1 for every plant of the suite: 0 → 10 V → 0 at 1 Hz, the loop of the 40th period.
  for (const ComponentSpec& p : suite.plants) {
    auto plant = reg.plants.create(p.name, effective_params(p, full));
    const HysteresisLoop loop = measure_hysteresis_loop(*plant, 10.0, 1.0, 1e-5, 10);
    const fs::path csv = scratch.path() / ("hysteresis_" + report::file_stem(p.display()) + ".csv");
    std::ostringstream os;
    loop.trace.write_csv(os, loop.last_period_begin);
    write_file_atomically(csv, os.str());
    in.hysteresis.push_back({p.display(), csv});
  }
  report::write_html_report(r, in, out_dir);
}

}  // namespace ctrlbench
