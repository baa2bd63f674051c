#pragma once
// Helpers shared by the plant tests.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "plants/builtin_plants.hpp"

namespace ctrlbench::testing {

inline const PlantRegistry& plants() {
  static const PlantRegistry r = [] {
    PlantRegistry reg("plant");
    register_builtin_plants(reg);
    return reg;
  }();
  return r;
}

inline std::unique_ptr<SampledPlant> make_plant(const std::string& name, const nlohmann::json& params,
                                                double Ts, std::uint64_t seed = 0) {
  auto p = plants().create(name, params);
  p->reset(Ts, seed);
  return p;
}

}  // namespace ctrlbench::testing
