#pragma once
/// @file
/// The controller interface. Lifecycle as in ros2_control: reset() configures (may allocate,
/// validate, throw), step() runs in the loop (real-time safe: no allocation, no throw, no I/O).

#include <span>
#include <string>
#include <vector>

#include "framework/nominal_model.hpp"
#include "framework/sample.hpp"

namespace ctrlbench {

class Controller {
 public:
  virtual ~Controller() = default;

  /// Prepares a run at period `Ts` (s) against the nominal model; clears all state.
  virtual void reset(const NominalModel& model, double Ts) = 0;
  /// The command u (V) for the sample at step k, held for one period (zero-order hold).
  virtual double step(const Sample& s) noexcept = 0;

  /// Names of internal signals for plots (s, sigma, F̂, ...), fixed after reset().
  virtual std::vector<std::string> probe_names() const { return {}; }
  /// Their current values, in probe_names() order; `out` has probe_names().size() entries.
  virtual void probes(std::span<double> out) const noexcept { (void)out; }
};

}  // namespace ctrlbench
