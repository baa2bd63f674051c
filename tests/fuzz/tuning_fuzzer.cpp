// libFuzzer target: a suite with a tuning block and controllers' "tune" entries, read as
// `ctrlbench tune SUITE` reads it before its first evaluation (bench/suite.hpp,
// tune/tuning_block.hpp): the block, every tuned controller's training cases and its search
// space. A refusal is a ConfigError (exit 2 at the command line); any other exception, a
// crash or undefined behaviour is a finding, and so is a search space whose values leave
// their axis' range.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "bench/suite.hpp"
#include "core/config_error.hpp"
#include "core/json_file.hpp"
#include "tune/evaluator.hpp"
#include "tune/search_space.hpp"
#include "tune/tuning_block.hpp"

namespace {

// Every coordinate maps into its axis' range, and the range's ends map to the unit interval.
void check_space(const ctrlbench::tune::SearchSpace& space) {
  for (std::size_t i = 0; i < space.size(); ++i) {
    const ctrlbench::tune::Axis& a = space.axes()[i];
    for (const double z : {0.0, 0.25, 0.5, 1.0, -1.0, 2.0}) {
      const double v = space.value(i, z);
      if (!(v >= a.min && v <= a.max)) std::abort();
    }
    for (const double v : {a.min, a.max}) {
      const double z = space.coordinate(i, v);
      if (!(z >= 0.0 && z <= 1.0)) std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ctrlbench::Registries registries = ctrlbench::builtin_registries();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json j = ctrlbench::parse_json_text(text, "fuzz.json", ctrlbench::kConfigJsonLimits);
    const ctrlbench::Suite s = ctrlbench::parse_suite(j, "fuzz.json", registries);
    const ctrlbench::tune::TuningBlock block = ctrlbench::tune::parse_tuning(s, registries);
    for (const auto& c : block.controllers) {
      const ctrlbench::tune::Evaluator evaluator(s, registries, block, c.index, 1);
      (void)evaluator.constraint_names();
      check_space(ctrlbench::tune::SearchSpace(c.axes));
    }
  } catch (const ctrlbench::ConfigError&) {
  }
  return 0;
}
