#include "lti/lti_design.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "core/config_error.hpp"
#include "lti/conversions.hpp"
#include "lti/discretize.hpp"
#include "lti/frequency_response.hpp"

namespace ctrlbench::lti {
namespace {

// A pole this close to the unit circle is on it: an integrator's 1, discretized or given.
constexpr double kOnCircle = 1e-9;

StateSpace discretized(const Form& form, const Domain& domain, double Ts, const std::string& who) {
  if (!domain.continuous) {
    if (domain.dt_s <= 0.0) throw ConfigError(who + ".dt: missing; a discrete (domain z) design names its period in s");
    if (std::abs(domain.dt_s - Ts) > 1e-9 * Ts) {
      throw ConfigError(who + ".dt = " + format_value(domain.dt_s) + " s is not the loop's period " + format_value(Ts) +
                        " s: a discrete design runs only at the period it was made for");
    }
    return to_state_space(form);
  }
  if (domain.prewarp_hz > 0.0) {
    if (domain.method != Method::tustin) {
      throw ConfigError(who + ".prewarp_hz = " + format_value(domain.prewarp_hz) + " Hz applies to method tustin, not " +
                        method_name(domain.method));
    }
    const double nyquist = 0.5 / Ts;
    if (domain.prewarp_hz >= nyquist) {
      throw ConfigError(who + ".prewarp_hz = " + format_value(domain.prewarp_hz) +
                        " Hz is at or above the Nyquist frequency " + format_value(nyquist) +
                        " Hz (half the loop's rate)");
    }
  }
  const StateSpace ss = to_state_space(form);
  switch (domain.method) {
    case Method::zoh: return c2d_zoh(ss, Ts);
    case Method::foh: return c2d_foh(ss, Ts);
    case Method::tustin: {
      std::vector<StateSpace> parts = sections_of(form);
      for (StateSpace& p : parts) p = c2d_tustin(p, Ts, 2.0 * std::numbers::pi * domain.prewarp_hz);
      return in_series(parts);
    }
    case Method::matched:
      if (ss.inputs() != 1) throw ConfigError(who + ".method = matched: for one input only, not " + std::to_string(ss.inputs()));
      return to_state_space(c2d_matched(to_zpk(form), Ts));
  }
  throw std::logic_error("lti: unknown method");
}

void judge_stability(Design& d) {
  for (const auto& p : d.poles) d.pole_radius = std::max(d.pole_radius, std::abs(p));
  if (d.pole_radius < 1.0 - kOnCircle) {
    d.stability = "stable";
  } else if (d.pole_radius <= 1.0 + kOnCircle) {
    d.stability = "marginal";
    d.warnings.push_back("a pole on the unit circle (|p| = " + format_value(d.pole_radius) +
                         ": an integrator or an undamped mode); the loop must stabilise it");
  } else {
    d.stability = "unstable";
    d.warnings.push_back("a pole outside the unit circle (|p| = " + format_value(d.pole_radius) +
                         "): the controller alone is unstable");
  }
}

nlohmann::json complex_list(const std::vector<std::complex<double>>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& z : v) out.push_back(z.imag() == 0.0 ? nlohmann::json(z.real()) : nlohmann::json{z.real(), z.imag()});
  return out;
}

}  // namespace

Method method_named(std::string_view name) {
  for (Method m : {Method::zoh, Method::foh, Method::tustin, Method::matched}) {
    if (name == method_name(m)) return m;
  }
  throw std::logic_error("lti: unknown method " + std::string(name));
}

const char* method_name(Method m) {
  switch (m) {
    case Method::zoh: return "zoh";
    case Method::foh: return "foh";
    case Method::tustin: return "tustin";
    case Method::matched: return "matched";
  }
  return "?";
}

Design design(const Form& form, const Domain& domain, double Ts, std::string_view owner) {
  const std::string who(owner);
  Design d;
  d.discrete = discretized(form, domain, Ts, who);
  d.realization = realize(d.discrete);
  const StateSpace& r = d.realization.ss;
  for (int input = 0; input < r.inputs(); ++input) {
    d.zeros.push_back(transmission_zeros(r, input));
  }
  if (r.order() > 0) {
    const Eigen::VectorXcd p = Eigen::EigenSolver<Eigen::MatrixXd>(r.a, false).eigenvalues();
    d.poles.assign(p.data(), p.data() + p.size());
  }
  judge_stability(d);
  const bool integrates = std::any_of(d.poles.begin(), d.poles.end(),
                                      [](const auto& p) { return std::abs(p - 1.0) <= kOnCircle; });
  for (int input = 0; input < r.inputs(); ++input) {
    d.dc_gain.push_back(integrates ? std::numeric_limits<double>::infinity() : evaluate(r, 1.0, input).real());
  }
  return d;
}

nlohmann::json design_record(const Design& d, const std::vector<std::string>& input_names) {
  nlohmann::json zeros = nlohmann::json::object(), dc = nlohmann::json::object();
  for (std::size_t i = 0; i < d.zeros.size() && i < input_names.size(); ++i) {
    zeros[input_names[i]] = complex_list(d.zeros[i]);
    // JSON has no infinity: an integrator's DC gain is said in words.
    dc[input_names[i]] = std::isfinite(d.dc_gain[i]) ? nlohmann::json(d.dc_gain[i]) : nlohmann::json("infinite (a pole at z = 1)");
  }
  return {{"realization", "real Schur form"},
          {"order", d.realization.ss.order()},
          {"poles", complex_list(d.poles)},
          {"zeros", zeros},
          {"dc_gain", dc},
          {"pole_radius", d.pole_radius},
          {"stability", d.stability},
          {"warnings", d.warnings}};
}

}  // namespace ctrlbench::lti
