#pragma once
/// @file
/// The adaptive loop shared by the period integrators: try_step until t1, carrying the step
/// size from one period to the next.

#include <algorithm>

#include <boost/numeric/odeint/stepper/controlled_step_result.hpp>

namespace ctrlbench::detail {

inline constexpr int kMaxTriesPerPeriod = 1'000'000;

/// `dt` is the carried step size; it is updated by accepted unclipped steps and by rejections.
template <class Stepper, class System, class State>
bool adaptive_period(Stepper& stepper, System&& system, State& z, double t, double t1, double& dt) {
  for (int tries = 0; t < t1 && tries < kMaxTriesPerPeriod; ++tries) {
    const double remaining = t1 - t;
    const bool clipped = dt >= remaining;
    double h = clipped ? remaining : dt;
    // try_step leaves its proposal in h: smaller after a rejection, maybe larger after an
    // accepted step. A clipped step's proposal says little about the next period's.
    const bool accepted =
        stepper.try_step(system, z, t, h) == boost::numeric::odeint::controlled_step_result::success;
    if (accepted && clipped) {
      t = t1;
    } else {
      dt = h;
    }
  }
  return t >= t1;
}

}  // namespace ctrlbench::detail
