// ctrlbench cost: instructions per step of each controller's step() and of each closed loop,
// counted by callgrind (bench/cost/cost.hpp), into a report for `ctrlbench compare`.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "bench/builtin_suites.hpp"
#include "bench/cost/cost.hpp"
#include "cli/inputs.hpp"
#include "cli/subcommand.hpp"
#include "core/atomic_file.hpp"
#include "core/same_file.hpp"

namespace ctrlbench::cli {
namespace {

struct CostArgs {
  std::vector<std::string> names;
  std::string out;
  std::string filter;
  long long steps = kCostSteps;
};

// One suite file or built-in suite, else controllers (none: every registered one) on li2014
// under a 1 µm step at the paper's period.
Suite cost_suite(const std::vector<std::string>& names, const Registries& reg) {
  if (names.size() == 1 && (std::filesystem::exists(names[0]) || find_builtin_suite(names[0]))) {
    return resolve_suite(names[0], reg);
  }
  nlohmann::json controllers = names;
  if (names.empty()) {
    for (const auto& e : reg.controllers.entries()) controllers.push_back(e.name);
  }
  for (const auto& n : names) {
    if (!reg.controllers.find(n)) {
      throw ConfigError("cost: " + n + " is neither a suite (file or built-in) nor a registered controller");
    }
  }
  const nlohmann::json j = {{"name", "cost"},
                            {"controllers", controllers},
                            {"plants", {"li2014"}},
                            {"references", {"step_1um"}},
                            {"sim", {{"dt_s", 1e-8}}}};
  return parse_suite(j, "ctrlbench cost", reg);
}

// This process's command line, for the worker that valgrind starts: the same arguments, so
// that it builds the same cases.
std::vector<std::string> own_command_line() {
  std::vector<std::string> argv{std::filesystem::read_symlink("/proc/self/exe").string()};
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string arg;
  bool first = true;
  while (std::getline(in, arg, '\0')) {
    if (!first) argv.push_back(arg);
    first = false;
  }
  return argv;
}

int run_cost(const Registries& reg, const CostArgs& args) {
  const Suite suite = cost_suite(args.names, reg);
  const std::vector<Case> cases = expand_cases(suite, args.filter);
  if (!args.out.empty()) {  // before hours under callgrind
    check_result_file(args.out, "-o");
    refuse_replacing_input(args.out, "-o", suite.source, "the suite file");
  }
  if (running_under_valgrind()) {  // the worker: count, dump, and leave the rest to the parent
    run_cost_regions(suite, cases, reg, args.steps);
    return 0;
  }
  std::cerr << "cost: " << cases.size() << " case(s) of " << suite.name << " under callgrind, " << args.steps
            << " and " << 2 * args.steps << " steps a region\n";
  const report::Report r = measure_cost(suite, cases, reg, args.steps, own_command_line());
  std::printf("%-44s %22s %22s\n", "run", "step() instr/step", "closed loop instr/step");
  bool all_ok = true;
  for (const auto& run : r.runs) {
    if (run.status != "ok") {
      std::printf("%-44s %s\n", run.id.c_str(), run.error.c_str());
      all_ok = false;
      continue;
    }
    std::printf("%-44s %22.2f %22.2f\n", run.id.c_str(), run.timing->instructions_per_step,
                run.timing->loop_instructions_per_step);
  }
  if (!args.out.empty()) {
    report::write_atomically(r, args.out);
    std::cout << "\nreport: " << args.out << "\n";
  }
  return all_ok ? 0 : 1;
}

}  // namespace

void add_cost(CLI::App& sub, CliState& state) {
  auto args = std::make_shared<CostArgs>();
  sub.add_option("names", args->names, "a suite (file or built-in name), or controllers, each on li2014 under "
                                       "step_1um at 1e-8 s; none: every registered controller");
  sub.add_option("-o,--output", args->out, "write the counts as a report (timing.instructions_per_step, "
                                           "timing.loop_instructions_per_step), for ctrlbench compare");
  sub.add_option("--filter", args->filter, "only cases whose id matches this regular expression");
  sub.add_option("--steps", args->steps, "steps of a region (it also runs twice as many; the difference is "
                                         "what is reported)")
      ->check(CLI::Range(100LL, 100'000'000LL))
      ->capture_default_str();
  add_plugin_option(sub, state);
  on_parsed(sub, state, [args](const Registries& reg) { return run_cost(reg, *args); });
}

}  // namespace ctrlbench::cli
