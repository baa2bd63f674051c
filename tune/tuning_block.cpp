#include "tune/tuning_block.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/stream_key.hpp"
#include "metrics/metric_table.hpp"

namespace ctrlbench::tune {
namespace {

// Every message starts with the suite's source and the field's path.
struct Reader {
  const std::string& source;

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw ConfigError(source + ": " + path + ": " + what);
  }
  static std::string kind(const nlohmann::json& v) { return std::string(v.type_name()) + " " + v.dump(); }

  void only(const nlohmann::json& obj, const std::vector<std::string>& keys, const std::string& path) const {
    if (!obj.is_object()) fail(path, "expected an object, got " + kind(obj));
    for (const auto& item : obj.items()) {
      if (std::find(keys.begin(), keys.end(), item.key()) != keys.end()) continue;
      std::string known;
      for (const auto& k : keys) known += (known.empty() ? "" : ", ") + k;
      fail(path + "." + item.key(), "unknown key; expected one of " + known);
    }
  }
  double number(const nlohmann::json& v, const std::string& path) const {
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(path, "expected a finite number, got " + kind(v));
    return v.get<double>();
  }
  // An integer in [lo, hi]; `what` says what it counts.
  long long integer(const nlohmann::json& v, const std::string& path, long long lo, long long hi,
                    const std::string& what) const {
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
      fail(path, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (" + what +
                     "), got " + kind(v));
    }
    return v.get<long long>();
  }
  std::uint64_t seed(const nlohmann::json& v, const std::string& path) const {
    if (!(v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0))) {
      fail(path, "expected a non-negative integer, got " + kind(v));
    }
    return v.get<std::uint64_t>();
  }
  std::vector<std::uint64_t> seeds(const nlohmann::json& v, const std::string& path) const {
    if (!v.is_array() || v.empty()) fail(path, "expected a non-empty list of non-negative integers");
    std::vector<std::uint64_t> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string at = path + "[" + std::to_string(i) + "]";
      const auto seed = this->seed(v[i], at);
      if (std::find(out.begin(), out.end(), seed) != out.end()) fail(at, std::to_string(seed) + " appears twice");
      out.push_back(seed);
    }
    return out;
  }
  // Labels (or names) of suite entries, as indices.
  std::vector<std::size_t> entries(const nlohmann::json& v, const std::vector<ComponentSpec>& list,
                                   const std::string& path) const {
    if (!v.is_array() || v.empty()) fail(path, "expected a non-empty list of the suite's labels");
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string at = path + "[" + std::to_string(i) + "]";
      if (!v[i].is_string()) fail(at, "expected a label, got " + kind(v[i]));
      const auto it = std::find_if(list.begin(), list.end(),
                                   [&](const ComponentSpec& c) { return c.display() == v[i].get<std::string>(); });
      if (it == list.end()) {
        std::string known;
        for (const auto& c : list) known += (known.empty() ? "" : ", ") + c.display();
        fail(at, "\"" + v[i].get<std::string>() + "\" is not in the suite; known: " + known);
      }
      const auto index = static_cast<std::size_t>(it - list.begin());
      if (std::find(out.begin(), out.end(), index) != out.end()) fail(at, "\"" + it->display() + "\" appears twice");
      out.push_back(index);
    }
    return out;
  }
  void metric(const std::string& name, const std::string& path) const {
    if (report::is_metric_name(name)) return;
    std::string known;
    for (const auto& m : report::metric_names()) known += (known.empty() ? "" : ", ") + m;
    fail(path, "unknown metric; known: " + known);
  }
};

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<Stage> parse_algorithm(const std::string& text, const Reader& in) {
  std::vector<Stage> out;
  std::string known;
  for (const auto& s : known_stages()) known += (known.empty() ? "" : ", ") + s.name;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t plus = std::min(text.find('+', from), text.size());
    const std::string part = lower(text.substr(from, plus - from));
    from = plus + 1;
    const auto it = std::find_if(known_stages().begin(), known_stages().end(), [&](const Stage& s) {
      const std::string name = lower(s.name);
      return part == name || part == name.substr(3);  // "gn_isres" or "isres"
    });
    if (it == known_stages().end()) {
      in.fail("tuning.algorithm", "\"" + text + "\": unknown algorithm \"" + part +
                                      "\"; known (NLopt's, with or without the GN_/LN_ prefix, "
                                      "GLOBAL+LOCAL or one): " + known);
    }
    out.push_back(*it);
  }
  if (out.size() > 2) in.fail("tuning.algorithm", "\"" + text + "\": at most two stages (a global, then a local)");
  return out;
}

// The budget (per start) and the number of starts.
void parse_counts(const nlohmann::json& j, TuningBlock& b, const Reader& in) {
  if (j.contains("budget")) {
    b.budget = in.integer(j.at("budget"), "tuning.budget", 1, 1000000, "training-set evaluations per start");
  }
  if (j.contains("starts")) {
    b.starts = static_cast<std::size_t>(
        in.integer(j.at("starts"), "tuning.starts", 1, 64, "independent optimizer runs per controller"));
  }
  if (b.budget == 1 && b.starts > 1) {
    // Every start would evaluate the same single candidate: the entry's own values.
    if (j.contains("starts")) {
      in.fail("tuning.starts", "= " + std::to_string(b.starts) + " with tuning.budget = 1: every start would "
                               "evaluate the same single candidate (the entry's own values); give starts 1 or a "
                               "larger budget");
    }
    b.starts = 1;
  }
}

void parse_cost(const nlohmann::json& j, TuningBlock& b, const Reader& in) {
  if (!j.is_object() || j.empty()) in.fail("tuning.cost", "expected an object of metric: {\"weight\": w, \"scale\": ...}");
  for (const auto& [metric, term_json] : j.items()) {
    const std::string path = "tuning.cost." + metric;
    in.metric(metric, path);
    CostTerm t;
    t.metric = metric;
    in.only(term_json, {"weight", "scale"}, path);
    if (term_json.contains("weight")) t.weight = in.number(term_json.at("weight"), path + ".weight");
    if (!(t.weight > 0)) in.fail(path + ".weight", "= " + format_value(t.weight) + " must be > 0");
    if (term_json.contains("scale")) {
      const auto& s = term_json.at("scale");
      if (s.is_string() && s.get<std::string>() == "reference") {
        t.scale_by_reference = true;
      } else if (s.is_number()) {
        t.scale = in.number(s, path + ".scale");
        if (!(t.scale > 0)) in.fail(path + ".scale", "= " + format_value(t.scale) + " must be > 0");
      } else {
        in.fail(path + ".scale", "expected \"reference\" (the reference's peak to peak) or a positive number, got " +
                                     Reader::kind(s));
      }
    }
    b.cost.push_back(t);
  }
}

void parse_constraints(const nlohmann::json& j, TuningBlock& b, const Reader& in) {
  if (!j.is_object()) in.fail("tuning.constraints", "expected an object, got " + Reader::kind(j));
  for (const auto& [metric, c] : j.items()) {
    const std::string path = "tuning.constraints." + metric;
    if (metric == "status") {
      if (!(c.is_string() && c.get<std::string>() == "ok")) {
        in.fail(path, "expected \"ok\" (a case that does not end ok is always infeasible), got " + Reader::kind(c));
      }
      continue;
    }
    in.metric(metric, path);
    in.only(c, {"max", "min", "quantile"}, path);
    if (!c.contains("max") && !c.contains("min")) in.fail(path, "expected {\"max\": ...} and/or {\"min\": ...}");
    double q = 1.0;
    if (c.contains("quantile")) {
      q = in.number(c.at("quantile"), path + ".quantile");
      if (!(q >= 0.5 && q <= 1)) {
        in.fail(path + ".quantile", "= " + format_value(q) + " must lie in [0.5, 1] (the share of training cases "
                                                             "the bound holds on; 1: every one)");
      }
    }
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    if (c.contains("min")) {
      lo = in.number(c.at("min"), path + ".min");
      b.constraints.push_back({metric, false, lo, q});
    }
    if (c.contains("max")) {
      hi = in.number(c.at("max"), path + ".max");
      b.constraints.push_back({metric, true, hi, q});
    }
    if (lo > hi) in.fail(path, "min = " + format_value(lo) + " > max = " + format_value(hi));
  }
}

Axis parse_axis(const std::string& name, const nlohmann::json& j, const ParamSpecs& specs,
                const std::string& controller, const std::string& path, const Reader& in) {
  const auto spec = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == name; });
  if (spec == specs.end()) {
    std::string known;
    for (const auto& s : specs) known += (known.empty() ? "" : ", ") + s.name;
    in.fail(path, "unknown parameter of " + controller + "; known: " + known);
  }
  if (spec->type != ParamType::number) in.fail(path, "is " + spec->type_name() + "; only numbers are tuned");
  if (j.is_string() && j.get<std::string>() == "declared") {
    if (!spec->tune) in.fail(path, controller + " declares no tuning range for " + name + "; give min and max");
    return {name, spec->tune->min, spec->tune->max, spec->tune->scale};
  }
  in.only(j, {"min", "max", "scale"}, path);
  if (!j.contains("min") || !j.contains("max")) in.fail(path, "expected {\"min\": ..., \"max\": ..., \"scale\": \"log\"} or \"declared\"");
  Axis a{name, in.number(j.at("min"), path + ".min"), in.number(j.at("max"), path + ".max"), TuneScale::linear};
  if (j.contains("scale")) {
    const auto& s = j.at("scale");
    if (!s.is_string() || (s.get<std::string>() != "log" && s.get<std::string>() != "linear")) {
      in.fail(path + ".scale", "expected \"log\" or \"linear\", got " + Reader::kind(s));
    }
    a.scale = s.get<std::string>() == "log" ? TuneScale::log : TuneScale::linear;
  }
  if (!(a.min < a.max)) in.fail(path, "min = " + format_value(a.min) + " >= max = " + format_value(a.max));
  if (a.scale == TuneScale::log && a.min <= 0) {
    in.fail(path, "a log range must not reach 0 or below: min = " + format_value(a.min));
  }
  for (const auto& [which, v] : {std::pair{"min", a.min}, std::pair{"max", a.max}}) {
    try {
      require_in(path + "." + which, v, spec->range, spec->unit);
    } catch (const ConfigError& e) {
      throw ConfigError(in.source + ": " + e.what());
    }
  }
  return a;
}

// How many plants to train on, drawn from the suite's uncertainty, and with which seed.
void parse_drawn_plants(const Suite& suite, const nlohmann::json& t, TuningBlock& b, const Reader& in) {
  b.drawn_plants = suite.uncertainty ? 8 : 0;
  if (t.contains("drawn_plants")) {
    b.drawn_plants = static_cast<std::size_t>(
        in.integer(t.at("drawn_plants"), "tuning.train.drawn_plants", 0, 256, "0: the nominal plants"));
    if (b.drawn_plants > 0 && !suite.uncertainty) {
      in.fail("tuning.train.drawn_plants", "= " + std::to_string(b.drawn_plants) +
                                               ", but the suite has no uncertainty block to draw plants from");
    }
  }
  if (!suite.uncertainty) {
    if (t.contains("plants_seed")) in.fail("tuning.train.plants_seed", "the suite has no uncertainty block");
    return;
  }
  b.plants_seed = stream_seed(StreamKind::training_plants, suite.uncertainty->seed, 0);
  if (t.contains("plants_seed")) b.plants_seed = in.seed(t.at("plants_seed"), "tuning.train.plants_seed");
  if (b.plants_seed == suite.uncertainty->seed) {
    in.fail("tuning.train.plants_seed", "= " + std::to_string(b.plants_seed) +
                                            " is the suite's uncertainty.seed: the held-out Monte Carlo run would "
                                            "judge the tuned controllers on the very plants they were trained on");
  }
}

void parse_controllers(const Suite& suite, const Registries& reg, TuningBlock& b, const Reader& in) {
  const auto& list = suite.as_given.at("controllers");
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].is_object() || !list[i].contains("tune")) continue;
    const std::string path = "controllers[" + std::to_string(i) + "].tune";
    const std::string& name = suite.controllers[i].name;
    const ParamSpecs& specs = reg.controllers.get(name).specs;
    const auto& t = list[i].at("tune");
    TunedController tc{i, {}};
    if (t.is_string() && t.get<std::string>() == "declared") {
      for (const auto& s : specs) {
        if (s.tune) tc.axes.push_back(parse_axis(s.name, "declared", specs, name, path + "." + s.name, in));
      }
      if (tc.axes.empty()) in.fail(path, name + " declares no tunable parameter; name them with min and max");
    } else if (t.is_object() && !t.empty()) {
      for (const auto& [param, range] : t.items()) {
        tc.axes.push_back(parse_axis(param, range, specs, name, path + "." + param, in));
      }
    } else {
      in.fail(path, "expected \"declared\" or {\"param\": {\"min\": ..., \"max\": ..., \"scale\": ...}}, got " +
                        Reader::kind(t));
    }
    b.controllers.push_back(std::move(tc));
  }
}

}  // namespace

std::string Constraint::name() const {
  std::string out = metric;
  out.append(upper ? " <= " : " >= ").append(format_value(bound));
  if (quantile < 1) out.append(" (p").append(format_value(100 * (upper ? quantile : 1 - quantile))).append(")");
  return out;
}

const std::vector<Stage>& known_stages() {
  static const std::vector<Stage> stages = {
      {"GN_ISRES", true}, {"GN_ORIG_DIRECT", true}, {"GN_ORIG_DIRECT_L", true}, {"LN_COBYLA", false}};
  return stages;
}

TuningBlock parse_tuning(const Suite& suite, const Registries& reg, const nlohmann::json& override_block) {
  const Reader in{suite.source};
  const nlohmann::json j = !override_block.is_null()           ? override_block
                           : suite.as_given.contains("tuning") ? suite.as_given.at("tuning")
                                                               : nlohmann::json();
  if (j.is_null()) in.fail("tuning", "missing; the suite has no tuning block (or give one with --tuning FILE)");
  in.only(j, {"cost", "constraints", "budget", "starts", "algorithm", "seed", "train", "holdout"}, "tuning");
  TuningBlock b;
  b.as_given = j;
  if (!j.contains("cost")) in.fail("tuning.cost", "missing; expected an object of metric: {\"weight\": w}");
  parse_cost(j.at("cost"), b, in);
  if (j.contains("constraints")) parse_constraints(j.at("constraints"), b, in);
  parse_counts(j, b, in);
  if (j.contains("algorithm")) {
    if (!j.at("algorithm").is_string()) in.fail("tuning.algorithm", "expected a string, got " + Reader::kind(j.at("algorithm")));
    b.algorithm = j.at("algorithm").get<std::string>();
  }
  b.stages = parse_algorithm(b.algorithm, in);
  if (j.contains("seed")) b.seed = in.seed(j.at("seed"), "tuning.seed");
  b.train_seeds = suite.sim.seeds;
  for (std::size_t i = 0; i < suite.references.size(); ++i) b.train_references.push_back(i);
  for (std::size_t i = 0; i < suite.plants.size(); ++i) b.train_plants.push_back(i);
  if (j.contains("train")) {
    const auto& t = j.at("train");
    in.only(t, {"seeds", "references", "plants", "full", "drawn_plants", "plants_seed"}, "tuning.train");
    if (t.contains("seeds")) b.train_seeds = in.seeds(t.at("seeds"), "tuning.train.seeds");
    if (t.contains("references")) b.train_references = in.entries(t.at("references"), suite.references, "tuning.train.references");
    if (t.contains("plants")) b.train_plants = in.entries(t.at("plants"), suite.plants, "tuning.train.plants");
    if (t.contains("full")) {
      if (!t.at("full").is_boolean()) in.fail("tuning.train.full", "expected a boolean, got " + Reader::kind(t.at("full")));
      b.train_full = t.at("full").get<bool>();
    }
  }
  parse_drawn_plants(suite, j.value("train", nlohmann::json::object()), b, in);
  b.holdout_seeds = suite.sim.seeds;
  if (j.contains("holdout")) {
    in.only(j.at("holdout"), {"seeds"}, "tuning.holdout");
    if (j.at("holdout").contains("seeds")) b.holdout_seeds = in.seeds(j.at("holdout").at("seeds"), "tuning.holdout.seeds");
  }
  for (const auto seed : b.train_seeds) {
    if (std::find(b.holdout_seeds.begin(), b.holdout_seeds.end(), seed) != b.holdout_seeds.end()) {
      in.fail("tuning.holdout.seeds", "seed " + std::to_string(seed) +
                                          " is also a training seed: a held-out case must not be trained on "
                                          "(set tuning.train.seeds and tuning.holdout.seeds apart)");
    }
  }
  parse_controllers(suite, reg, b, in);
  if (b.controllers.empty()) in.fail("controllers", "no entry has \"tune\": nothing to tune");
  return b;
}

}  // namespace ctrlbench::tune
