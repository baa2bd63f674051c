#include "plants/builtin_plants.hpp"

#include <cmath>
#include <limits>

#include "plants/second_order_plant.hpp"

namespace ctrlbench {
namespace {

constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

// Specs every second-order plant shares: integrator, amplifier, disturbance, actuator, sensor.
ParamSpecs common_specs() {
  ParamSpecs s = {
      ParamSpec::choice("integrator", "auto", {"auto", "exact", "odeint_dopri5", "odeint_rosenbrock4"},
                        "exact ZOH discretisation, or Boost.Odeint over each period"),
      ParamSpec::number("amplifier_bandwidth_hz", 0.0, "Hz", Range::non_negative(),
                        "first-order amplifier bandwidth (0: ideal amplifier)"),
      ParamSpec::number("dist_const_m_s2", 0.0, "m/s^2", Range::any(), "constant disturbance F_d"),
      ParamSpec::number("dist_step_m_s2", 0.0, "m/s^2", Range::any(), "step disturbance added at dist_step_time_s"),
      ParamSpec::number("dist_step_time_s", 0.0, "s", Range::non_negative(), "instant of the step disturbance"),
      ParamSpec::number("dist_sine_m_s2", 0.0, "m/s^2", Range::any(), "amplitude of a sine disturbance"),
      ParamSpec::number("dist_sine_hz", 0.0, "Hz", Range::non_negative(), "frequency of the sine disturbance"),
      ParamSpec::number("dist_sine_phase_rad", 0.0, "rad", Range::any(), "phase of the sine disturbance"),
  };
  for (auto& a : actuator_specs()) s.push_back(std::move(a));
  for (auto& b : sensor_specs()) s.push_back(std::move(b));
  return s;
}

SecondOrderPlantConfig common_config(const ParamValues& p) {
  SecondOrderPlantConfig c;
  c.integrator = p.choice("integrator");
  c.amplifier_bandwidth_hz = p.number("amplifier_bandwidth_hz");
  c.disturbance = {p.number("dist_const_m_s2"), p.number("dist_step_m_s2"),
                   p.number("dist_step_time_s"), p.number("dist_sine_m_s2"),
                   p.number("dist_sine_hz"), p.number("dist_sine_phase_rad")};
  return c;
}

std::unique_ptr<SampledPlant> assemble(const SecondOrderPlantConfig& c, const ParamValues& p) {
  return std::make_unique<SampledPlant>(std::make_unique<SecondOrderPlant>(c),
                                        actuator_config(p), sensor_config(p));
}

ParamSpecs linear2_specs() {
  ParamSpecs s = {
      ParamSpec::number("a1", 1.2315e4, "1/s", Range::non_negative(),
                        "damping coefficient 2*xi*wn"),
      ParamSpec::number("a0", 1.2225e6, "1/s^2", Range::positive(), "stiffness coefficient wn^2"),
      ParamSpec::number("b", table1::k * 1.2225e6, "m/(V s^2)", Range::any(),
                        "input gain k*wn^2"),
      ParamSpec::number("xi", kUnset, "", Range::non_negative(),
                        "damping ratio; with wn and k, instead of a1, a0, b"),
      ParamSpec::number("wn", kUnset, "rad/s", Range::positive(), "natural frequency (with xi, k)"),
      ParamSpec::number("k", kUnset, "m/V", Range::positive(), "static gain (with xi, wn)"),
  };
  for (auto& c : common_specs()) s.push_back(std::move(c));
  return s;
}

std::unique_ptr<SampledPlant> make_linear2(const ParamValues& p) {
  SecondOrderPlantConfig c = common_config(p);
  const bool physical = p.given("xi") || p.given("wn") || p.given("k");
  if (physical) {
    for (const char* name : {"xi", "wn", "k"}) {
      if (!p.given(name)) {
        throw ConfigError(std::string("linear2.") + name +
                          " is missing: give xi, wn and k together, or a1, a0 and b");
      }
    }
    for (const char* name : {"a1", "a0", "b"}) {
      if (p.given(name)) {
        throw ConfigError(std::string("linear2.") + name +
                          " cannot be combined with xi, wn, k: give one form");
      }
    }
    const double wn = p.number("wn");
    c.a1 = 2 * p.number("xi") * wn;
    c.a0 = wn * wn;
    c.b = p.number("k") * wn * wn;
  } else {
    c.a1 = p.number("a1");
    c.a0 = p.number("a0");
    c.b = p.number("b");
  }
  return assemble(c, p);
}

ParamSpecs pea_specs() {
  ParamSpecs s = {
      ParamSpec::number("a1", 1.2315e4, "1/s", Range::non_negative(),
                        "2*xi*wn of eq. (30); li2014 reads Table 1's xi as this coefficient"),
      ParamSpec::number("a0", 1.2225e6, "1/s^2", Range::positive(),
                        "wn^2 of eq. (30); li2014 reads Table 1's wn as this coefficient"),
      ParamSpec::number("k", table1::k, "m/V", Range::positive(), "piezo gain K of eq. (30)"),
      ParamSpec::number("alpha", table1::alpha, "", Range::positive(), "Bouc-Wen alpha, eq. (31)"),
      ParamSpec::number("beta", table1::beta, "1/V", Range::positive(), "Bouc-Wen beta, eq. (31)"),
      ParamSpec::number("gamma", table1::gamma, "1/V", Range::any(),
                        "Bouc-Wen gamma, eq. (31); |gamma| <= beta"),
      ParamSpec::number("d", table1::k, "m/V", Range::positive(),
                        "piezoelectric coefficient d of eq. (31); not in Table 1, taken = k"),
      ParamSpec::number("n", 1.0, "", Range::at_least(1.0),
                        "Bouc-Wen order; n = 1 has a closed form, others use Odeint in q"),
  };
  for (auto& c : common_specs()) s.push_back(std::move(c));
  return s;
}

std::unique_ptr<SampledPlant> make_pea(const ParamValues& p) {
  SecondOrderPlantConfig c = common_config(p);
  c.a1 = p.number("a1");
  c.a0 = p.number("a0");
  c.b = p.number("k") * c.a0;  // ωn²·K·u, eq. (30)
  c.h_gain = c.a0;             // −ωn²·h, eq. (30)
  c.hysteresis = BoucWenParams{p.number("alpha"), p.number("beta"), p.number("gamma"),
                               p.number("d"), p.number("n")};
  return assemble(c, p);
}

}  // namespace

void register_builtin_plants(PlantRegistry& registry) {
  registry.add({"linear2", "second-order linear plant of eq. (3) with optional disturbance",
                linear2_specs(), make_linear2});
  registry.add({"pea_bouc_wen", "piezoelectric actuator with Bouc-Wen hysteresis, eq. (30)-(31)",
                pea_specs(), make_pea});
  registry.add_preset("pea_bouc_wen", "li2014",
                      "Table 1 read as coefficients: 2*xi*wn = 1.2315e4 1/s, wn^2 = 1.2225e6 1/s^2 "
                      "(the default)",
                      {{"a1", 1.2315e4}, {"a0", 1.2225e6}});
  registry.add_preset("pea_bouc_wen", "li2014_literal",
                      "Table 1 read literally: xi = 1.2315e4, wn = 1.2225e6 rad/s (stiff: poles "
                      "-49.6 and -3.0e10 1/s)",
                      {{"a1", 2 * table1::xi * table1::wn}, {"a0", table1::wn * table1::wn}});
}

}  // namespace ctrlbench
