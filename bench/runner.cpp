#include "bench/runner.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstring>
#include <type_traits>
#include <filesystem>
#include <fstream>
#include <thread>

#include "bench/child_process.hpp"
#include "bench/simulate.hpp"
#include "reports/context.hpp"

namespace ctrlbench {
namespace {

constexpr long long kTraceRows = 20000;  // rows a case's trace keeps when decimation is auto

struct CaseOutput {
  report::Run run;
  std::vector<Sample> inputs;
  NominalModel model;
};

template <class R>
nlohmann::json resolved(const R& registry, const std::string& name, const nlohmann::json& params) {
  return validate_params(registry.get(name).specs, params, name).to_json();
}

CaseOutput run_case(const Suite& s, const Case& c, const Registries& reg, const RunOptions& opt) {
  CaseOutput out;
  report::Run& run = out.run;
  const ComponentSpec& cs = s.controllers[c.controller];
  const ComponentSpec& ps = s.plants[c.plant];
  const ComponentSpec& rs = s.references[c.reference];
  run.id = c.id;
  run.controller = cs.name;
  run.plant = ps.name;
  run.reference = rs.name;
  run.seed = c.seed;
  run.dt_s = s.sim.dt_s;
  try {
    const nlohmann::json cp = effective_params(cs, opt.full);
    nlohmann::json pp = effective_params(ps, opt.full);
    if (!s.sim.integrator.empty() && !pp.contains("integrator")) pp["integrator"] = s.sim.integrator;
    const nlohmann::json rp = effective_params(rs, opt.full);
    run.params = {{"controller", resolved(reg.controllers, cs.name, cp)},
                  {"plant", resolved(reg.plants, ps.name, pp)},
                  {"reference", resolved(reg.references, rs.name, rp)}};
    auto plant = reg.plants.create(ps.name, pp);
    auto controller = reg.controllers.create(cs.name, cp);
    auto reference = reg.references.create(rs.name, rp);
    run.integrator = plant->plant().integrator();

    SimConfig sim;
    sim.dt_s = s.sim.dt_s;
    sim.duration_s = s.sim.duration_s;
    sim.seed = c.seed;
    const long long steps = step_count(sim, *reference);
    // Auto decimation is odd: a trace of a signal that alternates every step (a sampled
    // sliding mode's u) then alternates too, instead of aliasing to one of its values.
    sim.decimation = s.sim.decimation > 0 ? s.sim.decimation
                                          : static_cast<int>(std::max(1LL, steps / kTraceRows) | 1);
    sim.input_samples = opt.timing ? s.timing.samples : 0;
    MetricsAccumulator metrics(metrics_config(*reference, sim.dt_s, steps));

    const auto t0 = std::chrono::steady_clock::now();
    Trace trace = simulate(*plant, *controller, *reference, sim, &metrics);
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.steps = trace.steps;
    run.status = trace.diverged ? "diverged" : "ok";
    run.diverged_at_s = trace.diverged_at_s;
    run.metrics = metrics.finish();

    if (!opt.traces_dir.empty()) {
      const std::filesystem::path path = std::filesystem::path(opt.traces_dir) / (report::file_stem(c.id) + ".csv");
      std::ofstream os(path);
      trace.write_csv(os);
      if (!os) throw std::runtime_error("cannot write the trace " + path.string());
    }
    out.inputs = std::move(trace.inputs);
    out.model = plant->nominal();
  } catch (const std::exception& e) {
    run.status = "error";
    run.error = e.what();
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

std::string encode(const CaseOutput& o) {
  const std::string run = report::to_json(o.run).dump();
  std::string out;
  put(out, run.size());
  out += run;
  put(out, o.inputs.size());
  out.append(reinterpret_cast<const char*>(o.inputs.data()), o.inputs.size() * sizeof(Sample));
  put(out, o.model);
  return out;
}

CaseOutput decode(const std::string& in) {
  std::size_t at = 0;
  const auto n = take<std::size_t>(in, at);
  if (at + n > in.size()) throw std::runtime_error("truncated result from the case's process");
  CaseOutput o;
  o.run = report::run_from_json(nlohmann::json::parse(in.substr(at, n)));
  at += n;
  o.inputs.resize(take<std::size_t>(in, at));
  for (auto& s : o.inputs) s = take<Sample>(in, at);
  o.model = take<NominalModel>(in, at);
  return o;
}

// What the parent knows of a case whose process did not come back.
void mark_lost(report::Run& run, const ChildResult& child) {
  run.status = child.kind == ChildResult::Kind::timeout ? "timeout" : "crashed";
  run.error = child.what;
}

CaseOutput run_case_isolated(const Suite& s, const Case& c, const Registries& reg, const RunOptions& opt) {
  const ChildResult child = run_in_child([&] { return encode(run_case(s, c, reg, opt)); }, opt.case_timeout_s);
  if (child.kind == ChildResult::Kind::ok) return decode(child.bytes);
  CaseOutput lost;
  lost.run.id = c.id;
  lost.run.controller = s.controllers[c.controller].name;
  lost.run.plant = s.plants[c.plant].name;
  lost.run.reference = s.references[c.reference].name;
  lost.run.seed = c.seed;
  lost.run.dt_s = s.sim.dt_s;
  mark_lost(lost.run, child);
  return lost;
}

report::Timing to_report(const TimingResult& t) {
  return {t.samples, t.min_ns, t.p50_ns, t.p90_ns, t.p99_ns, t.p999_ns, t.max_ns, t.mean_ns,
          t.batch_mean_ns, t.budget_ns, t.meets_budget, t.max_rate_hz, t.clock_overhead_ns,
          t.clock_resolution_ns, t.repetitions, t.p999_ns_worst_repetition, t.sketch_ns, {}};
}

}  // namespace

report::Report run_suite(const Suite& s, const Registries& reg, const RunOptions& opt, Progress& progress) {
  return run_cases(s, expand_cases(s, opt.filter), reg, opt, progress);
}

report::Report run_cases(const Suite& s, const std::vector<Case>& cases, const Registries& reg, const RunOptions& opt,
                         Progress& progress) {
  if (!opt.traces_dir.empty()) std::filesystem::create_directories(opt.traces_dir);
  std::vector<CaseOutput> outputs(cases.size());

  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads = std::min<unsigned>(opt.threads ? opt.threads : hw, static_cast<unsigned>(cases.size()));
  progress.phase("simulating", cases.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < cases.size(); i = next++) {
      try {
        outputs[i] = opt.isolate ? run_case_isolated(s, cases[i], reg, opt) : run_case(s, cases[i], reg, opt);
      } catch (const std::exception& e) {  // the isolation itself failed (fork, pipe, a truncated result)
        outputs[i].run.id = cases[i].id;
        outputs[i].run.status = "error";
        outputs[i].run.error = e.what();
      }
      progress.done(cases[i].id, outputs[i].run.status, outputs[i].run.wall_s);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  progress.finish();

  report::Report r;
  if (opt.timing) {
    // One case at a time, nothing else running: the measurement is not disturbed by the suite.
    const StepClock clock = StepClock::calibrate();
    r.context["calibration_kernel_ns"] = calibration_kernel_ns(clock);
    std::size_t timed = 0;
    for (const auto& o : outputs) timed += !o.inputs.empty();
    progress.phase("timing", timed);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      CaseOutput& o = outputs[i];
      if (o.inputs.empty()) continue;
      const auto t0 = std::chrono::steady_clock::now();
      auto time_case = [&] {
        auto fresh = reg.controllers.create(o.run.controller, effective_params(s.controllers[cases[i].controller], opt.full));
        return to_report(time_steps(*fresh, o.model, o.run.dt_s, o.inputs, s.timing, s.budget, clock));
      };
      if (!opt.isolate) {
        o.run.timing = time_case();
      } else {
        const ChildResult child = run_in_child(
            [&] { return report::to_json(time_case()).dump(); }, opt.case_timeout_s);
        if (child.kind == ChildResult::Kind::ok) {
          o.run.timing = report::timing_from_json(nlohmann::json::parse(child.bytes));
        } else {
          mark_lost(o.run, child);
          o.run.error = "timing: " + o.run.error;
        }
      }
      progress.done(cases[i].id, "timed", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    progress.finish();
  }

  r.context.update(report::build_context());
  // Where each run was timed: a merge of shards from several hosts keeps it per run.
  for (auto& o : outputs) {
    if (o.run.timing) o.run.timing->host = r.context.at("host").get<std::string>();
  }
  r.suite = s.as_given;
  r.suite["as_run"] = {{"source", s.source}, {"full", opt.full}, {"filter", opt.filter},
                       {"threads", threads}, {"cases", cases.size()}};
  for (auto& o : outputs) r.runs.push_back(std::move(o.run));
  return r;
}

}  // namespace ctrlbench
