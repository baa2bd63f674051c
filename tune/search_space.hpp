#pragma once
/// @file
/// The space the optimizer searches: one coordinate z ∈ [0, 1] per tuned parameter, linear in
/// the value or in its logarithm. Every coordinate spans the same unit interval, so one
/// initial step and one tolerance mean the same for a gain of 1e3…1e8 and a ratio of 0…1.

#include <vector>

#include <nlohmann/json.hpp>

#include "tune/tuning_block.hpp"

namespace ctrlbench::tune {

class SearchSpace {
 public:
  explicit SearchSpace(std::vector<Axis> axes);
  std::size_t size() const noexcept { return axes_.size(); }
  const std::vector<Axis>& axes() const noexcept { return axes_; }
  /// The value at coordinate z (clamped into [0, 1]), inside [min, max] despite rounding.
  double value(std::size_t i, double z) const noexcept;
  /// The coordinate of `value`, clamped into [0, 1] (a start outside the range starts at
  /// its nearer end).
  double coordinate(std::size_t i, double value) const noexcept;
  /// {name: value} for every axis.
  nlohmann::json params(const std::vector<double>& z) const;

 private:
  std::vector<Axis> axes_;
};

}  // namespace ctrlbench::tune
