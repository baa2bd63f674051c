#include "bench/run_estimate.hpp"

#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "bench/shard/shard.hpp"
#include "core/config_error.hpp"

namespace ctrlbench {
namespace {

// Figures of the model, from the data structures (sim/trace.hpp, sim/simulate.hpp) and
// the peak RSS of `ctrlbench run` (getrusage) rounded up.
constexpr double kBaseBytes = 16e6;             // the process, its libraries, the suite (8.5 MB measured)
constexpr double kReportBytesPerRun = 64e3;     // a run in the report, its JSON tree and text (47 kB measured)
// A Monte Carlo sample in the report: some 30 values (metrics, drawn parameters), each a double,
// a JSON node and its text; an upper guess, not measured.
constexpr double kReportBytesPerSample = 4e3;
constexpr double kCsvBytesPerValue = 25;        // "%.17g" and a comma
constexpr double kTraceColumns = 4;             // t, r, y, u besides the probes
constexpr double kProbesGuess = 8;              // TSM+SMDO has 4

std::string bytes_text(double b) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (b >= 1000 && u < 5) {
    b /= 1000;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", b, units[u]);
  return buf;
}

std::string steps_text(double steps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", steps);
  return buf;
}

}  // namespace

RunEstimate estimate_run(const Suite& s, const std::vector<Case>& cases, const Registries& reg, const RunOptions& opt) {
  RunEstimate e;
  e.cases = cases.size();
  if (cases.empty()) return e;
  const std::vector<long long> steps = work_steps(s, cases, reg, opt.full);
  // A controller's probes are known from an instance. With --isolate no controller is made in
  // this process (a plugin's constructor may crash): an upper guess instead.
  std::vector<double> probes(s.controllers.size(), kProbesGuess);
  for (std::size_t i = 0; i < s.controllers.size() && !opt.isolate; ++i) {
    try {
      probes[i] = static_cast<double>(
          reg.controllers.create(s.controllers[i].name, effective_params(s.controllers[i], opt.full))->probe_names().size());
    } catch (...) {  // the run reports it
      probes[i] = 0;
    }
  }
  const bool traces = !opt.traces_dir.empty();
  e.decimation_auto = s.sim.decimation <= 0;
  double in_flight = 0, held = 0;  // the largest case while simulated, and while awaiting its timing
  double kept = 0;                 // what the trace sink keeps of every case's trace, to the end
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const long long n = steps[i];
    e.steps += n;
    const int decimation = trace_decimation(n, s.sim.decimation);
    e.decimation_min = i == 0 ? decimation : std::min(e.decimation_min, decimation);
    e.decimation_max = std::max(e.decimation_max, decimation);
    const double rows = std::ceil(static_cast<double>(n) / decimation);
    const double columns = kTraceColumns + probes[cases[i].controller];
    const double inputs = opt.timing ? static_cast<double>(std::min<long long>(n, static_cast<long long>(s.timing.samples))) *
                                           sizeof(Sample)
                                     : 0.0;
    const double csv = traces ? rows * (columns + 1) * kCsvBytesPerValue : 0.0;  // e is written, not kept
    const double trace = rows * columns * sizeof(double);
    // A trace handed over from an --isolate child is in the parent twice for a moment: the
    // bytes from the pipe and the trace decoded from them.
    const double returned = opt.trace_sink && opt.isolate ? trace : 0.0;
    in_flight = std::max(in_flight, trace + returned + inputs + csv);
    held = std::max(held, inputs);
    e.trace_bytes += csv;
    if (opt.trace_sink) kept += opt.trace_sink->kept_bytes(static_cast<long long>(rows));
  }
  const unsigned threads = worker_threads(opt, cases.size());
  const double batch = static_cast<double>(std::min(batch_size(threads), cases.size()));
  e.memory_bytes =
      kBaseBytes + threads * in_flight + batch * held + static_cast<double>(cases.size()) * kReportBytesPerRun + kept;
  if (s.uncertainty) {
    e.memory_bytes += static_cast<double>(cases.size()) * static_cast<double>(s.uncertainty->samples) * kReportBytesPerSample;
  }
  return e;
}

RunLimits machine_limits(long long max_steps, const std::filesystem::path& traces_dir) {
  RunLimits l;
  l.max_steps = max_steps;
  l.memory_bytes = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
  if (!traces_dir.empty()) {
    std::filesystem::path p = std::filesystem::absolute(traces_dir);
    while (!std::filesystem::exists(p) && p.has_parent_path() && p != p.parent_path()) p = p.parent_path();
    struct statvfs fs {};
    if (::statvfs(p.c_str(), &fs) == 0) l.disk_bytes = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
  }
  return l;
}

void write_estimate(std::ostream& os, const RunEstimate& e) {
  os << "estimate: " << e.cases << " case" << (e.cases == 1 ? "" : "s") << ", " << steps_text(static_cast<double>(e.steps))
     << " steps, peak memory " << bytes_text(e.memory_bytes) << ", traces " << bytes_text(e.trace_bytes);
  if (e.trace_bytes > 0) {  // what a trace file holds of its case: not every step, and the CSV does not say
    os << ", a row every " << e.decimation_min;
    if (e.decimation_max != e.decimation_min) os << " to " << e.decimation_max;
    os << (e.decimation_max == 1 ? " step" : " steps")
       << (e.decimation_auto ? " (sim.decimation auto: about " + std::to_string(kAutoTraceRows) + " rows a case, an odd stride)"
                             : std::string(" (sim.decimation)"));
  }
  os << "\n";
}

void check_estimate(const RunEstimate& e, const RunLimits& l) {
  const std::string force = "; pass --force to run it anyway";
  if (e.steps > l.max_steps) {
    throw ConfigError("the run has " + steps_text(static_cast<double>(e.steps)) + " steps, more than --max-steps " +
                      steps_text(static_cast<double>(l.max_steps)) + force);
  }
  if (e.memory_bytes > l.memory_bytes) {
    throw ConfigError("the run needs about " + bytes_text(e.memory_bytes) + " of memory, more than this machine's " +
                      bytes_text(l.memory_bytes) + force);
  }
  if (e.trace_bytes > 0 && e.trace_bytes > l.disk_bytes) {
    throw ConfigError("the traces need about " + bytes_text(e.trace_bytes) + ", more than the " + bytes_text(l.disk_bytes) +
                      " free where they go" + force);
  }
}

}  // namespace ctrlbench
