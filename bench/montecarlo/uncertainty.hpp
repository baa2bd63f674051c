#pragma once
/// @file
/// Plant uncertainty of a suite (`"uncertainty"`): how many Monte Carlo samples each case
/// runs, and how each drawn plant parameter is distributed. Sample i of every case draws the
/// same plant (common random numbers across controllers): each parameter's value comes from
/// its own stream keyed by (uncertainty seed, sample index, parameter name), the sensor noise
/// from another keyed by (uncertainty seed, sample index, case seed). Boost.Random's
/// distributions, whose output, unlike std::normal_distribution's, is the same with every
/// standard library.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/params.hpp"
#include "results/monte_carlo.hpp"

namespace ctrlbench {

/// The most samples a case may have: the report keeps every sample's metrics, and its reader
/// takes no more.
inline constexpr long long kMaxSamples = static_cast<long long>(report::kMaxSamplesPerRun);
/// The most sample runs (cases × samples) a suite may have: bounds the report's size
/// (some 30 metrics of ~20 bytes each a sample run: ~300 MB at the bound).
inline constexpr long long kMaxSampleRuns = 500000;

/// How one parameter is drawn.
struct ParamDraw {
  enum class Form { normal, normal_rel, uniform, uniform_rel };
  std::string name;
  Form form = Form::normal;
  double a = 0, b = 0;  ///< normal: σ (a); uniform: [a, b]; *_rel: relative to the nominal
};

struct Uncertainty {
  std::size_t samples = 1;
  std::uint64_t seed = 0;
  std::vector<ParamDraw> plant;  ///< in name order
};

/// Parses `"uncertainty"` (samples, seed, plant) against the plants' declared parameters,
/// `specs[i]` those of the suite's plant i, `nominal[i]` its resolved parameters. Every drawn
/// name must be a declared numeric parameter of every plant; a uniform interval must lie inside
/// the declared range, a relative form needs a finite non-zero nominal. Throws ConfigError
/// naming the key, the value and the bound (without the source, which the caller adds).
Uncertainty parse_uncertainty(const nlohmann::json& j, const std::vector<const ParamSpecs*>& specs,
                              const std::vector<nlohmann::json>& nominal);

/// The value of each drawn parameter for sample `index`, given the plant's resolved nominal
/// parameters and declared specs (normal forms truncated to the declared range by rejection).
/// Throws ConfigError naming the parameter if a truncated normal keeps falling outside.
std::vector<std::pair<std::string, double>> draw_plant(const Uncertainty& u, const ParamSpecs& specs,
                                                       const nlohmann::json& nominal, std::size_t index);

/// The seed of sample `index`'s sensor noise in the case of seed `case_seed`.
std::uint64_t noise_seed(const Uncertainty& u, std::uint64_t case_seed, std::size_t index);

}  // namespace ctrlbench
