#include "bench/cost/cost.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define CTRLBENCH_HAVE_CALLGRIND 1
#else
#define CTRLBENCH_HAVE_CALLGRIND 0
#endif

#include "bench/case.hpp"
#include "core/config_error.hpp"
#include "core/exception_text.hpp"
#include "core/scratch.hpp"
#include "results/context.hpp"
#include "sim/simulate.hpp"

extern char** environ;

namespace ctrlbench {
namespace {

constexpr const char* kLabelPrefix = "ctrlbench-cost ";

std::string label(std::size_t index, const char* region, long long steps) {
  return kLabelPrefix + std::to_string(index) + " " + region + " " + std::to_string(steps);
}

SimConfig region_config(const Suite& s, const Case& c, long long steps) {
  SimConfig sim;
  sim.dt_s = s.sim.dt_s;
  sim.duration_s = static_cast<double>(steps) * s.sim.dt_s;
  sim.seed = c.seed;
  sim.decimation = static_cast<int>(std::min<long long>(steps, 1'000'000'000));  // one trace row
  return sim;
}

// Collection is off outside the region (valgrind runs with --collect-atstart=no): zero the
// counters, count the region, dump them under its label.
template <class F>
void counted(const std::string& name, F&& region) {
#if CTRLBENCH_HAVE_CALLGRIND
  CALLGRIND_ZERO_STATS;
  CALLGRIND_TOGGLE_COLLECT;
  region();
  CALLGRIND_TOGGLE_COLLECT;
  CALLGRIND_DUMP_STATS_AT(name.c_str());
#else
  (void)name;
  region();
#endif
}

void run_case_regions(const Suite& s, const Case& c, std::size_t index, const Registries& reg, long long steps) {
  // The case's components as the runner makes them (bench/case.hpp), the shortened params.
  const CaseParams p = case_params(s, c, false);
  // Named, not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
  const CaseObjects parts = build_case(s, c, reg, p);
  const auto& plant = parts.plant;
  const auto& controller = parts.controller;
  const auto& reference = parts.reference;
  // A warm-up run, not counted: what a process does once (a symbol bound on its first call, the
  // allocator's first growth) would otherwise fall into the N-step region of the first case to
  // need it, and make that case's count depend on the cases before it.
  (void)simulate(*plant, *controller, *reference, region_config(s, c, 2 * steps));
  for (const long long n : {steps, 2 * steps}) {
    const SimConfig sim = region_config(s, c, n);
    counted(label(index, "loop", n), [&] { (void)simulate(*plant, *controller, *reference, sim); });
  }
  // The inputs of the loop's 2·steps steps, each replayed through a fresh instance.
  SimConfig rec = region_config(s, c, 2 * steps);
  rec.input_samples = static_cast<std::size_t>(2 * steps);
  const Trace tr = simulate(*plant, *controller, *reference, rec);
  if (tr.diverged || tr.inputs.size() != rec.input_samples) return;  // no step counts
  const NominalModel model = plant->nominal();
  auto fresh = reg.controllers.create(s.controllers[c.controller].name, p.controller);
  volatile double sink = 0;
  for (const long long n : {steps, 2 * steps}) {
    fresh->reset(model, s.sim.dt_s);
    counted(label(index, "step", n), [&] {
      double acc = 0;
      for (long long i = 0; i < n; ++i) acc += fresh->step(tr.inputs[static_cast<std::size_t>(i)]);
      sink = acc;
    });
  }
  (void)sink;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tail(const std::string& text, std::size_t lines) {
  std::size_t at = text.size();
  for (; lines > 0 && at > 0; --lines) {
    const std::size_t nl = text.rfind('\n', at - 1);
    if (nl == std::string::npos) return text;
    at = nl;
  }
  return text.substr(at);
}

// Runs argv, waits; the exit status (-1 when it could not start, 128 + signal when killed).
int spawn_and_wait(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);  // its own group, killed on an interrupt
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], nullptr, &attr, args.data(), environ);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) return -1;
  register_child(pid);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  unregister_child(pid);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

}  // namespace

bool running_under_valgrind() {
#if CTRLBENCH_HAVE_CALLGRIND
  return RUNNING_ON_VALGRIND != 0;
#else
  return false;
#endif
}

void run_cost_regions(const Suite& suite, const std::vector<Case>& cases, const Registries& registries,
                      long long steps) {
  for (std::size_t i = 0; i < cases.size(); ++i) {
    try {
      run_case_regions(suite, cases[i], i, registries, steps);
    } catch (...) {  // the parent reports the case without counts, as an error
      std::fprintf(stderr, "ctrlbench cost: %s: %s\n", cases[i].id.c_str(), current_exception_text().c_str());
    }
  }
}

CallgrindDump parse_callgrind_dump(const std::string& text, const std::string& source) {
  CallgrindDump d;
  bool have_label = false, have_summary = false;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    constexpr std::string_view trigger = "desc: Trigger: Client Request: ";
    constexpr std::string_view summary = "summary: ";
    if (line.rfind(trigger, 0) == 0) {
      d.label = line.substr(trigger.size());
      have_label = true;
    } else if (line.rfind(summary, 0) == 0) {
      std::istringstream number(line.substr(summary.size()));
      unsigned long long ir = 0;
      if (!(number >> ir)) throw std::runtime_error(source + ": summary line without a count: " + line);
      d.instructions = static_cast<double>(ir);
      have_summary = true;
    }
  }
  if (!have_label) throw std::runtime_error(source + ": no 'desc: Trigger: Client Request:' line");
  if (!have_summary) throw std::runtime_error(source + ": no 'summary:' line");
  return d;
}

namespace {

// Runs the worker under callgrind in a scratch directory of its own and reads every dump of
// ctrlbench's regions: label → instructions (Ir).
std::map<std::string, double> counted_regions(const std::vector<std::string>& worker) {
  const std::filesystem::path dir = make_scratch_directory(std::filesystem::temp_directory_path(), "ctrlbench-cost");
  const ScratchPath scratch(dir);
  std::vector<std::string> argv{"valgrind", "--tool=callgrind", "--collect-atstart=no",
                                "--callgrind-out-file=" + (dir / "callgrind.out").string(),
                                "--log-file=" + (dir / "valgrind.log").string()};
  argv.insert(argv.end(), worker.begin(), worker.end());
  const int rc = spawn_and_wait(argv);
  if (rc == -1) throw ConfigError("cost: cannot run valgrind (install Debian's valgrind package)");
  if (rc != 0) {
    throw ConfigError("cost: the worker under valgrind exited with status " + std::to_string(rc) + ":\n" +
                      tail(read_text(dir / "valgrind.log"), 12));
  }
  std::map<std::string, double> ir;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("callgrind.out.", 0) != 0) continue;  // the dumps are callgrind.out.1, .2, ...
    const CallgrindDump d = parse_callgrind_dump(read_text(entry.path()), name);
    if (d.label.rfind(kLabelPrefix, 0) == 0) ir[d.label] = d.instructions;
  }
  return ir;
}

// Case `i`'s run: its params, and the instructions a step of its two regions took, or an error.
report::Run cost_run(const Suite& suite, const Case& c, std::size_t i, const Registries& registries,
                     long long steps, const std::map<std::string, double>& ir) {
  report::Run run = case_run(suite, c);
  run.steps = 2 * steps;
  try {
    run.params = resolved_params(suite, c, registries, case_params(suite, c, false));
  } catch (...) {
    run.status = "error";
    run.error = current_exception_text();
    return run;
  }
  auto per_step = [&](const char* region) {
    const auto a = ir.find(label(i, region, steps)), b = ir.find(label(i, region, 2 * steps));
    return a == ir.end() || b == ir.end() ? 0.0 : (b->second - a->second) / static_cast<double>(steps);
  };
  report::Timing t;
  t.instructions_per_step = per_step("step");
  t.loop_instructions_per_step = per_step("loop");
  run.status = t.instructions_per_step > 0 && t.loop_instructions_per_step > 0 ? "ok" : "error";
  if (run.status == "error") run.error = "cost: no counts (the loop diverged or failed within " +
                                         std::to_string(2 * steps) + " steps)";
  run.timing = t;
  return run;
}

}  // namespace

report::Report measure_cost(const Suite& suite, const std::vector<Case>& cases, const Registries& registries,
                            long long steps, const std::vector<std::string>& worker) {
  require_in("cost.steps", static_cast<double>(steps), Range::closed(100, 1e8));
#if !CTRLBENCH_HAVE_CALLGRIND
  throw ConfigError("cost: this ctrlbench was built without valgrind/callgrind.h (Debian's valgrind package)");
#endif
#if defined(__SANITIZE_ADDRESS__)
  throw ConfigError("cost: this ctrlbench is built with AddressSanitizer, which valgrind cannot run; use a build "
                    "without CTRLBENCH_SANITIZE");
#endif
  const std::map<std::string, double> ir = counted_regions(worker);
  report::Report r;
  r.context = report::build_context();
  r.context["cost"] = {{"tool", "valgrind --tool=callgrind"}, {"steps", steps},
                       {"method", "(Ir of 2*steps - Ir of steps) / steps, collection on only in the region"}};
  r.suite = suite.as_given;
  for (std::size_t i = 0; i < cases.size(); ++i) r.runs.push_back(cost_run(suite, cases[i], i, registries, steps, ir));
  return r;
}

}  // namespace ctrlbench
