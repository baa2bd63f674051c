// The ctrlbench command line.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <CLI/CLI.hpp>

#include <unistd.h>

#include "bench/builtin_suites.hpp"
#include "bench/builtins.hpp"
#include "bench/html_job.hpp"
#include "bench/hysteresis_loop.hpp"
#include "bench/preflight.hpp"
#include "bench/run_estimate.hpp"
#include "bench/runner.hpp"
#include "bench/shard.hpp"
#include "core/atomic_file.hpp"
#include "core/build_info.hpp"
#include "core/interrupts.hpp"
#include "core/json_file.hpp"
#include "core/run_guard.hpp"
#include "core/scratch.hpp"
#include "plugins/loader.hpp"
#include "reports/compare.hpp"
#include "reports/merge.hpp"
#include "reports/reproduction.hpp"
#include "reports/summary.hpp"

namespace {

using namespace ctrlbench;

template <class R>
void list_entries(const char* title, const R& registry) {
  std::cout << title << ":\n";
  for (const auto& e : registry.entries()) {
    std::printf("  %-18s %s  [%s]\n", e.name.c_str(), e.description.c_str(), e.origin.c_str());
  }
}

// Prints the parameters of `name`, looked up in every registry; false if none has it.
template <class R>
bool print_params(const char* kind, const R& registry, const std::string& name) {
  const auto* e = registry.find(name);
  if (!e) return false;
  std::cout << kind << " " << e->name << ": " << e->description << "  [" << e->origin << "]\n"
            << describe_params(e->specs);
  return true;
}

int run_demo(const Registries& reg, const std::string& plant_name, double amplitude_v, double dt_s,
             const std::string& csv) {
  auto plant = reg.plants.create(plant_name, nullptr);
  std::cerr << "demo: open-loop 1 Hz input 0.." << amplitude_v << " V into " << plant_name
            << " at dt = " << dt_s << " s (integrator " << plant->plant().integrator() << ")\n";
  const int decimation = std::max(1, static_cast<int>(1e-4 / dt_s));
  const HysteresisLoop loop = measure_hysteresis_loop(*plant, amplitude_v, 1.0, dt_s, decimation);

  if (csv == "-") {
    loop.trace.write_csv(std::cout, loop.last_period_begin);
  } else {
    const std::filesystem::path path(csv);
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    std::ofstream os(path);
    if (!os) throw ConfigError("--csv: cannot write " + csv);
    loop.trace.write_csv(os, loop.last_period_begin);
    std::cout << "hysteresis loop (Figure 1), last period: "
              << loop.trace.size() - loop.last_period_begin << " rows in " << csv << "\n";
  }
  std::printf("plant %s, input 0..%g V at 1 Hz, 40 periods (loop of the last), %lld steps of %g s\n",
              plant_name.c_str(),
              amplitude_v, loop.trace.steps, dt_s);
  std::printf("  output range        %.4f um\n", loop.range_m * 1e6);
  std::printf("  loop width          %.4f um at u = %.3f V  (%.2f %% of range)\n",
              loop.width_m * 1e6, loop.u_at_width_v, loop.width_pct);
  std::printf("  loop closure        %.3e um (end of the last period vs a period before)\n",
              loop.closure_m * 1e6);
  return 0;
}

// A JSON input that cannot be read or understood is bad input (exit 2), like a bad suite, and
// the message names the file.
template <class Read>
auto read_input(const std::string& path, Read read) {
  try {
    return read();
  } catch (const std::exception& e) {
    const std::string what = e.what();
    throw ConfigError(what.find(path) != std::string::npos ? what : path + ": " + what);
  }
}

report::Report read_report_or_fail(const std::string& path) {
  return read_input(path, [&] { return report::read_report(path); });
}

struct RunArgs {
  std::string suite;
  std::string out = "reports/latest.json";
  RunOptions options;
  bool no_timing = false;
  std::string html;
  std::string shard;
  std::size_t list_shards = 0;
  long long max_steps = RunLimits{}.max_steps;
  bool force = false;
};

Suite resolve_suite(const std::string& arg, const Registries& reg) {
  const std::string name = arg.empty() ? kDefaultSuite : arg;
  if (std::filesystem::exists(name)) return load_suite(name, reg);
  if (const BuiltinSuite* b = find_builtin_suite(name)) return parse_suite(b->json, "built-in suite " + b->name, reg);
  std::string known;
  for (const auto& b : builtin_suites()) known += (known.empty() ? "" : ", ") + b.name;
  throw ConfigError(name + ": no such suite file, and no built-in suite of that name (built-in: " + known + ")");
}

int run_command(const Registries& reg, RunArgs args) {
  const Suite suite = resolve_suite(args.suite, reg);  // every error before anything runs
  args.options.timing = !args.no_timing;
  expand_cases(suite, args.options.filter);            // a filter that selects nothing, too
  Progress progress(std::cerr, isatty(STDERR_FILENO) != 0);
  std::cerr << "suite " << suite.name << " (" << suite.source << "), dt = " << suite.sim.dt_s << " s"
            << (args.options.full ? ", full length" : "") << "\n";
  // Without --traces, the page's traces are temporary.
  const bool page_traces = !args.html.empty() && args.options.traces_dir.empty();
  if (page_traces) args.options.traces_dir = (std::filesystem::path(args.html) / ".traces").string();
  if (!args.shard.empty() && !args.html.empty()) {
    throw ConfigError("--html: not with --shard (merge the shards, then ctrlbench report MERGED --out DIR)");
  }
  if (args.list_shards > 0) {
    write_shard_plan(std::cout, suite, reg, args.options, args.list_shards);
    return 0;
  }
  check_run_targets({args.out, page_traces ? "" : args.options.traces_dir, args.html, suite.source});
  const RunEstimate estimate = estimate_run(
      suite, args.shard.empty() ? expand_cases(suite, args.options.filter)
                                : select_shard(suite, reg, args.options, parse_shard_spec(args.shard)).cases,
      reg, args.options);
  write_estimate(std::cerr, estimate);
  if (!args.force) check_estimate(estimate, machine_limits(args.max_steps, args.options.traces_dir));
  const RunGuard guard(
      "ctrlbench: exit() was called during the run (by a plugin?); no report was written." +
          std::string(args.options.isolate ? "" : " Rerun with --isolate: each case then runs in its own process, "
                                                  "one that exits ends as crashed and the suite goes on."),
      args.options.isolate ? "ctrlbench: crashed during the run; no report was written."
                           : "ctrlbench: crashed during the run; no report was written. If a plugin is at fault, "
                             "rerun with --isolate: each case then runs in its own process, one that crashes ends "
                             "as crashed and the suite goes on.");
  std::optional<ScratchPath> page_scratch;  // removed on every way out, an interrupt included
  if (page_traces) page_scratch.emplace(args.options.traces_dir);
  const report::Report r = args.shard.empty() ? run_suite(suite, reg, args.options, progress)
                                              : run_shard(suite, reg, args.options, parse_shard_spec(args.shard), progress);
  report::write_atomically(r, args.out);
  report::write_summary(std::cout, r);
  std::cout << "\nreport: " << args.out << "\n";
  if (!args.html.empty()) {
    render_html(r, reg, args.html, args.options.traces_dir, progress);
    std::cout << "page: " << (std::filesystem::path(args.html) / "index.html").string() << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ctrlbench: benchmark and compare feedback controllers (TSM+SMDO of Li & Yang 2014, "
               "PID, boundary-layer SMC, TSM) on shared plants and references."};
  app.set_version_flag("--version", std::string("ctrlbench ") + ctrlbench::build_info::kVersion);
  app.require_subcommand(1, 1);

  auto* demo = app.add_subcommand("demo", "open-loop hysteresis loop of the paper's Figure 1");
  std::string plant_name = "li2014";
  double amplitude_v = 10.0;
  double dt_s = 1e-6;
  std::string csv = "reports/demo/hysteresis_loop.csv";
  demo->add_option("--plant", plant_name, "plant (see `ctrlbench list plants`)")->capture_default_str();
  demo->add_option("--amplitude-v", amplitude_v, "peak input voltage U of u = U/2 (1 - cos 2 pi t)")
      ->capture_default_str();
  demo->add_option("--dt", dt_s, "simulation period, s (the plant is exact at any period)")
      ->capture_default_str();
  demo->add_option("--csv", csv, "where to write the last period's loop as CSV (u_v is the input, y_m the output); - for stdout")
      ->capture_default_str();

  RunArgs run_args;
  auto* run = app.add_subcommand("run", "run a suite: simulate every case (controller x plant x reference x seed), "
                                        "time every controller's step(), write a JSON report and print a summary");
  run->add_option("suite", run_args.suite, "suite file (JSON) or built-in suite name (`ctrlbench list suites`); "
                                           "default: li2014, the paper's Section 4");
  run->add_option("-o,--output", run_args.out, "report file, written atomically")->capture_default_str();
  run->add_option("--threads", run_args.options.threads, "simulation threads (default: the cores); results are "
                                                         "bit-identical whatever the count");
  run->add_option("--filter", run_args.options.filter, "run only cases whose id (controller/plant/reference) "
                                                       "matches this regular expression");
  run->add_option("--traces", run_args.options.traces_dir, "write each case's trace (t, r, y, e, u, probes) as CSV here");
  run->add_flag("--full", run_args.options.full, "run the paper's full lengths (e.g. 100 and 1000 stairs) instead "
                                                 "of the suite's shortened ones");
  run->add_flag("--no-timing", run_args.no_timing, "skip the per-step timing phase");
  run->add_option("--html", run_args.html, "also write a comparison page DIR/index.html (figures by gnuplot)");
  run->add_flag("--isolate", run_args.options.isolate,
                "run each case (and its timing) in a child process: a plugin that crashes or hangs "
                "gives its case status crashed or timeout, and the suite goes on");
  run->add_option("--case-timeout", run_args.options.case_timeout_s,
                  "with --isolate: seconds a case may take before it is killed (status timeout)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  run->add_option("--shard", run_args.shard, "run shard I/N only (0 <= I < N): a deterministic part of the cases, "
                                             "balanced by steps; merge the N shard reports with `ctrlbench merge`");
  run->add_option("--list-shards", run_args.list_shards, "print the items and steps of each of N shards, and run nothing")
      ->check(CLI::Range(std::size_t{1}, kMaxShards));
  run->add_option("--max-steps", run_args.max_steps, "refuse a run of more control periods than this, all cases "
                                                     "together, unless --force")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  run->add_flag("--force", run_args.force, "run even past --max-steps, this machine's memory or the free disk "
                                           "space for traces (the estimate printed before every run)");
  std::vector<std::string> merge_in;
  std::string merge_out;
  auto* merge = app.add_subcommand("merge", "merge the shard reports of `ctrlbench run SUITE --shard I/N` into the report "
                                            "one process would have written (exit 2, nothing written, for a missing, "
                                            "duplicate or foreign shard)");
  merge->add_option("shards", merge_in, "the N shard reports, in any order")->required();
  merge->add_option("-o,--output", merge_out, "merged report, written atomically")->required();

  std::string repro_in, repro_out = "docs/reproduction.md";
  auto* reproduce = app.add_subcommand("reproduce", "write docs/reproduction.md from a report of the `reproduction` "
                                                    "suite: the paper's Tables 3 and 4 beside ctrlbench's numbers");
  reproduce->add_option("report", repro_in, "report of `ctrlbench run reproduction`")->required();
  reproduce->add_option("-o,--output", repro_out, "markdown file")->capture_default_str();

  std::vector<std::string> plugins;
  const std::string plugin_help =
      "load controllers, plants or references from a plugin (a shared library built against the "
      "installed ctrlbench SDK); repeatable. Every *.so in the colon-separated directories of "
      "CTRLBENCH_PLUGIN_PATH is loaded too";
  run->add_option("--plugin", plugins, plugin_help);

  std::string cmp_base, cmp_new, cmp_policy, cmp_format = "text", cmp_only = "all";
  bool cmp_normalize = false;
  auto* cmp = app.add_subcommand("compare", "compare two reports, for CI: exit 0 when nothing regressed, 1 when "
                                            "something did, 2 for bad input");
  cmp->add_option("base", cmp_base, "the baseline report")->required();
  cmp->add_option("new", cmp_new, "the report to judge")->required();
  cmp->add_option("--policy", cmp_policy, "policy JSON: per metric (glob) a direction and tolerances "
                                          "(README: Comparing reports); default: the built-in policy");
  cmp->add_option("--format", cmp_format, "text | md (a pull-request comment) | json")
      ->check(CLI::IsMember({"text", "md", "json"}))
      ->capture_default_str();
  cmp->add_option("--only", cmp_only, "judge all, accuracy or timing")
      ->check(CLI::IsMember({"all", "accuracy", "timing"}))
      ->capture_default_str();
  cmp->add_flag("--normalize", cmp_normalize, "judge timing on ratios divided by the two reports' calibration-"
                                              "kernel ratio (machines of different speed)");

  std::string page_in, page_out;
  auto* page = app.add_subcommand("report", "write a self-contained HTML comparison page of a report: tables, "
                                            "every controller's response, error and control signal per reference, "
                                            "the hysteresis loop, per-step timing (figures by gnuplot)");
  page->add_option("report", page_in, "a report of `ctrlbench run`")->required();
  page->add_option("--out", page_out, "directory for index.html and its figures")->required();
  page->add_option("--plugin", plugins, "plugins the report's suite needs");

  auto* list = app.add_subcommand("list", "list registered controllers, plants, references and built-in suites");
  std::string what = "all";
  std::string params_of;
  list->add_option("what", what, "controllers | plants | references | suites | all")
      ->check(CLI::IsMember({"controllers", "plants", "references", "suites", "all"}))
      ->capture_default_str();
  list->add_option("--plugin", plugins, plugin_help);
  list->add_option("--params", params_of,
                   "show the parameters of one controller, plant or reference: name, type, default, "
                   "unit, allowed range, description");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  handle_interrupts();

  try {
    Registries reg = builtin_registries();
    if (const char* dirs = std::getenv("CTRLBENCH_PLUGIN_PATH")) {
      for (const auto& path : plugins_on_path(dirs)) load_plugin(path, reg);
    }
    for (const auto& path : plugins) load_plugin(path, reg);
    if (*list) {
      if (!params_of.empty()) {
        if (print_params("controller", reg.controllers, params_of) ||
            print_params("plant", reg.plants, params_of) ||
            print_params("reference", reg.references, params_of)) {
          return 0;
        }
        std::string known;
        auto add = [&known](const auto& registry) {
          for (const auto& e : registry.entries()) known += (known.empty() ? "" : ", ") + e.name;
        };
        add(reg.controllers);
        add(reg.plants);
        add(reg.references);
        throw ConfigError("--params: no controller, plant or reference named '" + params_of + "'; known: " + known);
      }
      if (what == "controllers" || what == "all") list_entries("controllers", reg.controllers);
      if (what == "plants" || what == "all") list_entries("plants", reg.plants);
      if (what == "references" || what == "all") list_entries("references", reg.references);
      if (what == "suites" || what == "all") {
        std::cout << "suites:\n";
        for (const auto& b : builtin_suites()) std::printf("  %-18s %s\n", b.name.c_str(), b.description.c_str());
      }
      return 0;
    }
    if (*demo) return run_demo(reg, plant_name, amplitude_v, dt_s, csv);
    if (*page) {
      const report::Report r = read_report_or_fail(page_in);
      Progress progress(std::cerr, isatty(STDERR_FILENO) != 0);
      try {
        render_html(r, reg, page_out, "", progress);
      } catch (const ConfigError& e) {  // the report's suite cannot be run again
        throw ConfigError(page_in + ": " + e.what());
      }
      std::cout << "page: " << (std::filesystem::path(page_out) / "index.html").string() << "\n";
      return 0;
    }
    if (*cmp) {
      const report::Report base = read_report_or_fail(cmp_base);
      const report::Report next = read_report_or_fail(cmp_new);
      const report::Policy policy =
          cmp_policy.empty() ? report::Policy::builtin() : read_input(cmp_policy, [&] {
            return report::Policy::parse(read_json_file(cmp_policy, kConfigJsonLimits), cmp_policy);
          });
      const auto scope = cmp_only == "accuracy" ? report::Scope::accuracy
                         : cmp_only == "timing" ? report::Scope::timing
                                                : report::Scope::all;
      const report::Comparison c = report::compare(base, next, policy, scope, cmp_normalize);
      if (cmp_format == "json") {
        std::cout << report::to_json(c).dump(2) << "\n";
      } else {
        report::write_text(std::cout, c, cmp_format == "md");
      }
      return c.regressed() ? 1 : 0;
    }
    if (*merge) {
      report::merge_shard_files(merge_in, merge_out, std::cout);
      return 0;
    }
    if (*reproduce) {
      const report::Report r = read_report_or_fail(repro_in);
      std::ostringstream text;
      read_input(repro_in, [&] { report::write_reproduction(text, r, repro_in); });  // a report of another suite
      check_result_file(repro_out, "-o");
      write_file_atomically(repro_out, text.str());
      std::cout << "wrote " << repro_out << "\n";
      return 0;
    }
    return run_command(reg, run_args);
  } catch (const ConfigError& e) {
    std::cerr << "ctrlbench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ctrlbench: internal error: " << e.what() << "\n";
    return 3;
  }
}
