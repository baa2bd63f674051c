// The lti controller: its refusals, the record a run's report keeps, its anti-windup, and the
// built-in pid written as its discrete transfer function.
#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "controller_fixtures.hpp"
#include "controllers/lti_controller.hpp"
#include "controllers/pid.hpp"

namespace ctrlbench {
namespace {

using ::testing::HasSubstr;

std::unique_ptr<Controller> make(const nlohmann::json& params) {
  return testing::registries().controllers.create("lti", params);
}

// The message of building `params` and resetting at `Ts` with `model`, or "(accepted)".
std::string refusal(const nlohmann::json& params, double Ts = 1e-4, NominalModel model = {}) {
  try {
    make(params)->reset(model, Ts);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

const nlohmann::json kPi = {{"num", {2.0, 300.0}}, {"den", {1.0, 0.0}}};  // 2 + 300/s

TEST(LtiController, DiscreteDtMustBeTheLoopsPeriod) {
  const nlohmann::json z = {{"num", {1.0}}, {"den", {1.0, -0.5}}, {"domain", "z"}, {"dt", 2e-4}};
  EXPECT_EQ(refusal(z, 1e-4),
            "lti.dt = 0.0002 s is not the loop's period 0.0001 s: a discrete design runs only at the period it was made for");
  EXPECT_EQ(refusal(z, 2e-4), "(accepted)");
  EXPECT_EQ(refusal({{"num", {1.0}}, {"den", {1.0, -0.5}}, {"domain", "z"}}),
            "lti.dt: missing; a discrete (domain z) design names its period in s");
  EXPECT_EQ(refusal({{"num", {1.0}}, {"den", {1.0, 1.0}}, {"dt", 1e-4}}),
            "lti.dt = 0.0001 s applies to domain z; a continuous design takes the loop's period");
  EXPECT_EQ(refusal({{"num", {1.0}}, {"den", {1.0, -0.5}}, {"domain", "z"}, {"dt", 1e-4}, {"method", "foh"}}),
            "lti.method = foh applies to domain s only");
}

TEST(LtiController, PrewarpAtOrAboveNyquistIsRefused) {
  nlohmann::json p = kPi;
  p["method"] = "tustin";
  p["prewarp_hz"] = 5000.0;  // the Nyquist frequency at 1e-4 s
  EXPECT_EQ(refusal(p, 1e-4), "lti.prewarp_hz = 5000 Hz is at or above the Nyquist frequency 5000 Hz (half the loop's rate)");
  p["prewarp_hz"] = 4999.0;
  EXPECT_EQ(refusal(p, 1e-4), "(accepted)");
  p["method"] = "zoh";
  EXPECT_EQ(refusal(p), "lti.prewarp_hz = 4999 Hz applies to method tustin, not zoh");
}

TEST(LtiController, CombinationsAreRefusedByName) {
  nlohmann::json p = kPi;
  p["input"] = "two_dof";
  EXPECT_EQ(refusal(p), "lti: 2 inputs need the A/B/C/D form, got num/den");
  p = kPi;
  p["anti_windup"] = "back_calculation";
  EXPECT_EQ(refusal(p), "lti.anti_windup_gain: missing; anti_windup = back_calculation needs it");
  p = kPi;
  p["anti_windup_gain"] = 1.0;
  EXPECT_EQ(refusal(p), "lti.anti_windup_gain applies to anti_windup = back_calculation, not conditioned");
  p = kPi;
  p["u_min_v"] = 1.0;
  p["u_max_v"] = 1.0;
  EXPECT_EQ(refusal(p), "lti.u_min_v = 1 V is not below lti.u_max_v = 1 V");
  // Conditioning needs a feed-through, where the output is clipped at all.
  const nlohmann::json lag = {{"num", {100.0}}, {"den", {1.0, 10.0}}};
  EXPECT_EQ(refusal(lag), "(accepted)");
  EXPECT_THAT(refusal(lag, 1e-4, {0, 0, 1, -1, 1}),
              HasSubstr("lti.anti_windup = conditioned needs a feed-through D of the error other than 0"));
  nlohmann::json p_bc = lag;
  p_bc["anti_windup"] = "back_calculation";
  p_bc["anti_windup_gain"] = 1e6;  // A − L·C far outside the unit circle
  EXPECT_THAT(refusal(p_bc, 1e-4, {0, 0, 1, -1, 1}), HasSubstr("lti.anti_windup: while clipped the states evolve with |p| = "));
  p_bc["anti_windup_gain"] = 0.01;
  EXPECT_EQ(refusal(p_bc, 1e-4, {0, 0, 1, -1, 1}), "(accepted)");
}

TEST(LtiController, RecordsPolesZerosStabilityDcGainAndOrder) {
  auto pi = make(kPi);
  pi->reset({}, 1e-3);
  const nlohmann::json r = dynamic_cast<const RecordsConfiguration&>(*pi).configuration_record();
  EXPECT_EQ(r.at("order"), 1);
  EXPECT_EQ(r.at("stability"), "marginal");
  ASSERT_EQ(r.at("warnings").size(), 1u);
  EXPECT_THAT(r.at("warnings")[0].get<std::string>(), HasSubstr("a pole on the unit circle"));
  EXPECT_EQ(r.at("dc_gain").at("e"), "infinite (a pole at z = 1)");
  EXPECT_NEAR(r.at("poles")[0].get<double>(), 1.0, 1e-12);
  // zoh of 2 + 300/s: (2z − 2 + 0.3)/(z − 1), its zero at 0.85.
  EXPECT_NEAR(r.at("zeros").at("e")[0].get<double>(), 0.85, 1e-12);
  EXPECT_EQ(r.at("method"), "zoh");

  auto lag = make({{"zeros", nlohmann::json::array()}, {"poles", {{-100.0, 200.0}, {-100.0, -200.0}}}, {"gain", 5e4}});
  lag->reset({}, 1e-4);
  const nlohmann::json l = dynamic_cast<const RecordsConfiguration&>(*lag).configuration_record();
  EXPECT_EQ(l.at("stability"), "stable");
  EXPECT_TRUE(l.at("warnings").empty());
  EXPECT_NEAR(l.at("dc_gain").at("e").get<double>(), 5e4 / 5e4, 1e-12);  // k/|p|² = 1
  EXPECT_EQ(l.at("order"), 2);
  ASSERT_EQ(l.at("poles").size(), 2u);
  EXPECT_NEAR(std::hypot(l.at("poles")[0][0].get<double>(), l.at("poles")[0][1].get<double>()), std::exp(-100 * 1e-4), 1e-12);
}

// Open loop against a constant error far beyond the limits: without anti-windup the integral
// grows without bound; conditioned, the states stop where the output is the limit.
TEST(LtiController, ConditionedAntiWindupHoldsTheStatesAtTheLimit) {
  const NominalModel limited{0, 0, 1, -1.0, 1.0};
  for (const char* mode : {"conditioned", "none"}) {
    nlohmann::json p = kPi;
    p["anti_windup"] = mode;
    auto c = make(p);
    c->reset(limited, 1e-3);
    std::vector<double> probe(1);
    Sample s;
    s.r = 10.0;  // e = 10: u = 20 + integral, clipped to 1
    for (int k = 0; k < 1000; ++k) ASSERT_EQ(c->step(s), 1.0);
    c->probes(probe);
    if (std::string(mode) == "none") {
      EXPECT_GT(probe[0], 2000.0);  // 20 + 300·10·1 s
    } else {
      EXPECT_LT(probe[0], 25.0);  // the state held where it gives u = 1 (plus this sample's 2·e)
    }
    // And back: with conditioning, the output leaves the limit as soon as the error turns.
    s.r = -10.0;
    const double u_back = c->step(s);
    EXPECT_EQ(u_back, std::string(mode) == "conditioned" ? -1.0 : 1.0);
  }
}

// pid's discrete transfer function (controllers/pid.hpp), over the common denominator
// (z − 1)·((Tf + Ts)·z − Tf), as a domain z design: the same u as pid on a run that never
// clips and starts at rest (pid's first sample skips the derivative's kick; e[0] = 0 here).
TEST(LtiController, PidsDiscreteTransferFunctionGivesPidsOutput) {
  const double Ts = 1e-8;
  const PidParams p;
  const double tf = 1.0 / (2.0 * std::numbers::pi * p.derivative_filter_hz), al = tf + Ts, kits = p.ki * Ts;
  const nlohmann::json num = {p.kp * al + kits * al + p.kd, -p.kp * (tf + al) - kits * tf - 2.0 * p.kd, p.kp * tf + p.kd};
  const nlohmann::json den = {al, -(al + tf), tf};
  const auto pid = testing::run_loop("pid", nullptr, "li2014", nullptr, "sine_100hz", nullptr, Ts, 2e-4);
  const auto lti = testing::run_loop("lti", {{"num", num}, {"den", den}, {"domain", "z"}, {"dt", Ts}}, "li2014",
                                     nullptr, "sine_100hz", nullptr, Ts, 2e-4);
  ASSERT_EQ(pid.trace.u.size(), lti.trace.u.size());
  ASSERT_GT(pid.trace.u.size(), 10000u);
  double scale = 0.0, worst = 0.0;
  for (double u : pid.trace.u) scale = std::max(scale, std::abs(u));
  for (std::size_t k = 0; k < pid.trace.u.size(); ++k) worst = std::max(worst, std::abs(lti.trace.u[k] - pid.trace.u[k]));
  EXPECT_GT(scale, 1.0);  // a run that moves
  EXPECT_LT(worst / scale, 1e-9);
  std::printf("lti as pid's transfer function: max |u_lti - u_pid| / max |u| = %.3g over %zu steps\n", worst / scale,
              pid.trace.u.size());
}

// Every mode the generic determinism test cannot set alone: a reset clears every state.
TEST(LtiController, ResetClearsTheStatesInEveryMode) {
  const nlohmann::json ss = {{"A", {{0.9, 0.1}, {0.0, 0.5}}}, {"B", {{1.0, -1.0}, {0.5, -0.2}}},
                             {"C", {{1.0, 2.0}}}, {"D", {{2.0, -0.3}}}, {"domain", "z"}, {"dt", 1e-3},
                             {"input", "two_dof"}};
  nlohmann::json bc = kPi;
  bc["anti_windup"] = "back_calculation";
  bc["anti_windup_gain"] = 0.1;
  for (const nlohmann::json& p : {ss, bc}) {
    auto c = make(p);
    const NominalModel limited{0, 0, 1, -1.0, 1.0};
    std::vector<double> first, second;
    for (std::vector<double>* out : {&first, &second}) {
      c->reset(limited, 1e-3);
      for (int k = 0; k < 200; ++k) {
        Sample s;
        s.r = std::sin(0.05 * k);
        s.y = 0.3 * std::cos(0.07 * k);
        out->push_back(c->step(s));
      }
    }
    EXPECT_EQ(first, second) << p.dump();
    EXPECT_NE(first.back(), 0.0);
  }
}

}  // namespace
}  // namespace ctrlbench
