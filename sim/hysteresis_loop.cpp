#include "sim/hysteresis_loop.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/open_loop.hpp"
#include "core/config_error.hpp"
#include "framework/params.hpp"
#include "references/waveforms.hpp"
#include "sim/simulate.hpp"

namespace ctrlbench {
namespace {

// y at input level `level` on a branch whose u is monotonic over [begin, end).
double branch_at(const std::vector<double>& u, const std::vector<double>& y, std::size_t begin,
                 std::size_t end, double level) {
  for (std::size_t i = begin + 1; i < end; ++i) {
    const double lo = std::min(u[i - 1], u[i]);
    const double hi = std::max(u[i - 1], u[i]);
    if (level >= lo && level <= hi && hi > lo) {
      const double w = (level - u[i - 1]) / (u[i] - u[i - 1]);
      return y[i - 1] + w * (y[i] - y[i - 1]);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::pair<double, double> loop_width(const std::vector<double>& u, const std::vector<double>& y,
                                     std::size_t begin, std::size_t end, int levels) {
  const auto peak = static_cast<std::size_t>(
      std::max_element(u.begin() + static_cast<long>(begin), u.begin() + static_cast<long>(end)) -
      u.begin());
  const double u_lo = *std::min_element(u.begin() + static_cast<long>(begin), u.begin() + static_cast<long>(end));
  const double u_hi = u[peak];
  double width = 0.0;
  double at = u_lo;
  for (int i = 1; i < levels; ++i) {
    const double level = u_lo + (u_hi - u_lo) * i / levels;
    const double up = branch_at(u, y, begin, peak + 1, level);
    const double down = branch_at(u, y, peak, end, level);
    if (std::isfinite(up) && std::isfinite(down) && std::abs(down - up) > width) {
      width = std::abs(down - up);
      at = level;
    }
  }
  return {width, at};
}

HysteresisLoop measure_hysteresis_loop(SampledPlant& plant, double amplitude_v, double frequency_hz,
                                       double dt_s, int decimation, int periods) {
  require_in("demo.amplitude_v", amplitude_v, Range::positive(), "V");
  require_in("demo.frequency_hz", frequency_hz, Range::positive(), "Hz");
  require_in("demo.periods", periods, Range::closed(2, 1000));
  // (U/2)(1 − cos ωt) = U/2 + (U/2)·sin(ωt − π/2): starts at 0 V with zero slope.
  OpenLoopInput input(std::make_unique<SineReference>(amplitude_v, frequency_hz, amplitude_v / 2,
                                                      -std::numbers::pi / 2, periods));
  SimConfig sim;
  sim.dt_s = dt_s;
  sim.decimation = decimation;
  SineReference zero(0.0, frequency_hz, 0.0, 0.0, periods);  // the loop has no position reference
  HysteresisLoop out;
  out.trace = simulate(plant, input, zero, sim);
  const Trace& tr = out.trace;
  // A loop cut short has no last period to measure: its width and range would be numbers of
  // nothing ("0.00 % of range").
  if (tr.diverged) {
    throw ConfigError("demo: the open loop diverged at t = " + format_value(tr.diverged_at_s) + " s (" + tr.cause +
                      "): no hysteresis loop to measure; lower the amplitude");
  }
  const std::size_t per_period = tr.size() / static_cast<std::size_t>(periods);
  if (per_period < 2) {
    throw ConfigError("demo.dt_s = " + format_value(dt_s) + " s leaves fewer than 2 trace rows a period");
  }
  const std::size_t last = tr.size() - per_period;
  const auto [width, at] = loop_width(tr.u, tr.y, last, tr.size(), 400);
  const auto [lo, hi] = std::minmax_element(tr.y.begin() + static_cast<long>(last), tr.y.end());
  out.width_m = width;
  out.u_at_width_v = at;
  out.range_m = *hi - *lo;
  out.width_pct = out.range_m > 0 ? 100.0 * width / out.range_m : 0.0;
  out.closure_m = std::abs(tr.y.back() - tr.y[last - 1]);
  out.last_period_begin = last;
  return out;
}

}  // namespace ctrlbench
