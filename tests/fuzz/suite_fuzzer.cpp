// libFuzzer target: a suite file, read as `ctrlbench run SUITE` reads it (core/json_file.hpp,
// bench/suite.hpp), then every case configured as the runner would before its loop.
// A refusal is a ConfigError (exit 2 at the command line); any other exception, a crash or
// undefined behaviour is a finding.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "bench/suite.hpp"
#include "core/config_error.hpp"
#include "core/json_file.hpp"
#include "sim/simulate.hpp"

namespace {

// What run_case does before the loop, for one case. Errors here are the case's `error`
// (bench/runner.cpp catches std::exception), so any std::exception is an accepted outcome.
void configure(const ctrlbench::Suite& s, const ctrlbench::Case& c, const ctrlbench::Registries& reg) {
  try {
    auto plant = reg.plants.create(s.plants[c.plant].name, ctrlbench::effective_params(s.plants[c.plant], false));
    auto controller =
        reg.controllers.create(s.controllers[c.controller].name, ctrlbench::effective_params(s.controllers[c.controller], false));
    auto reference =
        reg.references.create(s.references[c.reference].name, ctrlbench::effective_params(s.references[c.reference], false));
    ctrlbench::SimConfig sim;
    sim.dt_s = s.sim.dt_s;
    sim.duration_s = s.sim.duration_s;
    sim.seed = c.seed;
    (void)ctrlbench::step_count(sim, *reference);
    plant->reset(sim.dt_s, sim.seed);
    controller->reset(plant->nominal(), sim.dt_s);
    (void)reference->at(0.0);
  } catch (const std::exception&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ctrlbench::Registries registries = ctrlbench::builtin_registries();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json j = ctrlbench::parse_json_text(text, "fuzz.json", ctrlbench::kConfigJsonLimits);
    const ctrlbench::Suite s = ctrlbench::parse_suite(j, "fuzz.json", registries);
    const std::vector<ctrlbench::Case> cases = ctrlbench::expand_cases(s, "");
    // The first few cases: enough for every component to be built, bounded for speed.
    for (std::size_t i = 0; i < cases.size() && i < 8; ++i) configure(s, cases[i], registries);
  } catch (const ctrlbench::ConfigError&) {
  }
  return 0;
}
