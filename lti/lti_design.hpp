#pragma once
/// @file
/// From an lti entry's form and domain to the discrete system a loop of period Ts runs, and
/// what the report says of it: discrete poles and zeros, stability, DC gain, order.

#include <complex>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "lti/lti_model.hpp"
#include "lti/realization.hpp"

namespace ctrlbench::lti {

enum class Method { zoh, foh, tustin, matched };

/// How the form is read in time: continuous (discretized at the loop's period by `method`,
/// tustin prewarped at `prewarp_hz` where > 0) or discrete at period `dt_s`.
struct Domain {
  bool continuous = true;
  Method method = Method::zoh;
  double prewarp_hz = 0.0;  ///< 0: none
  double dt_s = 0.0;        ///< a discrete form's period; 0: not given
};

/// "zoh" → Method::zoh, ...; throws std::logic_error for another name (the caller's choices).
Method method_named(std::string_view name);
const char* method_name(Method m);

struct Design {
  StateSpace discrete;             ///< as discretized (or given), before the realization
  Realization realization;         ///< what the loop runs
  std::vector<std::complex<double>> poles;
  std::vector<std::vector<std::complex<double>>> zeros;  ///< per input
  std::vector<double> dc_gain;     ///< per input, H(z = 1); infinite where a pole is at 1
  double pole_radius = 0.0;        ///< the largest |p|
  std::string stability;           ///< "stable" (all |p| < 1), "marginal" (on the circle) or "unstable"
  std::vector<std::string> warnings;
};

/// The discrete design of `form` under `domain` at the loop period `Ts`. Throws ConfigError
/// naming `owner`'s field for a discrete dt other than Ts, a prewarp at or above the Nyquist
/// frequency 1/(2·Ts), a prewarp with a method other than tustin, matched on more than one
/// input.
Design design(const Form& form, const Domain& domain, double Ts, std::string_view owner);

/// The report's record of a design: realization, order, inputs, poles, zeros, DC gain,
/// stability, warnings. `input_names` name the inputs ("e"; "r", "y").
nlohmann::json design_record(const Design& d, const std::vector<std::string>& input_names);

}  // namespace ctrlbench::lti
