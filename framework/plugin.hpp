#pragma once
/// @file
/// The plugin SDK. A plugin is a shared library with one entry point, declared by
/// CTRLBENCH_PLUGIN, that adds controllers, plants or references to ctrlbench's registries,
/// exactly as the built-ins are added (through Registry::add; nothing is reserved for them):
///
///   class MyController final : public ctrlbench::Controller {
///    public:
///     explicit MyController(const ctrlbench::ParamValues& p) : gain_(p.number("gain")) {}
///     void reset(const ctrlbench::NominalModel& m, double Ts) override { ... }
///     double step(const ctrlbench::Sample& s) noexcept override { ... }
///   };
///   CTRLBENCH_PLUGIN(registrar) {
///     registrar.add_controller<MyController>("my_ctrl", "what it is",
///         {ctrlbench::ParamSpec::number("gain", 1.0, "V/m", ctrlbench::Range::positive(), "...")});
///   }

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "framework/controller.hpp"
#include "framework/params.hpp"
#include "framework/plant.hpp"
#include "framework/reference.hpp"
#include "framework/registries.hpp"

namespace ctrlbench {

/// Bumped whenever a change of these headers breaks plugins built against older ones.
inline constexpr int kPluginAbiVersion = 2;  // 2: Reference::at_steps and reads_in_blocks

/// What a plugin's entry point receives: the registries, and the origin (the plugin's file)
/// that every entry it adds is listed with.
class Registrar {
 public:
  /// `optimized`: what the plugin's CTRLBENCH_PLUGIN recorded of __OPTIMIZE__ (nullopt: a
  /// plugin built before it did), given to every entry it adds.
  Registrar(Registries& registries, std::string origin, std::optional<bool> optimized = std::nullopt)
      : registries_(registries), origin_(std::move(origin)), optimized_(optimized) {}

  /// Adds controller T, constructed from its validated parameters: T(const ParamValues&).
  template <class T>
  void add_controller(std::string name, std::string description, ParamSpecs specs) {
    registries_.controllers.add({std::move(name), std::move(description), std::move(specs),
                                 [](const ParamValues& p) { return std::make_unique<T>(p); }, origin_, optimized_});
  }
  /// Adds reference T, constructed as T(const ParamValues&).
  template <class T>
  void add_reference(std::string name, std::string description, ParamSpecs specs) {
    registries_.references.add({std::move(name), std::move(description), std::move(specs),
                                [](const ParamValues& p) { return std::make_unique<T>(p); }, origin_, optimized_});
  }
  /// Adds plant T, constructed as T(const ParamValues&); the actuator and sensor stages'
  /// parameters (u_min_v, noise_std_m, ...) are added to `specs` and wrap it.
  template <class T>
  void add_plant(std::string name, std::string description, ParamSpecs specs) {
    for (auto& s : actuator_specs()) specs.push_back(std::move(s));
    for (auto& s : sensor_specs()) specs.push_back(std::move(s));
    registries_.plants.add({std::move(name), std::move(description), std::move(specs),
                            [](const ParamValues& p) {
                              return std::make_unique<SampledPlant>(std::make_unique<T>(p), actuator_config(p),
                                                                    sensor_config(p));
                            },
                            origin_, optimized_});
  }

  /// The registries themselves, for entries with hand-written factories.
  Registries& registries() noexcept { return registries_; }
  const std::string& origin() const noexcept { return origin_; }
  const std::optional<bool>& optimized() const noexcept { return optimized_; }

 private:
  Registries& registries_;
  std::string origin_;
  std::optional<bool> optimized_;
};

}  // namespace ctrlbench

// Whether the file that expands CTRLBENCH_PLUGIN, the plugin's, is compiled with optimisation:
// read where the plugin includes this header, with the plugin's flags.
#ifdef __OPTIMIZE__
#define CTRLBENCH_PLUGIN_OPTIMIZED_ 1
#else
#define CTRLBENCH_PLUGIN_OPTIMIZED_ 0
#endif

/// The entry point of a plugin: `CTRLBENCH_PLUGIN(r) { r.add_controller<...>(...); }`.
/// Also exports the ABI version the plugin was built with, checked before registration, and
/// whether it was compiled with optimisation (__OPTIMIZE__), which a report marks beside its
/// timing: an unoptimised step() is not comparable with the optimised built-ins.
#define CTRLBENCH_PLUGIN(registrar)                                                          \
  extern "C" __attribute__((visibility("default"))) int ctrlbench_plugin_abi_version() {    \
    return ::ctrlbench::kPluginAbiVersion;                                                   \
  }                                                                                          \
  extern "C" __attribute__((visibility("default"))) int ctrlbench_plugin_optimized() {      \
    return CTRLBENCH_PLUGIN_OPTIMIZED_;                                                      \
  }                                                                                          \
  extern "C" __attribute__((visibility("default"))) void ctrlbench_plugin_register(         \
      ::ctrlbench::Registrar& registrar)
