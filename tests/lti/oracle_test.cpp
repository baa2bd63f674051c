// Independent oracles for the discretization: ctrlbench's discrete systems against
// scipy.signal.cont2discrete (zoh, foh, bilinear) and Octave's c2d (prewarp, matched), as
// frequency responses on a grid (realizations differ, responses must not), to 1e-10 relative.
// Skipped, loudly, where SciPy or Octave's control package is missing (scripts/setup.sh
// --test-tools installs them).
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "../common/lti_oracle.hpp"
#include "lti/conversions.hpp"
#include "lti/frequency_response.hpp"
#include "lti/lti_design.hpp"
#include "lti/lti_form.hpp"

namespace ctrlbench::lti {
namespace {

using testing::OracleSystem;

std::vector<std::complex<double>> ours(const OracleSystem& s, Method m, double prewarp_hz = 0.0) {
  const Design d = design(read_form(s.form, "lti"), Domain{true, m, prewarp_hz, 0.0}, s.dt, "lti");
  return discrete_response(d.realization.ss, s.dt, testing::oracle_grid(s));
}

// The largest relative error over the grid's points where the response is at least
// `floor` of its peak. Below that (a 4th-order low-pass near Nyquist, 1e-11 of its DC gain)
// a state space's response is a difference of nearly equal terms, and its relative error
// measures that cancellation, not the method: printed, not held to 1e-10 (docs/lti.md).
double max_relative(const std::vector<std::complex<double>>& got, const nlohmann::json& want, double floor = 1e-6) {
  double peak = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < got.size(); ++i) peak = std::max(peak, std::hypot(want.at("re")[i].get<double>(), want.at("im")[i].get<double>()));
  for (std::size_t i = 0; i < got.size(); ++i) {
    const std::complex<double> w(want.at("re")[i].get<double>(), want.at("im")[i].get<double>());
    if (std::abs(w) >= floor * peak) worst = std::max(worst, std::abs(got[i] - w) / std::abs(w));
  }
  return worst;
}

// Tustin is a substitution, s = (2/T)·(z − 1)/(z + 1): its exact response is the continuous
// system's, evaluated in zeros-poles-gain form, at those s.
double tustin_exact_error(const OracleSystem& s) {
  const Zpk c = to_zpk(read_form(s.form, "lti"));
  const auto got = ours(s, Method::tustin);
  const auto hz = testing::oracle_grid(s);
  double worst = 0.0;
  for (std::size_t i = 0; i < hz.size(); ++i) {
    const std::complex<double> z = std::polar(1.0, 2.0 * std::numbers::pi * hz[i] * s.dt);
    const std::complex<double> exact = evaluate(c, 2.0 / s.dt * (z - 1.0) / (z + 1.0));
    worst = std::max(worst, std::abs(got[i] - exact) / std::abs(exact));
  }
  return worst;
}

TEST(LtiOracle, DiscretizationAgreesWithScipyCont2discrete) {
  const auto python = testing::python_with_scipy();
  if (!python) GTEST_SKIP() << "SciPy is not installed (apt-get install python3-scipy python3-numpy): no oracle";
  const std::vector<std::pair<Method, const char*>> methods = {
      {Method::zoh, "zoh"}, {Method::foh, "foh"}, {Method::tustin, "bilinear"}};
  nlohmann::json spec = {{"c2d", nlohmann::json::array()}};
  for (const OracleSystem& s : testing::oracle_systems()) {
    for (const auto& [m, scipy_name] : methods) {
      spec["c2d"].push_back({{"system", s.form}, {"dt", s.dt}, {"method", scipy_name}, {"hz", testing::oracle_grid(s)}});
    }
  }
  const nlohmann::json result = testing::run_scipy(*python, spec);
  std::size_t i = 0;
  for (const OracleSystem& s : testing::oracle_systems()) {
    for (const auto& [m, scipy_name] : methods) {
      const auto got = ours(s, m);
      const double err = max_relative(got, result.at("c2d")[i]);
      std::printf("scipy cont2discrete %-15s %-8s max relative error %.2e (whole grid %.2e)", s.name.c_str(), scipy_name,
                  err, max_relative(got, result.at("c2d")[i], 0.0));
      ++i;
      if (m == Method::tustin) std::printf("  (ours against the substitution itself %.2e)", tustin_exact_error(s));
      std::printf("\n");
      EXPECT_LT(err, 1e-10) << s.name << " " << scipy_name;
    }
  }
}

// Octave takes zeros, poles and gain: each system in that form, as ctrlbench reads it.
nlohmann::json zpk_for_octave(const OracleSystem& s) {
  const Zpk z = to_zpk(read_form(s.form, "lti"));
  nlohmann::json zeros = nlohmann::json::array(), poles = nlohmann::json::array();
  for (const auto& v : z.zeros) zeros.push_back({v.real(), v.imag()});
  for (const auto& v : z.poles) poles.push_back({v.real(), v.imag()});
  return {{"zeros", zeros}, {"poles", poles}, {"gain", z.gain}};
}

TEST(LtiOracle, PrewarpAndMatchedAgreeWithOctavesC2d) {
  if (!testing::have_octave_control()) {
    GTEST_SKIP() << "Octave's control package is not installed (apt-get install octave octave-control): no oracle";
  }
  nlohmann::json spec = {{"c2d", nlohmann::json::array()}};
  std::vector<std::pair<const OracleSystem*, std::string>> cases;
  const auto systems = testing::oracle_systems();
  for (const OracleSystem& s : systems) {
    // Prewarped at a fifth of Nyquist, or at the system's first resonance.
    const double warp = s.resonances_hz.empty() ? 0.1 / s.dt : s.resonances_hz[0];
    for (const char* method : {"prewarp", "matched"}) {
      nlohmann::json item = zpk_for_octave(s);
      item.update({{"dt", s.dt}, {"method", method}, {"prewarp_hz", warp}, {"hz", testing::oracle_grid(s)}});
      spec["c2d"].push_back(item);
      cases.emplace_back(&s, method);
    }
  }
  const nlohmann::json result = testing::run_octave(spec);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const OracleSystem& s = *cases[i].first;
    const bool prewarp = cases[i].second == "prewarp";
    const double warp = spec["c2d"][i]["prewarp_hz"].get<double>();
    const auto got = prewarp ? ours(s, Method::tustin, warp) : ours(s, Method::matched);
    const double err = max_relative(got, result.at("c2d")[i]);
    std::printf("octave c2d %-15s %-8s max relative error %.2e (whole grid %.2e)\n", s.name.c_str(),
                cases[i].second.c_str(), err, max_relative(got, result.at("c2d")[i], 0.0));
    EXPECT_LT(err, 1e-10) << s.name << " " << cases[i].second;
  }
}

}  // namespace
}  // namespace ctrlbench::lti
