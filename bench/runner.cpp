#include "bench/runner.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>
#include <type_traits>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <thread>

#include "bench/case.hpp"
#include "bench/child_process.hpp"
#include "bench/montecarlo/uncertainty.hpp"
#include "core/atomic_file.hpp"
#include "core/exception_text.hpp"
#include "core/json_file.hpp"
#include "core/worker_pool.hpp"
#include "framework/configuration_record.hpp"
#include "metrics/loop_health.hpp"
#include "results/context.hpp"
#include "sim/simulate.hpp"

namespace ctrlbench {
namespace {

// Cases simulated together before their timing: what is held of recorded inputs is this many
// cases' worth per thread, whatever the suite's size.
constexpr std::size_t kBatchPerThread = 4;

struct CaseOutput {
  report::Run run;
  std::vector<Sample> inputs;
  NominalModel model;
  std::optional<Trace> trace;  // for RunOptions::trace_sink, until the runner hands it over
};

// One closed loop into `run`'s status, metrics, frequency response, steps and wall time (the
// last two added up, for the samples of a Monte Carlo case).
Trace simulate_into(report::Run& run, SampledPlant& plant, Controller& controller, const Reference& reference,
                    const SimConfig& sim, long long steps) {
  MetricsAccumulator metrics(metrics_config(reference, sim.dt_s, steps));
  const auto t0 = std::chrono::steady_clock::now();
  Trace trace = simulate(plant, controller, reference, sim, &metrics);
  run.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.steps += trace.steps;
  run.diverged_at_s = trace.diverged_at_s;
  run.metrics = metrics.finish();
  RunStatus judged = run_status(trace.diverged, trace.cause, run.metrics, metrics.reference_scale());
  run.status = std::move(judged.status);
  run.cause = std::move(judged.cause);
  run.frequency_response = metrics.frequency_response();
  return trace;
}

// The samples a case runs, increasing: a shard's share `c.samples`, or all of the suite's.
std::vector<std::size_t> sample_indices(const Uncertainty& u, const Case& c) {
  std::vector<std::size_t> indices = c.samples;
  if (indices.empty()) {
    indices.resize(u.samples);
    std::iota(indices.begin(), indices.end(), std::size_t{0});
  }
  return indices;
}

// One sample's metrics (NaN where it has none) and status into `set` at position `at` of
// `count`, and its steps and wall time added to the run's.
void record_sample(report::Run& run, report::SampleSet& set, const report::Run& one, std::size_t at,
                   std::size_t count) {
  run.steps += one.steps;
  run.wall_s += one.wall_s;
  set.status.push_back(one.status);
  for (const auto& [name, value] : one.metrics) {
    set.metrics[name].resize(count, std::numeric_limits<double>::quiet_NaN());
    set.metrics[name][at] = value;
  }
}

// The samples of a Monte Carlo case (all, or a shard's share `c.samples`): sample i's plant
// drawn for i (the same for every controller), its noise keyed by (i, case seed), the
// controller built for the nominal plant. Sample 0 gives the run its trace, inputs for timing
// and frequency response; a share without it returns no trace.
std::optional<Trace> run_samples(report::Run& run, const Suite& s, const Case& c, const Registries& reg,
                                 const nlohmann::json& cp, const nlohmann::json& pp, const Reference& reference,
                                 const SimConfig& nominal_sim) {
  const Uncertainty& u = *s.uncertainty;
  const ComponentSpec& cs = s.controllers[c.controller];
  const ComponentSpec& ps = s.plants[c.plant];
  const ParamSpecs& specs = reg.plants.get(ps.name).specs;
  const nlohmann::json& nominal = run.params.at("plant");
  const std::vector<std::size_t> indices = sample_indices(u, c);
  const std::size_t count = indices.size();
  report::SampleSet set;
  set.seed = u.seed;
  set.status.reserve(count);
  const long long steps = step_count(nominal_sim, reference);
  std::optional<Trace> first;
  for (std::size_t at = 0; at < count; ++at) {
    const std::size_t i = indices[at];
    report::Run one;
    try {
      nlohmann::json drawn_params = pp;
      for (const auto& [name, value] : draw_plant(u, specs, nominal, i)) {
        drawn_params[name] = value;
        set.drawn[name].resize(count, std::numeric_limits<double>::quiet_NaN());
        set.drawn[name][at] = value;
      }
      auto plant = reg.plants.create(ps.name, drawn_params);
      auto controller = reg.controllers.create(cs.name, cp);
      SimConfig sim = nominal_sim;
      sim.seed = noise_seed(u, c.seed, i);
      if (i > 0) {  // timing replays sample 0's inputs, the run keeps sample 0's trace
        sim.input_samples = 0;
        // One row: recording a trace that is thrown away took most of a sample's time (metrics
        // see every step whatever the decimation).
        sim.decimation = static_cast<int>(std::clamp(steps, 1LL, 1000000000LL));
      }
      Trace trace = simulate_into(one, *plant, *controller, reference, sim, steps);
      if (i == 0) {
        first = std::move(trace);
        run.diverged_at_s = one.diverged_at_s;
        run.cause = one.cause;
        run.frequency_response = one.frequency_response;
        run.integrator = plant->plant().integrator();
      }
    } catch (...) {  // a drawn plant its factory refuses, a plugin's exception: this sample's error
      one.status = "error";
      if (run.error.empty()) run.error = "sample " + std::to_string(i) + ": " + current_exception_text();
    }
    record_sample(run, set, one, at, count);
  }
  run.status = report::status_of_samples(set.status);
  run.samples = std::move(set);
  return first;
}

CaseOutput run_case(const Suite& s, const Case& c, const Registries& reg, const RunOptions& opt) {
  CaseOutput out;
  report::Run& run = out.run;
  run = case_run(s, c);
  try {
    const CaseParams params = case_params(s, c, opt.full);
    run.params = resolved_params(s, c, reg, params);
    const CaseObjects parts = build_case(s, c, reg, params);
    const auto& plant = parts.plant;
    const auto& controller = parts.controller;
    const auto& reference = parts.reference;
    run.integrator = plant->plant().integrator();

    SimConfig sim;
    sim.dt_s = s.sim.dt_s;
    sim.duration_s = s.sim.duration_s;
    sim.seed = c.seed;
    const long long steps = step_count(sim, *reference);
    sim.decimation = trace_decimation(steps, s.sim.decimation);
    sim.input_samples = opt.timing ? s.timing.samples : 0;

    std::optional<Trace> trace;
    if (s.uncertainty) {
      sim.controller_model = plant->nominal();
      trace = run_samples(run, s, c, reg, params.controller, params.plant, *reference, sim);
    } else {
      trace = simulate_into(run, *plant, *controller, *reference, sim, steps);
    }
    if (const auto* record = dynamic_cast<const RecordsConfiguration*>(controller.get())) {
      // Monte Carlo samples run controllers of their own: this one is configured here.
      if (s.uncertainty) controller->reset(plant->nominal(), s.sim.dt_s);
      run.controller_record = record->configuration_record();
    }
    if (!trace) return out;  // a shard's share of the samples without sample 0: another shard has the trace

    if (!opt.traces_dir.empty()) {
      const std::filesystem::path path = std::filesystem::path(opt.traces_dir) / (c.trace_stem + ".csv");
      std::ostringstream csv;
      trace->write_csv(csv);
      write_file_atomically(path, csv.str());  // never through a planted symlink, never half a file
    }
    out.inputs = std::move(trace->inputs);
    out.model = plant->nominal();
    if (opt.trace_sink) out.trace = std::move(trace);  // its inputs moved out above: not kept twice
  } catch (...) {  // a plugin may throw anything: an int, its own type
    run.status = "error";
    run.error = current_exception_text();
  }
  return out;
}

// A case's output as bytes for the pipe from a child: the run as JSON, then the recorded
// inputs and the nominal model as they are in memory (same binary on both ends).
template <class T>
void put(std::string& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
T take(const std::string& in, std::size_t& at) {
  T v;
  if (at + sizeof v > in.size()) throw std::runtime_error("truncated result from the case's process");
  std::memcpy(&v, in.data() + at, sizeof v);
  at += sizeof v;
  return v;
}

// A vector of trivially copyable values: its size, then its bytes.
template <class T>
void put_vector(std::string& out, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  put(out, v.size());
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}
template <class T>
std::vector<T> take_vector(const std::string& in, std::size_t& at) {
  const auto n = take<std::size_t>(in, at);
  if (n > (in.size() - at) / sizeof(T)) throw std::runtime_error("truncated result from the case's process");
  std::vector<T> v(n);
  if (n > 0) std::memcpy(v.data(), in.data() + at, n * sizeof(T));
  at += n * sizeof(T);
  return v;
}
void put_text(std::string& out, const std::string& text) {
  put(out, text.size());
  out += text;
}
std::string take_text(const std::string& in, std::size_t& at) {
  const auto n = take<std::size_t>(in, at);
  if (n > in.size() - at) throw std::runtime_error("truncated result from the case's process");
  at += n;
  return in.substr(at - n, n);
}

// A trace for the sink, its recorded inputs aside (they travel as the case's own).
void put_trace(std::string& out, const Trace& t) {
  for (const std::vector<double>* column : {&t.t, &t.r, &t.y, &t.u}) put_vector(out, *column);
  put(out, t.probe_names.size());
  for (std::size_t k = 0; k < t.probe_names.size(); ++k) {
    put_text(out, t.probe_names[k]);
    put_vector(out, t.probes[k]);
  }
  put(out, t.steps);
  put(out, t.decimation);
  put(out, t.diverged);
  put(out, t.diverged_at_s);
  put_text(out, t.cause);
}
Trace take_trace(const std::string& in, std::size_t& at) {
  Trace t;
  for (std::vector<double>* column : {&t.t, &t.r, &t.y, &t.u}) *column = take_vector<double>(in, at);
  const auto probes = take<std::size_t>(in, at);
  if (probes > in.size() - at) throw std::runtime_error("truncated result from the case's process");
  for (std::size_t k = 0; k < probes; ++k) {
    t.probe_names.push_back(take_text(in, at));
    t.probes.push_back(take_vector<double>(in, at));
  }
  t.steps = take<long long>(in, at);
  t.decimation = take<int>(in, at);
  t.diverged = take<bool>(in, at);
  t.diverged_at_s = take<double>(in, at);
  t.cause = take_text(in, at);
  return t;
}

std::string encode(const CaseOutput& o) {
  std::string out;
  put_text(out, report::to_json(o.run).dump());
  put_vector(out, o.inputs);
  put(out, o.model);
  put(out, o.trace.has_value());
  if (o.trace) put_trace(out, *o.trace);
  return out;
}

CaseOutput decode(const std::string& in) {
  std::size_t at = 0;
  CaseOutput o;
  o.run = report::run_from_json(parse_json_text(take_text(in, at), "the case's process", kReportJsonLimits));
  o.inputs = take_vector<Sample>(in, at);
  o.model = take<NominalModel>(in, at);
  if (take<bool>(in, at)) o.trace = take_trace(in, at);
  return o;
}

// What the parent knows of a case whose process did not come back.
void mark_lost(report::Run& run, const ChildResult& child) {
  run.status = child.kind == ChildResult::Kind::timeout ? "timeout" : child.kind == ChildResult::Kind::threw ? "error" : "crashed";
  run.error = child.what;
}

CaseOutput run_case_isolated(const Suite& s, const Case& c, const Registries& reg, const RunOptions& opt) {
  const ChildResult child = run_in_child([&] { return encode(run_case(s, c, reg, opt)); }, opt.case_timeout_s);
  if (child.kind == ChildResult::Kind::ok) return decode(child.bytes);
  CaseOutput lost;
  lost.run = case_run(s, c);
  mark_lost(lost.run, child);
  return lost;
}

// Replays a case's recorded inputs through a fresh controller (in a child with --isolate).
// Every failure becomes the run's error: the suite goes on.
void time_case(CaseOutput& o, const Suite& s, const Case& c, const Registries& reg, const RunOptions& opt,
               const StepClock& clock) {
  auto measure = [&] {
    auto fresh = reg.controllers.create(o.run.controller, case_params(s, c, opt.full).controller);
    Timing t = time_steps(*fresh, o.model, o.run.dt_s, o.inputs, s.timing, s.budget, clock);
    t.controller_optimized = reg.controllers.get(o.run.controller).optimized;
    return t;
  };
  try {
    if (!opt.isolate) {
      o.run.timing = measure();
      return;
    }
    const ChildResult child = run_in_child([&] { return report::to_json(measure()).dump(); }, opt.case_timeout_s);
    if (child.kind == ChildResult::Kind::ok) {
      o.run.timing = report::timing_from_json(parse_json_text(child.bytes, "the timing process", kReportJsonLimits));
    } else {
      mark_lost(o.run, child);
      o.run.error = "timing: " + o.run.error;
    }
  } catch (...) {
    o.run.status = "error";
    o.run.error = "timing: " + current_exception_text();
  }
}

}  // namespace

int trace_decimation(long long steps, int suite_decimation) {
  // Auto decimation is odd: a trace of a signal that alternates every step (a sampled
  // sliding mode's u) then alternates too, instead of aliasing to one of its values.
  return suite_decimation > 0 ? suite_decimation : static_cast<int>(std::max(1LL, steps / kAutoTraceRows) | 1);
}

unsigned worker_threads(const RunOptions& opt, std::size_t cases) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(opt.threads ? opt.threads : hw, cases)));
}

std::size_t batch_size(unsigned threads) { return kBatchPerThread * std::max(1u, threads); }

report::Report run_suite(const Suite& s, const Registries& reg, const RunOptions& opt, Progress& progress) {
  report::Report r = run_cases(s, expand_cases(s, opt.filter), reg, opt, progress);
  report::summarize_samples(r);
  return r;
}

report::Report run_cases(const Suite& s, const std::vector<Case>& cases, const Registries& reg, const RunOptions& opt,
                         Progress& progress) {
  if (!opt.traces_dir.empty()) std::filesystem::create_directories(opt.traces_dir);
  report::Report r;
  std::optional<StepClock> clock;
  if (opt.timing) {
    clock = StepClock::calibrate();
    r.context["calibration_kernel_ns"] = calibration_kernel_ns(*clock);
  }

  const unsigned threads = worker_threads(opt, cases.size());
  // Batches: simulated on the pool, then timed one case at a time with nothing else running
  // (the measurement is not disturbed by the suite). Only a batch's recorded inputs are held.
  const std::size_t batch = batch_size(threads);
  progress.phase(opt.timing ? "simulating and timing" : "simulating", cases.size());
  for (std::size_t first = 0; first < cases.size(); first += batch) {
    const std::size_t last = std::min(cases.size(), first + batch);
    std::vector<CaseOutput> outputs(last - first);
    for_each_index(first, last, threads, [&](std::size_t i) {
      CaseOutput& o = outputs[i - first];
      try {
        o = opt.isolate ? run_case_isolated(s, cases[i], reg, opt) : run_case(s, cases[i], reg, opt);
        if (o.trace) {  // handed over on this thread, then dropped: one trace a thread is held
          opt.trace_sink->take(cases[i].id, *o.trace);
          o.trace.reset();
        }
      } catch (...) {  // the isolation itself failed (fork, pipe, a truncated result)
        o.run.id = cases[i].id;
        o.run.status = "error";
        o.run.error = current_exception_text();
      }
      if (!opt.timing) progress.done(cases[i].id, o.run.status, o.run.wall_s);
    });
    for (std::size_t i = first; i < last; ++i) {
      CaseOutput& o = outputs[i - first];
      if (opt.timing && !o.inputs.empty()) {
        const auto t0 = std::chrono::steady_clock::now();
        time_case(o, s, cases[i], reg, opt, *clock);
        const double timed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        progress.done(cases[i].id, o.run.status + (o.run.timing ? ", timed" : ""), o.run.wall_s + timed_s);
      } else if (opt.timing) {
        progress.done(cases[i].id, o.run.status, o.run.wall_s);
      }
      r.runs.push_back(std::move(o.run));
    }
  }
  progress.finish();

  r.context.update(report::build_context());
  // Where each run was timed: a merge of shards from several hosts keeps it per run.
  for (auto& run : r.runs) {
    if (run.timing) run.timing->host = r.context.at("host").get<std::string>();
  }
  r.suite = s.as_given;
  r.suite["as_run"] = {{"source", s.source}, {"full", opt.full}, {"filter", opt.filter},
                       {"threads", threads}, {"cases", cases.size()}};
  return r;
}

}  // namespace ctrlbench
