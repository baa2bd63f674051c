// Every registered controller is deterministic, and reset() clears all it remembers: two fresh
// instances reset to the same model and period and fed the same inputs give the same bits,
// and so does a used instance after reset(), the contract that lets a case reuse a controller
// between Monte Carlo samples. Over every registered plant (its nominal model, and the closed
// loop that makes the inputs) and every registered reference: a controller, plant or reference
// added later is covered by itself.
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "controller_fixtures.hpp"
#include "registry_names.hpp"

namespace ctrlbench {
namespace {

constexpr double kTs = 1e-8;  // s, the paper's period
constexpr int kSteps = 3000;

// What a controller gives out: u every step, and its probes after reset() and after each step.
struct Outputs {
  std::vector<std::string> probe_names;
  std::vector<double> u;
  std::vector<double> probes;  // (steps + 1) rows of probe_names.size()
};

void read_probes(const Controller& c, Outputs& out) {
  std::vector<double> row(out.probe_names.size());
  c.probes(row);
  out.probes.insert(out.probes.end(), row.begin(), row.end());
}

// The closed loop on `plant` following `reference`, as sim/ runs it: the inputs it fed the
// controller, and what the controller gave out.
std::vector<Sample> closed_loop(Controller& c, SampledPlant& plant, const Reference& reference,
                                const NominalModel& model, Outputs& out) {
  plant.reset(kTs, 7);
  c.reset(model, kTs);
  out.probe_names = c.probe_names();
  read_probes(c, out);
  std::vector<Sample> inputs;
  for (int k = 0; k < kSteps; ++k) {
    const double t = static_cast<double>(k) * kTs;
    const RefPoint r = reference.at(t);
    const Measurement m = plant.measure();
    inputs.push_back({t, m.y, m.ydot, r.r, r.rdot, r.rddot});
    out.u.push_back(c.step(inputs.back()));
    read_probes(c, out);
    plant.apply(out.u.back());
  }
  return inputs;
}

// `c` reset to `model` and `Ts`, then fed `inputs`.
Outputs replay(Controller& c, const NominalModel& model, double Ts, const std::vector<Sample>& inputs) {
  c.reset(model, Ts);
  Outputs out;
  out.probe_names = c.probe_names();
  read_probes(c, out);
  for (const Sample& s : inputs) {
    out.u.push_back(c.step(s));
    read_probes(c, out);
  }
  return out;
}

std::string bits(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The first place where two outputs differ in a bit, or "".
std::string first_difference(const Outputs& got, const Outputs& want) {
  if (got.probe_names != want.probe_names) return "the probe names differ";
  if (got.u.size() != want.u.size() || got.probes.size() != want.probes.size()) return "the lengths differ";
  const auto same = [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); };
  const std::size_t n = want.probe_names.size();
  for (std::size_t i = 0; i < want.probes.size(); ++i) {
    if (same(got.probes[i], want.probes[i])) continue;
    const std::size_t row = i / n;
    return "probe " + want.probe_names[i % n] + (row == 0 ? " after reset()" : " after step " + std::to_string(row - 1)) +
           ": " + bits(got.probes[i]) + " instead of " + bits(want.probes[i]);
  }
  for (std::size_t k = 0; k < want.u.size(); ++k) {
    if (!same(got.u[k], want.u[k])) {
      return "u at step " + std::to_string(k) + ": " + bits(got.u[k]) + " instead of " + bits(want.u[k]);
    }
  }
  return "";
}

// The controller's defaults, then each other value of each of its choices and flags, one at a
// time: a branch that keeps state only in one setting is covered too.
// A value the controller refuses alone (lti's domain z needs its dt, input two_dof a state
// space of two inputs) is left out: tests/controllers/lti_controller_test.cpp runs those with
// what they need.
std::vector<nlohmann::json> settings(const std::string& controller) {
  const auto& registry = testing::registries().controllers;
  std::vector<nlohmann::json> candidates = {nlohmann::json::object()};
  for (const ParamSpec& s : registry.get(controller).specs) {
    if (s.type == ParamType::boolean) candidates.push_back({{s.name, s.default_number == 0.0}});
    if (s.type != ParamType::choice) continue;
    for (const std::string& c : s.choices) {
      if (c != s.default_choice) candidates.push_back({{s.name, c}});
    }
  }
  std::vector<nlohmann::json> out;
  for (const nlohmann::json& c : candidates) {
    try {
      registry.create(controller, c);
      out.push_back(c);
    } catch (const ConfigError&) {
    }
  }
  return out;
}

// Another plant and period than the case's, with other limits: a used instance has been run
// on this before it is reset to the case's.
NominalModel other_model(const NominalModel& m) { return {2 * m.a1 + 1, 4 * m.a0 + 1, 0.5 * m.b, -1.0, 1.0}; }

using Combination = std::tuple<std::string, std::string>;  // controller, plant

class EveryControllerOnEveryPlant : public ::testing::TestWithParam<Combination> {};

TEST_P(EveryControllerOnEveryPlant, FreshAndResetInstancesGiveTheSameBits) {
  const auto& [controller, plant_name] = GetParam();
  const Registries& reg = testing::registries();
  for (const nlohmann::json& params : settings(controller)) {
    for (const std::string& reference_name : testing::builtin_reference_names()) {
      SCOPED_TRACE(controller + " " + params.dump() + " on " + plant_name + " following " + reference_name);
      auto plant = reg.plants.create(plant_name, nullptr);
      auto reference = reg.references.create(reference_name, nullptr);
      const NominalModel model = plant->nominal();
      auto used = reg.controllers.create(controller, params);
      Outputs in_loop;
      const std::vector<Sample> inputs = closed_loop(*used, *plant, *reference, model, in_loop);
      for (double u : in_loop.u) ASSERT_TRUE(std::isfinite(u)) << "the loop diverged: no test of the bits";

      auto fresh = reg.controllers.create(controller, params);
      EXPECT_EQ(first_difference(replay(*fresh, model, kTs, inputs), in_loop), "") << "a second fresh instance";
      EXPECT_EQ(first_difference(replay(*used, model, kTs, inputs), in_loop), "") << "the used instance after reset()";
      replay(*used, other_model(model), 10 * kTs, inputs);
      EXPECT_EQ(first_difference(replay(*used, model, kTs, inputs), in_loop), "")
          << "the used instance, run on another model and period, after reset() to this one";
      // From the middle of the run on, so that the first sample after reset() is not at rest:
      // on a plant that starts at 0 with an exact sensor, state latched from the first sample
      // would otherwise look cleared.
      const std::vector<Sample> later(inputs.begin() + kSteps / 2, inputs.end());
      auto fresh_later = reg.controllers.create(controller, params);
      EXPECT_EQ(first_difference(replay(*used, model, kTs, later), replay(*fresh_later, model, kTs, later)), "")
          << "the used instance after reset(), fed the run's second half";
    }
  }
}

std::string combination_name(const ::testing::TestParamInfo<Combination>& info) {
  std::string out;
  for (const std::string& part : {std::get<0>(info.param), std::string("__"), std::get<1>(info.param)}) {
    for (char ch : part) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Builtins, EveryControllerOnEveryPlant,
                         ::testing::Combine(::testing::ValuesIn(testing::builtin_controller_names()),
                                            ::testing::ValuesIn(testing::builtin_plant_names())),
                         combination_name);

}  // namespace
}  // namespace ctrlbench
