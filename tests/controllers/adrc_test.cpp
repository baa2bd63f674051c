// Linear ADRC: the discrete ESO's poles, its convergence on the plant it models, and the
// closed loop's double pole.
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "controller_fixtures.hpp"
#include "controllers/adrc.hpp"

namespace ctrlbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The estimation error's map e[k] = (I − L·H)·Φ·e[k−1] of the current-estimator ESO.
Eigen::Matrix3d error_map(const Adrc& c, double T) {
  Eigen::Matrix3d phi;
  phi << 1, T, T * T / 2, 0, 1, T, 0, 0, 1;
  Eigen::Matrix3d lh = Eigen::Matrix3d::Zero();
  lh.col(0) << c.l1(), c.l2(), c.l3();
  return (Eigen::Matrix3d::Identity() - lh) * phi;
}

TEST(Adrc, ObserverPolesAreTheSampledTriplePole) {
  // Every eigenvalue β = e^(−ωo·T): the characteristic polynomial is (z − β)³, so
  // trace = 3β, the sum of the principal 2×2 minors = 3β², det = β³.
  for (const double wo_T : {0.05, 0.3, 0.63, 1.5}) {
    const double T = 5e-5;
    Adrc c({100.0, wo_T / T, 1.0, true});
    c.reset({0, 0, 1.0, -kInf, kInf}, T);
    const Eigen::Matrix3d m = error_map(c, T);
    const double beta = std::exp(-wo_T);
    const double minors = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0) + m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0) +
                          m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1);
    EXPECT_NEAR(m.trace(), 3 * beta, 1e-12) << wo_T;
    EXPECT_NEAR(minors, 3 * beta * beta, 1e-12) << wo_T;
    EXPECT_NEAR(m.determinant(), beta * beta * beta, 1e-12) << wo_T;
  }
}

TEST(Adrc, ObserverErrorFollowsItsMapOnThePlantItModels) {
  // The plant is the ESO's own model, exactly: ÿ = f0 + b0·u with f0 constant, u held.
  // The error then obeys e[k] = M^k·e[0] with e[0] = [0, 0, f0] (the observer starts at
  // z1 = y(0), z2 = z3 = 0), computed here by matrix powers, beside the controller's
  // recursion; and it dies out like k²·β^k.
  const double T = 5e-5, b0 = 20.0, f0 = -300.0;
  Adrc c({2 * std::numbers::pi * 50, 2 * std::numbers::pi * 1000, b0, true});
  c.reset({0, 0, b0, -kInf, kInf}, T);
  const Eigen::Matrix3d m = error_map(c, T);
  Eigen::Vector3d err(0, 0, f0);
  double y = 1e-6, v = 0;
  std::vector<double> probe(3);
  for (int k = 0; k < 400; ++k) {
    const double u = c.step({k * T, y, 0.0, 0.0, 0.0, 0.0});
    c.probes(probe);
    EXPECT_NEAR(probe[0], y - err(0), 1e-12 * std::abs(y) + 1e-18) << k;
    EXPECT_NEAR(probe[2], f0 - err(2), 1e-9 * std::abs(f0)) << k;
    err = m * err;
    const double a = f0 + b0 * u;
    y += T * v + 0.5 * T * T * a;
    v += T * a;
  }
  // After 400 periods (ωo·t = 126) nothing is left of the initial error.
  c.probes(probe);
  EXPECT_NEAR(probe[2], f0, 1e-9 * std::abs(f0));
}

TEST(Adrc, ClosedLoopIsACriticallyDampedDoublePole) {
  // With ωo = 20·ωc and a short period the loop is ÿ = ωc²·(r − y) − 2ωc·ẏ: a 1 µm step
  // follows 1 − (1 + ωc·t)·e^(−ωc·t), no overshoot, 1 % settling at x/ωc with
  // (1 + x)·e^(−x) = 0.01, x = 6.638. The plant's own stiffness and damping, a0·y and a1·ẏ
  // (slow beside ωc), are part of the total disturbance the ESO estimates and cancels.
  const double wc = 2e3;
  const auto run = testing::run_loop("adrc", {{"wc", wc}, {"wo", 20 * wc}}, "linear2",
                                     {{"a1", 10.0}, {"a0", 1e4}, {"b", 20.0}}, "step_1um", {{"duration_s", 0.02}}, 1e-6);
  EXPECT_NEAR(run.metrics.at("settling_time_s"), 6.638 / wc, 0.05 * 6.638 / wc);
  EXPECT_LT(run.metrics.at("overshoot_pct"), 1.0);
  EXPECT_NEAR(run.metrics.at("rise_time_s"), (3.890 - 0.5318) / wc, 0.05 * 3.358 / wc);  // 10 % and 90 % points
  EXPECT_LT(std::abs(run.metrics.at("steady_state_error_m")), 1e-12);
}

TEST(Adrc, ParametersAreValidated) {
  EXPECT_THROW(Adrc({-1.0, 1e3, 0.0, true}), ConfigError);
  EXPECT_THROW(Adrc({1.0, 0.0, 0.0, true}), ConfigError);
  Adrc c({1.0, 1e3, 0.0, true});
  EXPECT_THROW(c.reset({0, 0, 0.0, -kInf, kInf}, 1e-5), ConfigError);  // b0 = 0 and no model b
}

}  // namespace
}  // namespace ctrlbench
