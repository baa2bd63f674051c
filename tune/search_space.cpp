#include "tune/search_space.hpp"

#include <algorithm>
#include <cmath>

namespace ctrlbench::tune {

SearchSpace::SearchSpace(std::vector<Axis> axes) : axes_(std::move(axes)) {}

double SearchSpace::value(std::size_t i, double z) const noexcept {
  const Axis& a = axes_[i];
  z = std::clamp(z, 0.0, 1.0);
  const double v = a.scale == TuneScale::log ? std::exp(std::log(a.min) + z * (std::log(a.max) - std::log(a.min)))
                                             : a.min + z * (a.max - a.min);
  return std::clamp(v, a.min, a.max);
}

double SearchSpace::coordinate(std::size_t i, double value) const noexcept {
  const Axis& a = axes_[i];
  const double v = std::clamp(value, a.min, a.max);
  const double z = a.scale == TuneScale::log ? (std::log(v) - std::log(a.min)) / (std::log(a.max) - std::log(a.min))
                                             : (v - a.min) / (a.max - a.min);
  return std::clamp(z, 0.0, 1.0);
}

nlohmann::json SearchSpace::params(const std::vector<double>& z) const {
  nlohmann::json p = nlohmann::json::object();
  for (std::size_t i = 0; i < axes_.size(); ++i) p[axes_[i].name] = value(i, z[i]);
  return p;
}

}  // namespace ctrlbench::tune
