#include "results/report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "core/atomic_file.hpp"
#include "core/json_field.hpp"
#include "core/json_file.hpp"
#include "core/text_checks.hpp"
#include "results/json_number.hpp"

namespace ctrlbench::report {
namespace {

// {"first_edge_ns", "bins_per_decade", "counts"}: the layout is fixed (core/step_histogram.hpp),
// and a report with another one is refused rather than drawn wrong.
nlohmann::json histogram_json(const StepHistogram& h) {
  if (h.total() == 0) return nullptr;
  return {{"first_edge_ns", StepHistogram::kFirstEdgeNs},
          {"bins_per_decade", StepHistogram::kBinsPerDecade},
          {"counts", h.counts()}};
}

StepHistogram histogram_from_json(const JsonField& j) {
  if (j.at("first_edge_ns").get<double>() != StepHistogram::kFirstEdgeNs ||
      j.at("bins_per_decade").get<int>() != StepHistogram::kBinsPerDecade) {
    j.fail("bins other than 10 a decade from 1 ns");
  }
  const JsonField counts = j.at("counts");
  if (counts.size() != StepHistogram::kBins) counts.fail("expected " + std::to_string(StepHistogram::kBins) + " counts");
  StepHistogram h;
  for (std::size_t i = 0; i < StepHistogram::kBins; ++i) h.counts()[i] = counts[i].get<std::uint64_t>();
  return h;
}

// The context's members that compare, merge and the page read, of the kind they read.
void check_context(const JsonField& context) {
  for (const char* key : {"date", "host", "cpu", "compiler", "flags", "build_type", "ctrlbench_version", "git_sha"}) {
    if (context.has(key)) context.at(key).get<std::string>();
  }
  if (context.has("cores")) context.at("cores").get<long long>();
  if (context.has("calibration_kernel_ns")) number(context.at("calibration_kernel_ns"));
}

// How the suite was run (suite.as_run), as merge and the page read it.
void check_as_run(const JsonField& suite) {
  if (!suite.has("as_run")) return;
  const JsonField as_run = suite.at("as_run");
  as_run.object();
  if (as_run.has("full")) as_run.at("full").get<bool>();
  if (as_run.has("filter")) as_run.at("filter").get<std::string>();
}

}  // namespace

nlohmann::json to_json(const Timing& t) {
  nlohmann::json j = {{"samples", t.samples},     {"min_ns", t.min_ns},         {"p50_ns", t.p50_ns},
          {"p90_ns", t.p90_ns},       {"p99_ns", t.p99_ns},         {"p999_ns", t.p999_ns},
          {"max_ns", t.max_ns},       {"mean_ns", t.mean_ns},       {"batch_mean_ns", t.batch_mean_ns},
          {"budget_ns", t.budget_ns}, {"meets_budget", t.meets_budget}, {"max_rate_hz", number(t.max_rate_hz)},
          {"clock_overhead_ns", t.clock_overhead_ns}, {"clock_resolution_ns", t.clock_resolution_ns},
          {"repetitions", t.repetitions}, {"p999_ns_worst_repetition", t.p999_ns_worst_repetition},
          {"sketch_ns", t.sketch_ns}, {"host", t.host}, {"histogram", histogram_json(t.histogram)},
          {"instructions_per_step", t.instructions_per_step},
          {"loop_instructions_per_step", t.loop_instructions_per_step}};
  if (t.controller_optimized) j["controller_optimized"] = *t.controller_optimized;
  return j;
}

Timing timing_from_json(const JsonField& j) {
  Timing t;
  t.samples = j.at("samples").get<std::size_t>();
  t.min_ns = number(j.at("min_ns"));
  t.p50_ns = number(j.at("p50_ns"));
  t.p90_ns = number(j.at("p90_ns"));
  t.p99_ns = number(j.at("p99_ns"));
  t.p999_ns = number(j.at("p999_ns"));
  t.max_ns = number(j.at("max_ns"));
  t.mean_ns = number(j.at("mean_ns"));
  t.batch_mean_ns = number(j.at("batch_mean_ns"));
  t.budget_ns = number(j.at("budget_ns"));
  t.meets_budget = j.at("meets_budget").get<bool>();
  t.max_rate_hz = number(j.at("max_rate_hz"));
  t.clock_overhead_ns = j.has("clock_overhead_ns") ? number(j.at("clock_overhead_ns")) : 0.0;
  t.clock_resolution_ns = j.has("clock_resolution_ns") ? number(j.at("clock_resolution_ns")) : 0.0;
  t.repetitions = j.get_or("repetitions", std::size_t{0});
  t.p999_ns_worst_repetition = j.has("p999_ns_worst_repetition") ? number(j.at("p999_ns_worst_repetition")) : 0.0;
  t.sketch_ns = j.get_or("sketch_ns", std::vector<double>{});
  // compare judges these times: a negative or non-finite one is no measurement.
  for (std::size_t i = 0; i < t.sketch_ns.size(); ++i) {
    if (!(t.sketch_ns[i] >= 0) || !std::isfinite(t.sketch_ns[i])) {
      j.at("sketch_ns")[i].fail(nlohmann::json(t.sketch_ns[i]).dump() + "; a per-step time is a finite number of ns, at least 0");
    }
  }
  t.host = j.get_or("host", std::string());
  if (j.has("histogram") && !j.at("histogram").is_null()) t.histogram = histogram_from_json(j.at("histogram"));
  t.instructions_per_step = j.get_or("instructions_per_step", 0.0);  // 0 in reports that predate it
  t.loop_instructions_per_step = j.get_or("loop_instructions_per_step", 0.0);
  if (j.has("controller_optimized")) t.controller_optimized = j.at("controller_optimized").get<bool>();
  return t;
}

nlohmann::json to_json(const Run& run) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [k, v] : run.metrics) metrics[k] = number(v);
  nlohmann::json j = {{"id", run.id},
                      {"controller", run.controller},
                      {"plant", run.plant},
                      {"reference", run.reference},
                      {"params", run.params},
                      {"seed", run.seed},
                      {"dt_s", run.dt_s},
                      {"status", run.status},
                      {"integrator", run.integrator},
                      {"metrics", metrics},
                      {"sim", {{"steps", run.steps}, {"wall_s", run.wall_s}}}};
  if (!run.error.empty()) j["error"] = run.error;
  if (run.status == "diverged") j["diverged_at_s"] = run.diverged_at_s;
  if (!run.cause.empty()) j["cause"] = run.cause;
  if (!run.controller_record.is_null()) j["controller_record"] = run.controller_record;
  if (run.timing) j["timing"] = to_json(*run.timing);
  if (run.samples) j["samples"] = to_json(*run.samples);
  if (!run.frequency_response.empty()) {
    nlohmann::json f_hz = nlohmann::json::array(), gain = nlohmann::json::array(), phase = nlohmann::json::array();
    for (const FrequencyPoint& p : run.frequency_response) {
      f_hz.push_back(number(p.f_hz));
      gain.push_back(number(p.gain));
      phase.push_back(number(p.phase_rad));
    }
    j["frequency_response"] = {{"f_hz", f_hz}, {"gain", gain}, {"phase_rad", phase}};
  }
  return j;
}

namespace {

// A run's parameters as the page and the tables read them: an object of objects, by part, or
// null (a case whose process crashed before it said them).
nlohmann::json params_from_json(const JsonField& params) {
  if (params.is_null()) return nullptr;
  params.for_each_member([](const std::string&, const JsonField& part) { part.object(); });
  return params.json();
}

std::vector<FrequencyPoint> frequency_response_from_json(const JsonField& fr) {
  const JsonField f = fr.at("f_hz"), gain = fr.at("gain"), phase = fr.at("phase_rad");
  if (gain.size() != f.size() || phase.size() != f.size()) fr.fail("f_hz, gain and phase_rad are not lists of one length");
  std::vector<FrequencyPoint> out;
  for (std::size_t i = 0; i < f.size(); ++i) out.push_back({number(f[i]), number(gain[i]), number(phase[i])});
  return out;
}

}  // namespace

Run run_from_json(const JsonField& rj) {
  Run run;
  run.id = rj.at("id").get<std::string>();
  run.controller = rj.at("controller").get<std::string>();
  run.plant = rj.at("plant").get<std::string>();
  run.reference = rj.at("reference").get<std::string>();
  run.params = params_from_json(rj.at("params"));
  run.seed = rj.at("seed").get<std::uint64_t>();
  run.dt_s = rj.at("dt_s").get<double>();
  run.status = rj.at("status").get<std::string>();
  run.error = rj.get_or("error", std::string());
  run.integrator = rj.get_or("integrator", std::string());
  rj.at("metrics").for_each_member([&run](const std::string& k, const JsonField& v) { run.metrics[k] = number(v); });
  if (rj.has("timing")) run.timing = timing_from_json(rj.at("timing"));
  if (rj.has("frequency_response")) run.frequency_response = frequency_response_from_json(rj.at("frequency_response"));
  run.steps = rj.at("sim").at("steps").get<long long>();
  run.wall_s = rj.at("sim").at("wall_s").get<double>();
  run.diverged_at_s = rj.get_or("diverged_at_s", 0.0);
  run.cause = rj.get_or("cause", std::string());
  if (rj.has("controller_record")) run.controller_record = rj.at("controller_record").object();
  if (rj.has("samples")) run.samples = samples_from_json(rj.at("samples"));
  return run;
}

nlohmann::json to_json(const Report& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const Run& run : r.runs) runs.push_back(to_json(run));
  nlohmann::json j = {{"schema", kSchema}, {"schema_version", kSchemaVersion}, {"context", r.context},
                      {"suite", r.suite},  {"runs", runs}};
  if (!r.shard.is_null()) j["shard"] = r.shard;
  if (!r.pairs.empty()) {
    nlohmann::json pairs = nlohmann::json::array();
    for (const PairVerdict& p : r.pairs) pairs.push_back(to_json(p));
    j["pairs"] = pairs;
  }
  return j;
}

namespace {

// Every run's id printable and unique; every pair's runs in the report.
void check_ids(const Report& r, const std::string& source) {
  std::set<std::string> ids;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    // An id is drawn, printed and made a file name: printable text only (core/text_checks.hpp).
    check_text(r.runs[i].id, source + ": runs[" + std::to_string(i) + "].id", 4 * kMaxNameBytes + 32);
    if (!ids.insert(r.runs[i].id).second) throw std::runtime_error(source + ": runs: two runs have the id " + r.runs[i].id);
  }
  for (std::size_t i = 0; i < r.pairs.size(); ++i) {
    for (const std::string* id : {&r.pairs[i].a, &r.pairs[i].b}) {
      if (!ids.count(*id)) throw std::runtime_error(source + ": pairs[" + std::to_string(i) + "]: no run " + *id);
    }
  }
}

}  // namespace

Report from_json(const nlohmann::json& j, const std::string& source) {
  const bool ours = j.is_object() && j.contains("schema") && j.at("schema").is_string() && j.at("schema") == kSchema;
  if (!ours) {
    throw std::runtime_error(source + ": not a ctrlbench report (expected \"schema\": \"" + kSchema + "\")");
  }
  const auto version = j.find("schema_version");
  const bool known = version != j.end() && version->is_number_integer() &&
                     std::find(kKnownSchemaVersions.begin(), kKnownSchemaVersions.end(), version->get<long long>()) !=
                         kKnownSchemaVersions.end();
  if (!known) {
    std::string versions;
    for (int v : kKnownSchemaVersions) versions += (versions.empty() ? "" : ", ") + std::to_string(v);
    throw std::runtime_error(source + ": schema_version " + (version == j.end() ? "missing" : version->dump()) +
                             "; this ctrlbench reads the integer versions " + versions);
  }
  if (!j.contains("runs") || !j.at("runs").is_array()) {
    throw std::runtime_error(source + ": runs: expected a list of runs");
  }
  for (const char* key : {"context", "suite"}) {  // read by compare, the page and reproduce
    if (!j.contains(key) || !j.at(key).is_object()) throw std::runtime_error(source + ": " + key + ": expected an object");
  }
  Report r;
  try {  // each member read names its path: "runs[3].timing.max_ns: expected a number, got ..."
    const JsonField doc(j);
    check_context(doc.at("context"));
    check_as_run(doc.at("suite"));
    r.context = j.at("context");
    r.suite = j.at("suite");
    const JsonField runs = doc.at("runs");
    for (std::size_t i = 0; i < runs.size(); ++i) r.runs.push_back(run_from_json(runs[i]));
    r.shard = j.value("shard", nlohmann::json());
    if (doc.has("pairs")) {
      const JsonField pairs = doc.at("pairs");
      for (std::size_t i = 0; i < pairs.size(); ++i) r.pairs.push_back(pair_from_json(pairs[i]));
    }
  } catch (const nlohmann::json::exception& e) {  // not expected: every read above is checked
    throw std::runtime_error(source + ": malformed report: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(source + ": " + e.what());
  }
  check_ids(r, source);
  return r;
}

std::vector<std::string> id_parts(const std::string& id) {
  std::vector<std::string> parts(1);
  for (char ch : id) {
    if (ch == '/') {
      parts.emplace_back();
    } else {
      parts.back() += ch;
    }
  }
  return parts;
}

std::string reference_label(const Run& run) {
  const auto p = id_parts(run.id);
  return p.size() >= 3 ? p[2] : run.reference;
}

std::string row_label(const Run& run) {
  const auto p = id_parts(run.id);
  if (p.size() < 3) return run.id;
  return p[0] + "/" + p[1] + (p.size() > 3 ? "/" + p[3] : "");
}

std::string format_metric(const Run& run, std::string_view key, const char* missing) {
  const MetricInfo& info = metric(key);
  const auto it = run.metrics.find(std::string(key));
  if (it == run.metrics.end() || !std::isfinite(it->second)) return missing;
  char buf[48];
  std::snprintf(buf, sizeof buf, info.format, it->second * info.scale);
  std::string out = buf;
  // A Monte Carlo run's metric is a mean over the samples with a value: shown with its 95 %
  // interval as [lo, hi] and on how many of the samples it stands, "n too small" below the
  // fewest an interval is given from.
  if (run.samples) {
    const auto agg = run.samples->aggregates.find(std::string(key));
    if (agg != run.samples->aggregates.end()) {
      const stats::Summary& a = agg->second;
      if (std::isfinite(a.mean_ci.lo) && std::isfinite(a.mean_ci.hi)) {
        char lo[32], hi[32];
        std::snprintf(lo, sizeof lo, info.format, a.mean_ci.lo * info.scale);
        std::snprintf(hi, sizeof hi, info.format, a.mean_ci.hi * info.scale);
        out += std::string(" [") + lo + ", " + hi + "]";
      } else {
        out += " (n too small)";
      }
      out += " n=";
      out += std::to_string(a.n);
      if (a.n_samples != a.n) {
        out += '/';
        out += std::to_string(a.n_samples);
      }
    }
  }
  return out;
}

namespace {

constexpr std::size_t kMaxStemBytes = 160;  // with a suffix and extension, under NAME_MAX (255)

// `id` as a file name: '/' → "__", a character other than a letter, a digit, '-', '_' or '.'
// (not first) → '_', cut at kMaxStemBytes; `changed` says whether another id could give the
// same name.
std::string folded_stem(const std::string& id, bool& changed) {
  std::string out;
  changed = false;
  for (char ch : id) {
    if (ch == '/') {
      out += "__";
    } else if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.') {
      out += ch;
    } else {
      out += '_';
      changed = true;
    }
  }
  // "__" stands for '/': an underscore beside another or beside a '/' makes it ambiguous
  // ("a_/b" and "a/_b" both give "a___b").
  changed = changed || id.find("__") != std::string::npos || id.find("_/") != std::string::npos ||
            id.find("/_") != std::string::npos;
  if (!out.empty() && out[0] == '.') {  // no hidden file, no name "." or ".."
    out[0] = '_';
    changed = true;
  }
  if (out.size() > kMaxStemBytes) {
    out.resize(kMaxStemBytes);
    changed = true;
  }
  return out;
}

// '~' and 12 hex digits of the FNV-1a (64 bit) hash of the id itself: distinct ids keep
// distinct names. '~' is never in a folded name, so a suffixed one cannot take another's place.
std::string hash_suffix(const std::string& id) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char ch : id) h = (h ^ ch) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  std::string out = "~";  // appended: GCC 12 warns (-Wrestrict) on "~" + string
  return out.append(hex, 12);
}

}  // namespace

std::string file_stem(const std::string& id) {
  bool changed = false;
  std::string out = folded_stem(id, changed);
  return changed ? out + hash_suffix(id) : out;
}

std::vector<std::string> distinct_file_stems(const std::vector<std::string>& ids) {
  std::vector<std::string> out;
  std::map<std::string, std::size_t> uses;
  for (const std::string& id : ids) {
    bool changed = false;
    out.push_back(folded_stem(id, changed));
    ++uses[out.back()];
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (uses[out[i]] > 1) out[i] += hash_suffix(ids[i]);
  }
  return out;
}

void write_atomically(const Report& r, const std::filesystem::path& path) {
  write_file_atomically(path, to_json(r).dump(2) + "\n");
}

Report read_report(const std::filesystem::path& path) {
  return from_json(read_json_file(path, kReportJsonLimits), path.string());
}

}  // namespace ctrlbench::report
