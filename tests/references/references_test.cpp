// References: analytic derivatives against finite differences, and the paper's presets.
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "references/approach.hpp"
#include "references/builtin_references.hpp"
#include "references/waveforms.hpp"

namespace ctrlbench {
namespace {

const ReferenceRegistry& refs() {
  static const ReferenceRegistry r = [] {
    ReferenceRegistry reg("reference");
    register_builtin_references(reg);
    return reg;
  }();
  return r;
}

// Central differences of r and ṙ with step h, compared at t against ṙ and r̈.
void expect_derivatives(const Reference& ref, double t, double h, double rel) {
  const RefPoint p = ref.at(t);
  const double rdot_fd = (ref.at(t + h).r - ref.at(t - h).r) / (2 * h);
  const double rddot_fd = (ref.at(t + h).rdot - ref.at(t - h).rdot) / (2 * h);
  const double scale_v = std::max(std::abs(p.rdot), std::abs(rdot_fd)) + 1e-30;
  EXPECT_NEAR(p.rdot, rdot_fd, rel * scale_v + 1e-15) << "t = " << t;
  EXPECT_NEAR(p.rddot, rddot_fd, rel * (std::abs(p.rddot) + std::abs(rddot_fd)) + 1e-9) << "t = " << t;
}

TEST(References, SineDerivatives) {
  const SineReference s(4e-6, 50.0, 1e-6, 0.4, 2.0);
  for (double t : {0.0013, 0.0071, 0.0188, 0.0333}) expect_derivatives(s, t, 1e-7, 1e-6);
  EXPECT_DOUBLE_EQ(s.duration(), 0.04);
  EXPECT_NEAR(s.at(0.005 - 0.4 / (2 * std::numbers::pi * 50)).r, 3e-6, 1e-15);  // peak = offset + pp/2
}

TEST(References, ChirpDerivatives) {
  const ChirpReference c(4e-6, 5.0, 200.0, 0.0, 0.1);
  for (double t : {0.001, 0.02, 0.05, 0.09}) expect_derivatives(c, t, 1e-7, 1e-5);
}

TEST(References, SmoothedStepDerivativesAndEnds) {
  const StepReference s(1e-6, 1e-3, 2e-4, 5e-3);
  for (double t : {1.01e-3, 1.05e-3, 1.1e-3, 1.17e-3}) expect_derivatives(s, t, 1e-9, 1e-5);
  EXPECT_EQ(s.at(0.5e-3).r, 0.0);
  EXPECT_DOUBLE_EQ(s.at(1.1e-3).r, 0.5e-6);  // the quintic passes half way at mid-rise
  EXPECT_DOUBLE_EQ(s.at(2e-3).r, 1e-6);
  EXPECT_NEAR(s.at(1.2e-3 - 1e-12).rdot, 0.0, 1e-6);
}

TEST(References, TriangleSlopesAndTurningPoints) {
  const TriangleReference tri(2e-6, 10.0, 0.0, 2.0);
  for (double t : {0.003, 0.04, 0.081, 0.13}) expect_derivatives(tri, t, 1e-7, 1e-6);
  EXPECT_NEAR(tri.at(0.025).r, 1e-6, 1e-18);   // peak (pp/2) at a quarter period
  EXPECT_NEAR(tri.at(0.075).r, -1e-6, 1e-18);  // trough at three quarters
  EXPECT_NEAR(tri.at(0.1).r, 0.0, 1e-18);
}

TEST(References, StaircaseStepsOnceADwell) {
  const StaircaseReference st(1e-8, 0.01, 100);
  EXPECT_DOUBLE_EQ(st.at(0.0).r, 1e-8);
  EXPECT_DOUBLE_EQ(st.at(0.0199).r, 2e-8);
  EXPECT_DOUBLE_EQ(st.at(0.995).r, 1e-6);
  EXPECT_DOUBLE_EQ(st.at(5.0).r, 1e-6);  // holds the last stair
  EXPECT_DOUBLE_EQ(st.duration(), 1.0);
  EXPECT_EQ(st.at(0.5).rdot, 0.0);
}

TEST(References, ApproachReachesTheOperatingPointSmoothlyThenRunsTheReference) {
  // A 1 µm step from 50 µm, reached from rest over 20 ms, held 10 ms: r(0) = 0 with ṙ = r̈ = 0,
  // minimum jerk up to 50 µm, the step at 30 ms + start, shapes and metrics shifted with it.
  auto ref = refs().create("step", {{"amplitude_m", 1e-6}, {"offset_m", 50e-6}, {"start_s", 2e-3},
                                    {"duration_s", 0.01}, {"approach_s", 0.02}, {"settle_s", 0.01}});
  EXPECT_EQ(ref->at(0.0).r, 0.0);
  EXPECT_EQ(ref->at(0.0).rdot, 0.0);
  EXPECT_NEAR(ref->at(0.01).r, 25e-6, 1e-15);  // half way at half time (10τ³ − 15τ⁴ + 6τ⁵ at ½)
  for (double t : {0.003, 0.011, 0.017}) expect_derivatives(*ref, t, 1e-7, 1e-5);
  EXPECT_EQ(ref->at(0.025).r, 50e-6);
  EXPECT_EQ(ref->at(0.031).r, 50e-6);   // the step's own offset before its start
  EXPECT_EQ(ref->at(0.0321).r, 51e-6);
  EXPECT_DOUBLE_EQ(ref->duration(), 0.04);
  EXPECT_DOUBLE_EQ(ref->evaluation_start(), 0.03);
  const StepShape s = *ref->step_shape();
  EXPECT_DOUBLE_EQ(s.t_step, 0.032);
  EXPECT_EQ(s.y0, 50e-6);
  EXPECT_EQ(s.y1, 51e-6);
  // A triangle's turnarounds and a hold's start move with it.
  auto tri = refs().create("triangle", {{"peak_to_peak_m", 80e-6}, {"frequency_hz", 10.0}, {"offset_m", 50e-6},
                                        {"approach_s", 0.02}});
  EXPECT_DOUBLE_EQ(tri->scan_shape()->t_first, 0.02 + 0.025);
  EXPECT_NEAR(tri->at(0.045).r, 90e-6, 1e-15);
  auto hold = refs().create("hold", {{"level_m", 50e-6}, {"approach_s", 0.02}, {"settle_s", 0.005}});
  EXPECT_DOUBLE_EQ(hold->hold_shape()->t_start, 0.025);
  EXPECT_EQ(hold->at(0.03).r, 50e-6);
  // Without approach_s or settle_s a reference is what it was.
  EXPECT_EQ(refs().create("step_1um", nullptr)->evaluation_start(), 0.0);
  EXPECT_EQ(refs().create("step_1um", nullptr)->at(0.0).r, 1e-6);
}

TEST(References, AStaircaseCannotBeApproached) {
  EXPECT_THROW(ApproachedReference(std::make_unique<StaircaseReference>(1e-8, 0.01, 3), 0.01, 0.0), ConfigError);
}

TEST(References, PaperPresets) {
  auto step3 = refs().create("step_3um", nullptr);
  EXPECT_DOUBLE_EQ(step3->at(1e-3).r, 3e-6);
  EXPECT_DOUBLE_EQ(step3->duration(), 5e-3);
  for (int hz : {5, 10, 20, 50, 100}) {
    auto s = refs().create("sine_" + std::to_string(hz) + "hz", nullptr);
    EXPECT_DOUBLE_EQ(s->duration(), 2.0 / hz);
    EXPECT_NEAR(s->at(0.25 / hz).r, 2e-6, 1e-18);  // 4 µm peak-to-peak
  }
  auto fine = refs().create("stair_1000x1nm", nullptr);
  EXPECT_DOUBLE_EQ(fine->duration(), 10.0);
  EXPECT_DOUBLE_EQ(fine->at(9.999).r, 1e-6);
  auto coarse = refs().create("stair_100x10nm", {{"count", 5}});  // shortened
  EXPECT_DOUBLE_EQ(coarse->duration(), 0.05);
}

TEST(References, BadParametersNameTheField) {
  try {
    refs().create("sine", {{"frequency_hz", -5.0}});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "sine.frequency_hz = -5 is outside the allowed range (0, inf) Hz");
  }
  EXPECT_THROW(refs().create("staircase", {{"count", 0}}), ConfigError);
  EXPECT_THROW(refs().create("ramp", nullptr), ConfigError);
}

}  // namespace
}  // namespace ctrlbench
