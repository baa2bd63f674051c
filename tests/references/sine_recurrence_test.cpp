// SineReference::at_steps: a block of a sine by rotating its phasor. Its stated bound
// (references/waveforms.hpp) against the sine computed in long double, and its first point
// against at() bit for bit.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "references/waveforms.hpp"

namespace ctrlbench {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct SineCase {
  double peak_to_peak, f_hz, offset, phase, dt;
  long long k0;
  std::size_t block;
};

// Point i of the block against A·sin(θ0 + i·ω·dt) in long double, θ0 being at()'s own (double)
// angle at k0: the recurrence's error alone. The offset's addition rounds once more (ε/2 of |r|).
void expect_within_bound(const SineCase& c) {
  const SineReference sine(c.peak_to_peak, c.f_hz, c.offset, c.phase, 1e9);
  std::vector<RefPoint> out(c.block);
  sine.at_steps(c.k0, c.dt, out);
  const double w = 2.0 * std::numbers::pi * c.f_hz;
  const double th0 = w * (static_cast<double>(c.k0) * c.dt) + c.phase;
  const long double step = static_cast<long double>(w) * static_cast<long double>(c.dt);
  const double a = c.peak_to_peak / 2;
  double worst = 0.0;  // in units of the bound
  for (std::size_t i = 0; i < c.block; ++i) {
    const long double th = static_cast<long double>(th0) + static_cast<long double>(i) * step;
    const long double s = std::sin(th), co = std::cos(th);
    const double bound = kSineRecurrenceUlps * static_cast<double>(i + 1) * kEps;
    const double r_err = std::abs(static_cast<double>(out[i].r - (c.offset + a * s)));
    const double rdot_err = std::abs(static_cast<double>(out[i].rdot - a * w * co));
    const double rddot_err = std::abs(static_cast<double>(out[i].rddot + a * w * w * s));
    ASSERT_LE(r_err, bound * a + kEps * std::abs(out[i].r)) << "point " << i << ", f " << c.f_hz;
    ASSERT_LE(rdot_err, bound * a * w) << "point " << i << ", f " << c.f_hz;
    ASSERT_LE(rddot_err, bound * a * w * w) << "point " << i << ", f " << c.f_hz;
    worst = std::max({worst, rdot_err / (bound * a * w), rddot_err / (bound * a * w * w)});
  }
  // The bound is not slack by orders of magnitude: every block uses a tenth of it or so.
  EXPECT_GT(worst, 0.01) << "f " << c.f_hz;
}

TEST(SineRecurrence, WithinTheStatedBoundOverABlock) {
  const std::vector<SineCase> cases = {
      // The paper's sines at its period, at the start and deep into a run (large angles).
      {4e-6, 5, 0, 0, 1e-8, 0, 64},
      {4e-6, 5, 0, 0, 1e-8, 39'999'936, 64},
      {4e-6, 100, 0, 0, 1e-8, 1'999'936, 64},
      {4e-6, 50, 1e-6, 0.3, 1e-8, 123'456, 64},
      // Coarse sampling: a twentieth and a third of a turn a step, with offset and phase.
      {2.0, 1e3, 5.0, -1.2, 5e-5, 17, 64},
      {1e-3, 1.0, -2e-3, 2.5, 1.0 / 3.0, 1000, 64},
      // Long blocks: the linear growth of the bound holds far beyond the loop's 64.
      {4e-6, 20, 0, 0, 1e-8, 0, 100'000},
      {1.0, 7.0, 0.0, 1.0, 1e-3, 3, 4096},
  };
  for (const SineCase& c : cases) expect_within_bound(c);
}

TEST(SineRecurrence, FirstPointIsAtBitForBit) {
  const SineReference sine(4e-6, 10, 1e-7, 0.25, 2.0);
  std::vector<RefPoint> out(64);
  for (long long k0 : {0LL, 64LL, 640LL, 1'234'560LL, 19'999'936LL}) {
    sine.at_steps(k0, 1e-8, out);
    const RefPoint p = sine.at(static_cast<double>(k0) * 1e-8);
    EXPECT_EQ(out[0].r, p.r) << k0;
    EXPECT_EQ(out[0].rdot, p.rdot) << k0;
    EXPECT_EQ(out[0].rddot, p.rddot) << k0;
  }
}

TEST(SineRecurrence, EmptyBlockWritesNothing) {
  const SineReference sine(4e-6, 10, 0, 0, 2.0);
  std::vector<RefPoint> none;
  sine.at_steps(5, 1e-8, none);
  EXPECT_TRUE(none.empty());
}

// Every other reference keeps the default: at(t_i) with t_i = (k0 + i)·dt, as the loop computes it.
TEST(ReferenceAtSteps, DefaultIsAtOnTheLoopsTimes) {
  const StaircaseReference stairs(1e-8, 0.01, 10);
  std::vector<RefPoint> out(64);
  stairs.at_steps(999'990, 1e-8, out);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double t = static_cast<double>(999'990 + static_cast<long long>(i)) * 1e-8;
    EXPECT_EQ(out[i].r, stairs.at(t).r) << i;
  }
  EXPECT_NE(out.front().r, out.back().r);  // the block spans the stair at 10 ms
  // and the loop reads it one at() a period: a block through the default only adds the
  // buffer's stores and loads.
  EXPECT_FALSE(stairs.reads_in_blocks());
  EXPECT_TRUE(SineReference(4e-6, 10, 0, 0, 2.0).reads_in_blocks());
}

}  // namespace
}  // namespace ctrlbench
