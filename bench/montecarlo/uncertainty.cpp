#include "bench/montecarlo/uncertainty.hpp"

#include <algorithm>
#include <cmath>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "core/stream_key.hpp"

namespace ctrlbench {
namespace {

constexpr int kMaxRejections = 1000;  // a normal truncated to a range that holds its mean accepts ≥ ~half

std::string shown(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

const ParamSpec* find_spec(const ParamSpecs& specs, const std::string& name) {
  for (const ParamSpec& s : specs) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

double nominal_of(const nlohmann::json& nominal, const std::string& name, const std::string& path) {
  const auto it = nominal.find(name);
  if (it == nominal.end() || !it->is_number() || !std::isfinite(it->get<double>())) {
    throw ConfigError(path + ": the plant gives no finite nominal value to draw around");
  }
  return it->get<double>();
}

// The interval a uniform form draws from, for a plant whose nominal value is `v`.
std::pair<double, double> interval(const ParamDraw& d, double v) {
  if (d.form == ParamDraw::Form::uniform) return {d.a, d.b};
  const double lo = d.a * v, hi = d.b * v;
  return {std::min(lo, hi), std::max(lo, hi)};
}

ParamDraw parse_draw(const std::string& name, const nlohmann::json& j, const std::string& path) {
  if (!j.is_object() || j.size() != 1) {
    throw ConfigError(path + ": expected one of {\"normal\": sigma}, {\"normal_rel\": sigma}, {\"uniform\": [lo, hi]}, "
                      "{\"uniform_rel\": [lo, hi]}, got " + j.dump());
  }
  ParamDraw d;
  d.name = name;
  const std::string form = j.begin().key();
  const nlohmann::json& value = j.begin().value();
  const std::string at = path + "." + form;
  if (form == "normal" || form == "normal_rel") {
    d.form = form == "normal" ? ParamDraw::Form::normal : ParamDraw::Form::normal_rel;
    if (!value.is_number()) throw ConfigError(at + ": expected a standard deviation, got " + value.dump());
    d.a = value.get<double>();
    require_in(at, d.a, Range::positive());
  } else if (form == "uniform" || form == "uniform_rel") {
    d.form = form == "uniform" ? ParamDraw::Form::uniform : ParamDraw::Form::uniform_rel;
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
      throw ConfigError(at + ": expected [lo, hi], got " + value.dump());
    }
    d.a = value[0].get<double>();
    d.b = value[1].get<double>();
    require_in(at + "[0]", d.a, Range::any());
    require_in(at + "[1]", d.b, Range::any());
    if (!(d.a < d.b)) throw ConfigError(at + ": lo = " + shown(d.a) + " is not below hi = " + shown(d.b));
  } else {
    throw ConfigError(at + ": unknown form; expected normal, normal_rel, uniform or uniform_rel");
  }
  return d;
}

// Checks `d` against one plant's declaration and nominal value.
void check_against(const ParamDraw& d, const ParamSpecs& specs, const nlohmann::json& nominal, const std::string& path) {
  const ParamSpec* spec = find_spec(specs, d.name);
  if (!spec) throw ConfigError(path + ": the plant declares no parameter " + d.name);
  if (spec->type != ParamType::number) {
    throw ConfigError(path + ": " + d.name + " is of type " + spec->type_name() + "; only numbers can be drawn");
  }
  const double v = nominal_of(nominal, d.name, path);
  const bool relative = d.form == ParamDraw::Form::normal_rel || d.form == ParamDraw::Form::uniform_rel;
  if (relative && v == 0) throw ConfigError(path + ": a relative form needs a non-zero nominal value; it is 0");
  if (d.form == ParamDraw::Form::uniform || d.form == ParamDraw::Form::uniform_rel) {
    const auto [lo, hi] = interval(d, v);
    for (const double end : {lo, hi}) {
      if (!spec->range.contains(end)) {
        throw ConfigError(path + ": draws " + d.name + " = " + shown(end) + ", outside its declared range " +
                          spec->range.to_string() + (spec->unit.empty() ? "" : " " + spec->unit));
      }
    }
  }
}

}  // namespace

Uncertainty parse_uncertainty(const nlohmann::json& j, const std::vector<const ParamSpecs*>& specs,
                              const std::vector<nlohmann::json>& nominal) {
  if (!j.is_object()) throw ConfigError("uncertainty: expected an object, got " + j.dump());
  for (const auto& [key, value] : j.items()) {
    if (key != "samples" && key != "seed" && key != "plant") {
      throw ConfigError("uncertainty." + key + ": unknown key; expected one of samples, seed, plant");
    }
  }
  Uncertainty u;
  const auto samples = j.find("samples");
  if (samples == j.end() || !samples->is_number_integer()) {
    throw ConfigError("uncertainty.samples: expected an integer in [1, " + std::to_string(kMaxSamples) + "], got " +
                      (samples == j.end() ? "nothing" : samples->dump()));
  }
  require_in("uncertainty.samples", samples->get<double>(), Range::closed(1, kMaxSamples));
  u.samples = samples->get<std::size_t>();
  if (const auto seed = j.find("seed"); seed != j.end()) {
    const bool non_negative = seed->is_number_unsigned() || (seed->is_number_integer() && seed->get<long long>() >= 0);
    if (!non_negative) throw ConfigError("uncertainty.seed: expected a non-negative integer, got " + seed->dump());
    u.seed = seed->get<std::uint64_t>();
  }
  const nlohmann::json plant = j.value("plant", nlohmann::json::object());
  if (!plant.is_object()) throw ConfigError("uncertainty.plant: expected an object, got " + plant.dump());
  for (const auto& [name, draw] : plant.items()) {
    const std::string path = "uncertainty.plant." + name;
    ParamDraw d = parse_draw(name, draw, path);
    for (std::size_t p = 0; p < specs.size(); ++p) {
      check_against(d, *specs[p], nominal[p], path + " (plants[" + std::to_string(p) + "])");
    }
    u.plant.push_back(std::move(d));
  }
  return u;
}

std::vector<std::pair<std::string, double>> draw_plant(const Uncertainty& u, const ParamSpecs& specs,
                                                       const nlohmann::json& nominal, std::size_t index) {
  std::vector<std::pair<std::string, double>> out;
  out.reserve(u.plant.size());
  for (const ParamDraw& d : u.plant) {
    const std::string path = "uncertainty.plant." + d.name;
    const ParamSpec* spec = find_spec(specs, d.name);
    if (!spec) throw ConfigError(path + ": the plant declares no parameter " + d.name);
    const double v = nominal_of(nominal, d.name, path);
    // Its own stream per parameter: adding a drawn parameter leaves the others' draws alone.
    boost::random::mt19937_64 engine(stream_seed(StreamKind::plant_draw, u.seed, index, name_key(d.name)));
    double x = 0;
    if (d.form == ParamDraw::Form::normal || d.form == ParamDraw::Form::normal_rel) {
      const double sigma = d.form == ParamDraw::Form::normal ? d.a : d.a * std::abs(v);
      boost::random::normal_distribution<double> normal(v, sigma);
      int tries = 0;
      do {
        if (++tries > kMaxRejections) {
          throw ConfigError(path + ": " + std::to_string(kMaxRejections) + " draws in a row fell outside the declared range " +
                            spec->range.to_string());
        }
        x = normal(engine);
      } while (!spec->range.contains(x));
    } else {
      const auto [lo, hi] = interval(d, v);
      x = boost::random::uniform_real_distribution<double>(lo, hi)(engine);
    }
    if (!spec->range.contains(x)) {
      throw ConfigError(path + ": drew " + d.name + " = " + shown(x) + ", outside its declared range " + spec->range.to_string());
    }
    out.emplace_back(d.name, x);
  }
  return out;
}

std::uint64_t noise_seed(const Uncertainty& u, std::uint64_t case_seed, std::size_t index) {
  return stream_seed(StreamKind::sensor_noise, u.seed, index, case_seed);
}

}  // namespace ctrlbench
